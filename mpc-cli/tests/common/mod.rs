//! Support for the end-to-end tests of `mpc-cli/tests/`: where the `mpc` binary and the
//! shipped assets are. The tests themselves run the real binary on `assets/`. Each test
//! file is its own crate and uses some of these, so the rest are dead code there.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output};

// The assets and MuJoCo's words, as the library's tests have them: one file for both.
#[path = "../../../mpc-core/tests/common/mod.rs"]
mod library;
#[allow(unused_imports)] // each test file uses some of them
pub use library::{asset, small_stack, stack_overflow_words};

/// The `mpc` binary cargo built for these tests.
pub fn mpc_binary() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_mpc"))
}

/// The words MuJoCo uses for an empty MJCF file: `XML_ERROR_EMPTY_DOCUMENT` in 2.x,
/// "empty file" from 3.0 on.
pub fn empty_file_words() -> &'static str {
    if mpc_core::engine::built_version().starts_with("2.") {
        "XML_ERROR_EMPTY_DOCUMENT"
    } else {
        "empty file"
    }
}

/// Runs `mpc` with `args` in `dir` and returns its output.
pub fn run_mpc_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(mpc_binary()).current_dir(dir).args(args).output().expect("the mpc binary runs")
}

/// [`run_mpc_in`], its exit code, stdout and stderr as text.
pub fn run_mpc_text(dir: &Path, args: &[&str]) -> (Option<i32>, String, String) {
    let out = run_mpc_in(dir, args);
    (out.status.code(), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

/// Runs `mpc` with `args` in a fresh temporary directory (so its default recording,
/// `outputs/ch3.9-mpc/mpc.rrd`, lands there) and returns its output.
pub fn run_mpc(args: &[&str]) -> Output {
    let dir = tempfile::tempdir().expect("a temporary directory");
    run_mpc_in(dir.path(), args)
}

/// Runs `mpc --json` with `args`, asserts success, and parses the JSON object.
pub fn run_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["--json"];
    all.extend_from_slice(args);
    let out = run_mpc(&all);
    assert!(out.status.success(), "mpc {all:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("mpc --json prints one JSON object")
}

/// Runs `mpc` in `dir` once per case, `case.0` then `common`, and asserts that each exits
/// with `case.1` and one stderr naming `case.2`: the table of a bad-input test.
pub fn assert_each_fails(dir: &Path, cases: &[(&[&str], i32, &str)], common: &[&str]) {
    for &(args, code, needle) in cases {
        let out = run_mpc_in(dir, &[args, common].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(code), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
    }
}

/// A spawned child process that is killed and reaped when the guard drops, on every
/// path out of a test, a panic included: no test leaves an `mpc` running after it.
#[derive(Debug)]
pub struct ChildGuard(Option<Child>);

impl ChildGuard {
    /// Spawns `command` under the guard.
    pub fn spawn(command: &mut Command) -> ChildGuard {
        ChildGuard(Some(command.spawn().expect("the child process starts")))
    }

    /// The child's process id.
    pub fn id(&self) -> u32 {
        self.child().id()
    }

    /// The child's piped stdout, taken out of the guard (spawn it with `Stdio::piped()`).
    pub fn take_stdout(&mut self) -> std::process::ChildStdout {
        self.0.as_mut().expect("the child is still guarded").stdout.take().expect("stdout was piped and not taken yet")
    }

    /// Whether the child has exited (and reaps it if so).
    pub fn has_exited(&mut self) -> bool {
        self.0.as_mut().expect("the child is still guarded").try_wait().expect("try_wait").is_some()
    }

    /// Sends SIGINT (as Ctrl-C would) from this process, with no external `kill` program.
    #[cfg(unix)]
    pub fn interrupt(&self) {
        use nix::sys::signal::{kill, Signal};
        use nix::unistd::Pid;
        let pid = Pid::from_raw(i32::try_from(self.id()).expect("a pid fits in i32"));
        kill(pid, Signal::SIGINT).expect("SIGINT is delivered to the child");
    }

    /// Waits for the child to exit and collects its output; the guard is spent.
    pub fn wait_with_output(mut self) -> Output {
        self.0.take().expect("the child is still guarded").wait_with_output().expect("wait for the child")
    }

    fn child(&self) -> &Child {
        self.0.as_ref().expect("the child is still guarded")
    }
}

impl Drop for ChildGuard {
    fn drop(&mut self) {
        if let Some(mut child) = self.0.take() {
            // Already exited is fine: kill then fails, and wait reaps it either way.
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}
