//! The Python package `mpc_py` (its native part, `mpc_py._native`): mpc-core's planner
//! over numpy arrays, a thin layer over the library's public API as the CLI is.
//!
//! - [`task`]: `Task`, a built-in task, a shipped or user task file, over a model;
//! - [`settings`]: the planner's settings as keyword arguments named as the CLI's flags;
//! - [`planner`]: `Planner.plan(qpos, qvel)`, the action to apply now, the GIL released;
//! - [`world`]: `World`, the task's world for a loop without the `mujoco` package;
//! - [`episode`]: `episode()` and `sweep()`, the CLI's episodes and its JSON ([`report`]);
//! - [`errors`]: every error and panic as one Python exception.

use pyo3::prelude::*;

mod episode;
mod errors;
mod planner;
mod report;
mod settings;
mod state;
mod task;
mod world;

/// Refuses to load against a libmujoco of another release than the one it was built
/// for: struct layouts differ between releases, so this is an `ImportError`, not a crash.
fn check_mujoco() -> PyResult<()> {
    let (built, loaded) = (mpc_core::engine::built_version(), mpc_core::engine::loaded_version());
    if built == loaded {
        return Ok(());
    }
    let error = mpc_core::Error::MujocoVersion { built: built.into(), loaded };
    Err(pyo3::exceptions::PyImportError::new_err(format!("mpc_py: {error}")))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    check_mujoco()?;
    m.add_class::<task::Task>()?;
    m.add_class::<planner::Planner>()?;
    m.add_class::<world::World>()?;
    m.add_function(wrap_pyfunction!(episode::episode, m)?)?;
    m.add_function(wrap_pyfunction!(episode::sweep, m)?)?;
    m.add("TASKS", mpc_core::run::task_names())?;
    m.add("PLANNER_SETTINGS", settings::planner_settings())?;
    m.add("MUJOCO_VERSION", mpc_core::engine::built_version())?;
    Ok(())
}
