//! `Task`: a built-in task by name (`cartpole`, ...), a task file shipped with the library
//! (`go1-stand`, ...) or one on disk, over its own model or another MJCF file, exactly as
//! the CLI's `--task`, `--task-file` and `--model` pick them (the run layer's `TaskChoice`).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use mpc_core::run::{LoadedTask, ModelSource, TaskChoice};
use mpc_core::{AnyTask, Model, Sim, Task as _, TaskDefaults};
use pyo3::prelude::*;

use crate::errors::lib;

/// What a `Task` is made of, shared by the planners and episodes made from it: the run
/// layer's [`LoadedTask`], the task's defaults, and the planner's copy of the model.
#[derive(Debug)]
pub struct Loaded {
    /// The world's model.
    pub model: Arc<Model>,
    /// The task, built over `model`.
    pub task: AnyTask,
    /// Its defaults: the episode length and the planner's settings.
    pub defaults: TaskDefaults,
    /// Where the model came from (the CLI's JSON names it so: `built-in cartpole.xml`, or a path).
    pub source: ModelSource,
    /// The planner's copy of the model, where the task file sets a planning physics of
    /// its own (`plan-timestep`, `plan-cone`, `plan-impratio`); else it plans through `model`.
    pub plan_model: Option<Arc<Model>>,
}

impl Loaded {
    /// Loads `name` (or the task file `file`), over `model` where one is given, as the
    /// CLI's `--task`, `--task-file` and `--model` do.
    pub fn load(name: &str, file: Option<&Path>, model: Option<&Path>) -> PyResult<Loaded> {
        lib(|| {
            let LoadedTask { source, model: world, task, .. } = TaskChoice::of(name, file)?.load(model)?;
            let defaults = task.defaults()?;
            // a task file's planning physics of its own, set in the planner's copy, as the CLI's
            defaults.physics.frame_skip(world.timestep(), task.frame_skip())?; // a timestep must divide the period
            let plan_model = defaults.physics.planner_copy(&world)?.map(Arc::new);
            Ok(Loaded { model: Arc::new(world), task, defaults, source, plan_model })
        })
    }

    /// The planner's rollouts on `threads` threads: through the world's model, or through
    /// the copy with the task file's planning physics, stepping its own frame skip.
    pub fn sim(&self, threads: usize) -> mpc_core::Result<Sim<Arc<Model>>> {
        let model = self.plan_model.as_ref().unwrap_or(&self.model);
        self.defaults.physics.retime(Sim::new(model.clone(), threads)?, self.model.timestep(), self.task.frame_skip())
    }
}

/// A task and the model it is played on.
///
/// `Task("cartpole")` is a built-in task, `Task("go1-stand")` a task file shipped with
/// the library, `Task(file="my.toml")` a task file on disk; `model="my.xml"` plays it
/// on another MJCF file (the CLI's `--task`, `--task-file` and `--model`).
#[pyclass(module = "mpc_py", frozen, from_py_object)]
#[derive(Debug, Clone)]
pub struct Task {
    pub loaded: Arc<Loaded>,
}

#[pymethods]
impl Task {
    #[new]
    #[pyo3(signature = (name = "cartpole", *, file = None, model = None))]
    fn new(py: Python<'_>, name: &str, file: Option<PathBuf>, model: Option<PathBuf>) -> PyResult<Task> {
        let loaded = py.detach(|| Loaded::load(name, file.as_deref(), model.as_deref()))?;
        Ok(Task { loaded: Arc::new(loaded) })
    }

    /// The task's name, as the CLI's JSON gives it.
    #[getter]
    fn name(&self) -> String {
        self.loaded.task.label()
    }

    /// Where the model came from: `built-in cartpole.xml`, or the file's path.
    #[getter]
    fn model_source(&self) -> String {
        self.loaded.source.to_string()
    }

    /// The model's MJCF where it is built in, else `None` (the model is then a file).
    #[getter]
    fn mjcf(&self) -> Option<&'static str> {
        self.loaded.source.mjcf()
    }

    /// Positions in the state (`len(qpos)`).
    #[getter]
    fn nq(&self) -> usize {
        self.loaded.model.nq()
    }

    /// Velocities in the state (`len(qvel)`).
    #[getter]
    fn nv(&self) -> usize {
        self.loaded.model.nv()
    }

    /// Actuator activations in the state (`len(act)`).
    #[getter]
    fn na(&self) -> usize {
        self.loaded.model.na()
    }

    /// Actuators: the length of an action.
    #[getter]
    fn nu(&self) -> usize {
        self.loaded.model.nu()
    }

    /// The model's timestep, seconds.
    #[getter]
    fn timestep(&self) -> f64 {
        self.loaded.model.timestep()
    }

    /// Physics steps per control step: one action is held this many `mj_step`s.
    #[getter]
    fn frame_skip(&self) -> usize {
        self.loaded.task.frame_skip()
    }

    /// The task's own episode length, control steps.
    #[getter]
    fn default_steps(&self) -> usize {
        self.loaded.defaults.steps
    }

    fn __repr__(&self) -> String {
        format!("Task({:?}, model={:?})", self.loaded.task.label(), self.loaded.source.to_string())
    }
}
