//! The plumbing under the safe handles: the shim's error handlers, the version check,
//! and slices over MuJoCo's arrays.

use std::ffi::{CStr, CString};
use std::path::Path;
use std::sync::OnceLock;

use mujoco_sys as sys;

use crate::error::{Error, Result};

static READY: OnceLock<std::result::Result<(), (String, String)>> = OnceLock::new();

/// Installs the shim's error and warning handlers once per process, and checks that the
/// library loaded at run time is the release the bindings were generated for (a
/// `LD_LIBRARY_PATH` can swap it; struct layouts differ between releases).
pub(super) fn ensure_handlers() -> Result<()> {
    let ready = READY.get_or_init(|| {
        let loaded = loaded_version();
        if loaded != sys::BUILT_VERSION {
            return Err((sys::BUILT_VERSION.to_string(), loaded));
        }
        // SAFETY: the shim only stores two function pointers in MuJoCo's globals; this
        // runs once, before any other MuJoCo call of this library.
        unsafe { sys::mjshim_install_handlers() };
        Ok(())
    });
    ready.clone().map_err(|(built, loaded)| Error::MujocoVersion { built, loaded })
}

/// This thread's last MuJoCo error message, on one line (3.x and 4.x add lines of
/// detail to some).
pub(super) fn last_error() -> String {
    // SAFETY: the shim returns a pointer to a NUL-terminated thread-local buffer that
    // lives as long as the thread; we copy it out at once.
    one_line(&unsafe { CStr::from_ptr(sys::mjshim_last_error()) }.to_string_lossy())
}

/// MuJoCo's messages span lines; an error is one line.
pub(super) fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The MuJoCo release loaded at run time, e.g. `"2.2.2"` or `"3.17.0"`.
pub fn loaded_version() -> String {
    // SAFETY: mj_versionString has no preconditions and returns a static string.
    unsafe { CStr::from_ptr(sys::mj_versionString()) }.to_string_lossy().into_owned()
}

/// The MuJoCo release the bindings were built against, e.g. `"2.2.2"`.
pub fn built_version() -> &'static str {
    sys::BUILT_VERSION
}

/// A MuJoCo size (never negative) as a length.
pub(super) fn count(n: impl Into<i64>) -> usize {
    usize::try_from(n.into()).unwrap_or(0)
}

#[cfg(unix)]
pub(super) fn path_to_cstring(path: &Path) -> Option<CString> {
    use std::os::unix::ffi::OsStrExt;
    CString::new(path.as_os_str().as_bytes()).ok()
}
#[cfg(not(unix))]
pub(super) fn path_to_cstring(path: &Path) -> Option<CString> {
    CString::new(path.to_str()?).ok()
}

/// A slice over a MuJoCo array. MuJoCo leaves the pointer null for a zero-size array.
///
/// # Safety
/// `ptr` must be null with `len == 0`, or valid for `len` reads for the returned lifetime.
pub(super) unsafe fn slice_or_empty<'a, T>(ptr: *const T, len: usize) -> &'a [T] {
    if len == 0 || ptr.is_null() {
        &[]
    } else {
        // SAFETY: guaranteed by the caller.
        unsafe { std::slice::from_raw_parts(ptr, len) }
    }
}

/// # Safety
/// As [`slice_or_empty`], and no other reference to the array may exist meanwhile.
pub(super) unsafe fn slice_mut_or_empty<'a, T>(ptr: *mut T, len: usize) -> &'a mut [T] {
    if len == 0 || ptr.is_null() {
        &mut []
    } else {
        // SAFETY: guaranteed by the caller.
        unsafe { std::slice::from_raw_parts_mut(ptr, len) }
    }
}
