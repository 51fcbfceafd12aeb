//! `Planner`: the receding-horizon handle of a real control loop, over `mpc_core::Controller`.
//! Hand it the measured state (numpy), get the action to apply now; it keeps the
//! warm-started plan between calls. Planning releases the GIL.

use std::sync::{Arc, Mutex};

use mpc_core::{Controller, Model, NoiseSource, Plan, PlannerConfig, Sim, WarmStart};
use numpy::{PyArray1, PyArray2, PyArray3, PyReadonlyArray1, ToPyArray};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::lib;
use crate::settings::Settings;
use crate::state::state_of;
use crate::task::{Loaded, Task};

/// What one planner changes from call to call, behind a lock (one plan at a time).
struct Running {
    sim: Sim<Arc<Model>>,
    noise: Box<dyn NoiseSource + Send>,
    warm: WarmStart,
    last: Option<Plan>,
}

/// A planner for a task: `plan(qpos, qvel)` returns the action to apply now.
///
/// Keyword arguments are the CLI's flags (`samples=`, `horizon=`, `init_std=`, ...);
/// `seed` seeds the planner's noise as `mpc --seed` does, `threads` sets the rollout
/// threads (any count gives the same bits).
#[pyclass(module = "mpc_py", frozen)]
pub struct Planner {
    loaded: Arc<Loaded>,
    config: PlannerConfig,
    settings: Settings,
    seed: u64,
    threads: usize,
    running: Mutex<Running>,
}

/// `threads` checked: 1 to 256, as `--threads` takes.
pub fn threads_of(threads: Option<usize>) -> PyResult<usize> {
    match threads {
        None => Ok(mpc_core::run::default_threads()),
        Some(n @ 1..=256) => Ok(n),
        Some(n) => Err(crate::errors::value_error(format!("threads must be in 1..=256, got {n}"))),
    }
}

#[pymethods]
impl Planner {
    #[new]
    #[pyo3(signature = (task, *, seed = 0, threads = None, **settings))]
    fn new(task: &Task, seed: u64, threads: Option<usize>, settings: Option<&Bound<'_, PyDict>>) -> PyResult<Planner> {
        let loaded = task.loaded.clone();
        let settings =
            Settings::resolve(&loaded.defaults, loaded.defaults.config.method, settings, &["seed", "threads"])?;
        let config = settings.config.clone();
        let threads = threads_of(threads)?;
        lib(|| config.validate_for(loaded.model.nu(), loaded.model.nq()))?;
        let sim = lib(|| loaded.sim(threads))?;
        let noise = config.noise.seeded(seed, config.beta);
        let warm = WarmStart::zeros(config.horizon, loaded.model.nu());
        let running = Mutex::new(Running { sim, noise, warm, last: None });
        Ok(Planner { loaded, config, settings, seed, threads, running })
    }

    /// Plans from the measured state and returns the action to apply now (length nu,
    /// within the actuators' ranges); the plan is then shifted one tick to warm-start
    /// the next call. `act` and `qacc_warmstart` default to zeros; `time` matters to
    /// tasks whose goal moves (their mocap goal is placed from it).
    #[pyo3(signature = (qpos, qvel, *, time = 0.0, act = None, qacc_warmstart = None))]
    fn plan<'py>(
        &self,
        py: Python<'py>,
        qpos: PyReadonlyArray1<'py, f64>,
        qvel: PyReadonlyArray1<'py, f64>,
        time: f64,
        act: Option<PyReadonlyArray1<'py, f64>>,
        qacc_warmstart: Option<PyReadonlyArray1<'py, f64>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let state = state_of(&self.loaded.model, qpos, qvel, time, act, qacc_warmstart)?;
        let action = py.detach(|| {
            let mut guard = self.running.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
            let running = &mut *guard;
            lib(|| {
                let warm = std::mem::replace(&mut running.warm, WarmStart::zeros(0, 0));
                let noise = std::mem::replace(&mut running.noise, Box::new(mpc_core::SeededNoise::new(0)));
                let task = &self.loaded.task;
                let mut controller = Controller::resume(&mut running.sim, task, self.config.clone(), noise, warm)?;
                let action = controller.act(&state, &mut ());
                let last = controller.last_plan().cloned();
                let (warm, noise) = controller.into_parts();
                (running.warm, running.noise, running.last) = (warm, noise, last.or(running.last.take()));
                action
            })
        })?;
        Ok(PyArray1::from_vec(py, action))
    }

    /// The last `plan()` call's whole result, before its shift, or `None` before the
    /// first: `mean` (H, nu), the first iteration's sampled sequences `first_samples`
    /// (N, H, nu), the kept `elites` (K, H, nu) and the count of `diverged` rollouts.
    fn last_plan<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let guard = self.running.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        let Some(plan) = &guard.last else { return Ok(None) };
        let out = PyDict::new(py);
        let mean: Bound<'py, PyArray2<f64>> = plan.mean.to_pyarray(py);
        let samples: Bound<'py, PyArray3<f64>> = plan.first_samples.to_pyarray(py);
        let elites: Bound<'py, PyArray3<f64>> = plan.elites.to_pyarray(py);
        out.set_item("mean", mean)?;
        out.set_item("first_samples", samples)?;
        out.set_item("elites", elites)?;
        out.set_item("diverged", plan.diverged)?;
        Ok(Some(out))
    }

    /// The warm start the next call begins from, (H, nu).
    fn mean<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let guard = self.running.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        guard.warm.mean.to_pyarray(py)
    }

    /// Forgets the plan: the next call starts from an all-zero plan and the noise from `seed` again.
    fn reset(&self) {
        let mut guard = self.running.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        guard.warm = WarmStart::zeros(self.config.horizon, self.loaded.model.nu());
        guard.noise = self.config.noise.seeded(self.seed, self.config.beta);
        guard.last = None;
    }

    /// `mj_step` calls made by the planner's model so far.
    #[getter]
    fn mj_steps(&self) -> u64 {
        self.running.lock().unwrap_or_else(|poisoned| poisoned.into_inner()).sim.mj_steps()
    }

    /// The resolved settings, as the CLI's JSON names them.
    #[getter]
    fn settings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let out = crate::report::settings_dict(py, &self.config, self.settings.preset)?;
        out.set_item("seed", self.seed)?;
        out.set_item("threads", self.threads)?;
        Ok(out)
    }

    fn __repr__(&self) -> String {
        let c = &self.config;
        format!(
            "Planner({}, method={:?}, samples={}, horizon={}, iters={}, seed={})",
            self.loaded.task.label(),
            c.method.name(),
            c.samples,
            c.horizon,
            c.iters,
            self.seed
        )
    }
}
