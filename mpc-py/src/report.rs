//! An episode's results as a Python dict with the very keys and values of the CLI's
//! `--json` object (`mpc --json`, one line of `mpc sweep --json`), and a planner's settings.

use mpc_core::run::{Asked, Played, Report};
use mpc_core::{Episode, PlannerConfig, Preset, Shown};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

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

/// The CLI's JSON object of `played`, key for key, as a dict: the run layer's report
/// (`mpc_core::run::Report`), read back by Python's `json` (the options the package does
/// not take, such as latency or ensembles, are null or empty as in a CLI run without them).
pub fn report<'py>(py: Python<'py>, loaded: &Loaded, asked: Asked, played: &Played) -> PyResult<Bound<'py, PyDict>> {
    let json = Report::new(asked, &loaded.source, &loaded.task, played).json();
    let dict = py.import("json")?.call_method1("loads", (json,))?;
    Ok(dict.cast_into::<PyDict>()?)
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
