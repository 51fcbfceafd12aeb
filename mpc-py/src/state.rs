//! A measured state from numpy arrays: what `plan()` starts from.

use mpc_core::{Model, State};
use numpy::{PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::errors::value_error;

/// One array's values, checked for its length.
fn values(name: &str, array: Option<PyReadonlyArray1<'_, f64>>, len: usize, zeros: bool) -> PyResult<Vec<f64>> {
    match array {
        Some(a) if a.len() == len => Ok(a.as_array().to_vec()),
        Some(a) => Err(value_error(format!("{name} has {} values, but the model needs {len}", a.len()))),
        None if zeros => Ok(vec![0.0; len]),
        None => Err(value_error(format!("{name} is required"))),
    }
}

/// The state `qpos`, `qvel` (and `act`, `qacc_warmstart`, zeros where not given) at `time`.
pub fn state_of(
    model: &Model,
    qpos: PyReadonlyArray1<'_, f64>,
    qvel: PyReadonlyArray1<'_, f64>,
    time: f64,
    act: Option<PyReadonlyArray1<'_, f64>>,
    qacc_warmstart: Option<PyReadonlyArray1<'_, f64>>,
) -> PyResult<State> {
    if !time.is_finite() {
        return Err(value_error(format!("time must be finite, got {time}")));
    }
    let state = State {
        time,
        qpos: values("qpos", Some(qpos), model.nq(), false)?,
        qvel: values("qvel", Some(qvel), model.nv(), false)?,
        act: values("act", act, model.na(), true)?,
        qacc_warmstart: values("qacc_warmstart", qacc_warmstart, model.nv(), true)?,
    };
    for (name, v) in [("qpos", &state.qpos), ("qvel", &state.qvel), ("act", &state.act)] {
        if v.iter().any(|x| !x.is_finite()) {
            return Err(value_error(format!("{name} holds a NaN or an infinity")));
        }
    }
    Ok(state)
}
