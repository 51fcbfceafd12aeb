//! `episode()` and `sweep()`: whole episodes as the CLI plays them (`mpc --json`, `mpc
//! sweep --json`), through the run layer both stand on: the MPC episode, then the no-plan
//! baseline from the same start (`mpc_core::run::play`), the same seed giving the same
//! bits, and its report, the CLI's JSON object (`mpc_core::run::Report`).

use mpc_core::run::{Asked, Played};
use mpc_core::Data;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::errors::{lib, value_error};
use crate::planner::threads_of;
use crate::report::report;
use crate::settings::{method, Settings};
use crate::task::{Loaded, Task};

/// A task as the functions take it: a `Task`, or a name for `Task(name)`.
#[derive(FromPyObject)]
pub enum TaskArg {
    Task(Task),
    Name(String),
}

impl TaskArg {
    fn task(self, py: Python<'_>) -> PyResult<Task> {
        match self {
            TaskArg::Task(task) => Ok(task),
            TaskArg::Name(name) => {
                let loaded = py.detach(|| Loaded::load(&name, None, None))?;
                Ok(Task { loaded: std::sync::Arc::new(loaded) })
            }
        }
    }
}

/// What one run of a grid asks for.
struct Run {
    settings: Settings,
    seed: u64,
    steps: usize,
    threads: usize,
}

impl Run {
    /// What the report names of this run, as the CLI's would for the same flags.
    fn asked(&self, loaded: &Loaded) -> Asked {
        let plan_physics = loaded.defaults.physics;
        let preset = self.settings.preset;
        Asked { preset, plan_physics, ..Asked::new(self.seed, self.steps, self.threads) }
    }
}

/// Plays one run, without the GIL.
fn play(loaded: &Loaded, run: &Run) -> PyResult<Played> {
    lib(|| {
        let mut env = Data::new(loaded.model.clone())?;
        let mut sim = loaded.sim(run.threads)?;
        mpc_core::run::play(&mut env, &mut sim, &loaded.task, &run.settings.config, run.steps, run.seed, &mut ())
    })
}

fn steps_of(loaded: &Loaded, steps: Option<usize>) -> PyResult<usize> {
    match steps.unwrap_or(loaded.defaults.steps) {
        0 => Err(value_error("invalid configuration: steps must be at least 1")),
        n => Ok(n),
    }
}

const EPISODE_ARGS: [&str; 4] = ["seed", "steps", "threads", "trajectory"];

/// One episode of `task` and its no-plan baseline, as `mpc --json --seed SEED --method
/// METHOD` plays it; returns the CLI's JSON object as a dict (with `trajectory=True`,
/// also the realised MPC episode's arrays under `"trajectory"`).
#[pyfunction]
#[pyo3(signature = (task = TaskArg::Name("cartpole".into()), *, seed = 0, steps = None, threads = None, trajectory = false, **settings))]
pub fn episode<'py>(
    py: Python<'py>,
    task: TaskArg,
    seed: u64,
    steps: Option<usize>,
    threads: Option<usize>,
    trajectory: bool,
    settings: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let task = task.task(py)?;
    let loaded = &*task.loaded;
    let settings = Settings::resolve(&loaded.defaults, loaded.defaults.config.method, settings, &EPISODE_ARGS)?;
    let run = Run { settings, seed, steps: steps_of(loaded, steps)?, threads: threads_of(threads)? };
    let played = py.detach(|| play(loaded, &run))?;
    let out = report(py, loaded, run.asked(loaded), &played)?;
    if trajectory {
        out.set_item("trajectory", crate::report::trajectory(py, &played.mpc)?)?;
    }
    Ok(out)
}

const SWEEP_ARGS: [&str; 4] = ["seeds", "methods", "steps", "threads"];

/// A grid of seeds x methods, as `mpc sweep --json --seeds ... --methods ...` plays it
/// (methods outer, seeds inner); one dict per run, the CLI's JSON line.
#[pyfunction]
#[pyo3(signature = (task = TaskArg::Name("cartpole".into()), *, seeds = vec![0, 1, 2], methods = vec!["cem".into(), "mppi".into()], steps = None, threads = None, **settings))]
pub fn sweep<'py>(
    py: Python<'py>,
    task: TaskArg,
    seeds: Vec<u64>,
    methods: Vec<String>,
    steps: Option<usize>,
    threads: Option<usize>,
    settings: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyList>> {
    let task = task.task(py)?;
    let loaded = &*task.loaded;
    if settings.is_some_and(|s| s.contains("method").unwrap_or(false)) {
        return Err(pyo3::exceptions::PyTypeError::new_err("sweep takes `methods=[...]`, not `method=`"));
    }
    let (steps, threads) = (steps_of(loaded, steps)?, threads_of(threads)?);
    let mut runs = Vec::new();
    for m in &methods {
        let settings = Settings::resolve(&loaded.defaults, method(m)?, settings, &SWEEP_ARGS)?;
        runs.extend(seeds.iter().map(|&seed| Run { settings: settings.clone(), seed, steps, threads }));
    }
    let played = py.detach(|| runs.iter().map(|run| play(loaded, run)).collect::<PyResult<Vec<_>>>())?;
    let out = PyList::empty(py);
    for (run, p) in runs.iter().zip(&played) {
        out.append(report(py, loaded, run.asked(loaded), p)?)?;
    }
    Ok(out)
}
