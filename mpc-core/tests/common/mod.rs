//! Support for the library's tests in `mpc-core/tests/`: the shipped assets, and the
//! words the MuJoCo these tests were built against uses. Each test file is its own crate
//! and uses some of these, so the rest are dead code there.
#![allow(dead_code)]

use std::path::PathBuf;

/// A file shipped in the repository's `assets/`.
pub fn asset(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets").join(name)
}

/// An MJCF `<size/>` element with a stack too small for a few contacts, in the words of
/// the MuJoCo these tests were built against: 2.x sizes the stack in mjtNums (`nstack`),
/// 3.x and 4.x size the whole arena in bytes (`memory`).
pub fn small_stack() -> &'static str {
    if mpc_core::engine::built_version().starts_with("2.") {
        r#"<size nstack="500"/>"#
    } else {
        r#"<size memory="20K"/>"#
    }
}

/// The words MuJoCo uses for that overflow: "Stack overflow" in 2.x, "stack overflow"
/// from 3.0 on.
pub fn stack_overflow_words() -> &'static str {
    if mpc_core::engine::built_version().starts_with("2.") {
        "Stack overflow"
    } else {
        "stack overflow"
    }
}
