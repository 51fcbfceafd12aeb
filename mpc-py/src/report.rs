//! An episode's results as a Python dict with the very keys and values of the CLI's
//! `--json` object (`mpc --json`, one line of `mpc sweep --json`).

use mpc_core::{Episode, Metrics, PlannerConfig, Preset, Shown, Task as _};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::task::Loaded;

/// A setting's value as Python's.
fn shown(py: Python<'_>, value: Shown) -> PyResult<Bound<'_, PyAny>> {
    Ok(match value {
        Shown::Count(n) => n.into_pyobject(py)?.into_any(),
        Shown::Number(x) => x.into_pyobject(py)?.into_any(),
        Shown::Flag(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Shown::Name(s) => s.into_pyobject(py)?.into_any(),
        Shown::Nothing => py.None().into_bound(py),
    })
}

/// The planner's settings under the CLI's JSON names, every one of them (the opt-in
/// ones too, which the report leaves out at their defaults).
pub fn settings_dict<'py>(py: Python<'py>, c: &PlannerConfig, preset: Option<Preset>) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("method", c.method.name())?;
    for setting in c.shown(preset).0 {
        out.set_item(setting.key, shown(py, setting.value)?)?;
    }
    Ok(out)
}

fn metrics_dict(py: Python<'_>, m: Metrics) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("mean_cost", m.mean_cost)?;
    out.set_item("upright_frac", m.upright_frac)?;
    out.set_item("first_upright_step", m.first_upright_step)?;
    Ok(out)
}

/// A played episode: the MPC one, the no-plan baseline, and the MPC one's wall time.
#[derive(Debug)]
pub struct Played {
    pub seed: u64,
    pub steps: usize,
    pub threads: usize,
    pub config: PlannerConfig,
    pub preset: Option<Preset>,
    pub mpc: Episode,
    pub random: Episode,
    pub wall_s: f64,
}

/// The CLI's JSON object of `played`, key for key (the options the package does not
/// take, such as latency or ensembles, are null or empty as in a CLI run without them).
pub fn report<'py>(py: Python<'py>, loaded: &Loaded, played: &Played) -> PyResult<Bound<'py, PyDict>> {
    let (task, c) = (&loaded.task, &played.config);
    let threshold = task.success_threshold();
    let out = PyDict::new(py);
    out.set_item("task", task.label())?;
    out.set_item("seed", played.seed)?;
    out.set_item("method", c.method.name())?;
    out.set_item("break", py.None())?;
    for setting in c.shown(played.preset).0.into_iter().filter(|s| !s.hidden) {
        out.set_item(setting.key, shown(py, setting.value)?)?; // as the CLI's JSON
    }
    out.set_item("steps", played.steps)?;
    out.set_item("model", &loaded.source)?;
    out.set_item("mujoco", mpc_core::engine::loaded_version())?;
    out.set_item("plan_model", py.None())?;
    let physics = loaded.defaults.physics;
    if !physics.is_none() {
        // as the CLI's JSON: present only when set, each part null where the world's is kept
        let p = PyDict::new(py);
        p.set_item("timestep", physics.timestep)?;
        p.set_item("cone", physics.cone.map(|c| c.name()))?;
        p.set_item("impratio", physics.impratio)?;
        out.set_item("plan_physics", p)?;
    }
    out.set_item("model_error", PyList::empty(py))?;
    out.set_item("ensemble", PyList::empty(py))?;
    out.set_item("members", py.None())?;
    out.set_item("risk", py.None())?;
    out.set_item("device", "cpu")?;
    out.set_item("mpc", metrics_dict(py, played.mpc.metrics(threshold))?)?;
    out.set_item("random", metrics_dict(py, played.random.metrics(threshold))?)?;
    out.set_item("success", task.succeeded(&played.mpc.steps))?;
    out.set_item("random_success", task.succeeded(&played.random.steps))?;
    out.set_item("mj_steps", played.mpc.sim_mj_steps + played.mpc.env_mj_steps)?;
    out.set_item("sim_mj_steps", played.mpc.sim_mj_steps)?;
    out.set_item("env_mj_steps", played.mpc.env_mj_steps)?;
    out.set_item("diverged_rollouts", played.mpc.diverged_rollouts)?;
    out.set_item("threads", played.threads)?;
    out.set_item("wall_s", played.wall_s)?;
    out.set_item("latency", py.None())?;
    out.set_item("identify", py.None())?;
    out.set_item("realtime", py.None())?;
    Ok(out)
}

/// The realised MPC episode as arrays, one row per control step: `action` (T, nu), the
/// state after the step `qpos` (T, nq) and `qvel` (T, nv), and its `cost` and `progress` (T,).
pub fn trajectory<'py>(py: Python<'py>, episode: &Episode) -> PyResult<Bound<'py, PyDict>> {
    let rows = |f: &dyn Fn(&mpc_core::StepRecord) -> Vec<f64>| -> PyResult<Bound<'py, PyArray2<f64>>> {
        let rows: Vec<Vec<f64>> = episode.steps.iter().map(f).collect();
        if rows.is_empty() {
            return Ok(PyArray2::zeros(py, [0, 0], false));
        }
        PyArray2::from_vec2(py, &rows).map_err(|e| crate::errors::value_error(e.to_string()))
    };
    let out = PyDict::new(py);
    out.set_item("action", rows(&|r| r.action.clone())?)?;
    out.set_item("qpos", rows(&|r| r.qpos.clone())?)?;
    out.set_item("qvel", rows(&|r| r.qvel.clone())?)?;
    out.set_item("cost", PyArray1::from_iter(py, episode.steps.iter().map(|r| r.cost)))?;
    out.set_item("progress", PyArray1::from_iter(py, episode.steps.iter().map(|r| r.progress)))?;
    Ok(out)
}
