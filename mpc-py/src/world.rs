//! `World`: the task's own world, for a loop in Python without the `mujoco` package: reset
//! it as an episode starts, step it one control step as an episode does.

use std::sync::{Arc, Mutex};

use mpc_core::{advance_world, Data, Model, Task as _};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{lib, value_error};
use crate::task::{Loaded, Task};

/// The world of a task: `reset()` puts it where the task's episodes start, `step(action)`
/// advances it one control step as `episode()` does (the task's goal moved, its push
/// applied, the action held `frame_skip` physics steps) and returns the step's cost.
#[pyclass(module = "mpc_py", frozen)]
pub struct World {
    loaded: Arc<Loaded>,
    data: Mutex<(Data<Arc<Model>>, usize)>,
}

#[pymethods]
impl World {
    #[new]
    fn new(task: &Task) -> PyResult<World> {
        let loaded = task.loaded.clone();
        let mut data = lib(|| Data::new(loaded.model.clone()))?;
        lib(|| loaded.task.reset(&mut data))?;
        Ok(World { loaded, data: Mutex::new((data, 0)) })
    }

    /// Back to where the task's episodes start.
    fn reset(&self) -> PyResult<()> {
        let mut guard = self.data.lock().unwrap_or_else(|p| p.into_inner());
        guard.1 = 0;
        lib(|| self.loaded.task.reset(&mut guard.0))
    }

    /// One control step with `action` (clipped to the actuators' ranges); returns its cost.
    fn step(&self, py: Python<'_>, action: PyReadonlyArray1<'_, f64>) -> PyResult<f64> {
        let action = action.as_array().to_vec();
        if action.len() != self.loaded.model.nu() {
            return Err(value_error(format!(
                "action has {} values, but the model has {} actuators",
                action.len(),
                self.loaded.model.nu()
            )));
        }
        py.detach(|| {
            let mut guard = self.data.lock().unwrap_or_else(|p| p.into_inner());
            let (data, step) = &mut *guard;
            let record = lib(|| advance_world(data, &self.loaded.task, &action, *step))?;
            *step += 1;
            Ok(record.cost)
        })
    }

    /// The full state, as `Planner.plan` takes it: `qpos`, `qvel`, `act`,
    /// `qacc_warmstart` (numpy) and `time`.
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let guard = self.data.lock().unwrap_or_else(|p| p.into_inner());
        let s = guard.0.snapshot();
        let out = PyDict::new(py);
        out.set_item("qpos", PyArray1::from_vec(py, s.qpos))?;
        out.set_item("qvel", PyArray1::from_vec(py, s.qvel))?;
        out.set_item("act", PyArray1::from_vec(py, s.act))?;
        out.set_item("qacc_warmstart", PyArray1::from_vec(py, s.qacc_warmstart))?;
        out.set_item("time", s.time)?;
        Ok(out)
    }

    /// The task's progress readout now (the cartpole's upright cos, ...).
    fn progress(&self) -> f64 {
        let guard = self.data.lock().unwrap_or_else(|p| p.into_inner());
        self.loaded.task.progress(&guard.0)
    }
}
