//! How the library's errors and panics reach Python: one exception, saying what is wrong.

use std::panic::{catch_unwind, AssertUnwindSafe};

use pyo3::exceptions::{PyFileNotFoundError, PyImportError, PyRuntimeError, PyValueError};
use pyo3::PyErr;

/// `mpc_core::Error` as the Python exception that fits it: a bad setting, name, shape or
/// file is a `ValueError` (a missing file a `FileNotFoundError`), MuJoCo failing while
/// it runs a `RuntimeError`.
pub fn to_py(error: mpc_core::Error) -> PyErr {
    use mpc_core::Error as E;
    let text = error.to_string();
    match error {
        E::MujocoVersion { .. } => PyImportError::new_err(text),
        E::Load { ref path, .. } if !path.exists() => PyFileNotFoundError::new_err(text),
        E::Unreadable { ref source, .. } if source.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(text)
        }
        E::Mujoco(_) | E::Task(_) => PyRuntimeError::new_err(text),
        _ => PyValueError::new_err(text),
    }
}

/// Runs `work`, turning a panic inside it into a `RuntimeError` (never an abort, and
/// never pyo3's `PanicException`, which is a `BaseException` that `except Exception`
/// does not catch).
pub fn guarded<T>(work: impl FnOnce() -> Result<T, PyErr>) -> Result<T, PyErr> {
    catch_unwind(AssertUnwindSafe(work)).unwrap_or_else(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic without a message".into());
        Err(PyRuntimeError::new_err(format!("mpc_py: internal error (please report it): {what}")))
    })
}

/// [`guarded`] for work that returns the library's own result.
pub fn lib<T>(work: impl FnOnce() -> mpc_core::Result<T>) -> Result<T, PyErr> {
    guarded(|| work().map_err(to_py))
}

/// A `ValueError` with `text`.
pub fn value_error(text: impl Into<String>) -> PyErr {
    PyValueError::new_err(text.into())
}
