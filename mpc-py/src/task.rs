//! `Task`: a built-in task by name (`cartpole`, ...), a task file shipped with the library
//! (`go1-stand`, ...) or one on disk, over its own model or another MJCF file, exactly as
//! the CLI's `--task`, `--task-file` and `--model` pick them.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use mpc_core::{AnyTask, Model, Shipped, Sim, Task as _, TaskDefaults, TaskFile, TaskName, SHIPPED};
use pyo3::prelude::*;

use crate::errors::{lib, value_error};

/// Every name `Task(name)` takes, the built-in tasks first (as `mpc tasks` lists them).
pub fn task_names() -> Vec<&'static str> {
    TaskName::ALL.iter().map(|t| t.name()).chain(SHIPPED.iter().map(|s| s.name)).collect()
}

/// What a `Task` is made of, shared by the planners and episodes made from it.
#[derive(Debug)]
pub struct Loaded {
    /// The world's model.
    pub model: Arc<Model>,
    /// The task, built over `model`.
    pub task: AnyTask,
    /// Its defaults: the episode length and the planner's settings.
    pub defaults: TaskDefaults,
    /// Where the model came from, as the CLI's JSON names it (`built-in cartpole.xml`, or a path).
    pub source: String,
    /// The model's MJCF text where it is built in (for `mujoco.MjModel.from_xml_string`).
    pub mjcf: Option<&'static str>,
    /// The planner's copy of the model, where the task file sets a planning physics of
    /// its own (`plan-timestep`, `plan-cone`, `plan-impratio`); else it plans through `model`.
    pub plan_model: Option<Arc<Model>>,
    /// Physics steps per control step in the planner's model.
    pub plan_frame_skip: usize,
}

impl Loaded {
    /// Loads `name` (or the task file `file`), over `model` where one is given.
    pub fn load(name: &str, file: Option<&Path>, model: Option<&Path>) -> PyResult<Loaded> {
        let file_task = match file {
            Some(path) => Some(lib(|| TaskFile::read(path))?),
            None => None,
        };
        let builtin = if file.is_some() { None } else { name.parse::<TaskName>().ok() };
        let shipped = if file.is_some() || builtin.is_some() { None } else { Shipped::find(name) };
        let file_task = match (&file_task, shipped) {
            (Some(_), _) => file_task,
            (None, Some(s)) => Some(lib(|| s.file())?),
            (None, None) if builtin.is_none() => {
                return Err(value_error(format!(
                    "invalid configuration: unknown task `{name}` (expected one of {})",
                    task_names().join(", ")
                )))
            }
            (None, None) => None,
        };
        let (world, source, mjcf) = match (model, builtin, shipped, &file_task) {
            (Some(path), ..) => (lib(|| Model::from_xml(path))?, path.display().to_string(), None),
            (None, Some(t), ..) => (lib(|| t.model())?, format!("built-in {}", t.asset()), Some(t.mjcf())),
            (None, None, Some(s), _) => (lib(|| s.model())?, format!("built-in {}", s.asset), Some(s.mjcf)),
            (None, None, None, Some(f)) => {
                let path: PathBuf = f.model_path();
                (lib(|| Model::from_xml(&path))?, path.display().to_string(), None)
            }
            (None, None, None, None) => unreachable!("an unknown name was refused above"),
        };
        let task = match (builtin, &file_task) {
            (Some(t), _) => AnyTask::Builtin(lib(|| t.build(&world))?),
            (None, Some(f)) => AnyTask::File(Arc::new(lib(|| f.build(&world))?)),
            (None, None) => unreachable!("a task is built-in or has its file"),
        };
        let defaults = match builtin {
            Some(t) => t.defaults(),
            None => lib(|| task.defaults())?,
        };
        // a task file's planning physics of its own, set in the planner's copy, as the CLI's
        let physics = defaults.physics;
        let plan_frame_skip = lib(|| physics.frame_skip(world.timestep(), task.frame_skip()))?;
        let plan_model = match physics.is_none() {
            true => None,
            false => {
                let mut copy = lib(|| world.try_clone())?;
                lib(|| physics.apply(&mut copy))?;
                Some(Arc::new(copy))
            }
        };
        Ok(Loaded { model: Arc::new(world), task, defaults, source, mjcf, plan_model, plan_frame_skip })
    }

    /// The planner's rollouts on `threads` threads: through the world's model, or through
    /// the copy with the task file's planning physics, stepping its own frame skip.
    pub fn sim(&self, threads: usize) -> mpc_core::Result<Sim<Arc<Model>>> {
        match &self.plan_model {
            None => Sim::new(self.model.clone(), threads),
            Some(model) => Sim::new(model.clone(), threads)?.with_frame_skip(self.plan_frame_skip),
        }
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
    fn model_source(&self) -> &str {
        &self.loaded.source
    }

    /// The model's MJCF where it is built in, else `None` (the model is then a file).
    #[getter]
    fn mjcf(&self) -> Option<&'static str> {
        self.loaded.mjcf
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
        format!("Task({:?}, model={:?})", self.loaded.task.label(), self.loaded.source)
    }
}
