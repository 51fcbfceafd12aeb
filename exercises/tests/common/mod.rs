//! The exercises' tests run the real `mpc` binary, the one `mpc-cli` builds into this
//! profile's target directory (`cargo test --workspace` builds it).

use std::process::Command;

/// Runs `mpc --json` with `args` in a fresh temporary directory, asserts success, and
/// parses the JSON object.
pub fn run_json(args: &[&str]) -> serde_json::Value {
    let bin = std::path::PathBuf::from(env!("MPC_PROFILE_DIR")).join(format!("mpc{}", std::env::consts::EXE_SUFFIX));
    assert!(
        bin.is_file(),
        "{} is missing: run the workspace's tests (cargo test --release --workspace)",
        bin.display()
    );
    let dir = tempfile::tempdir().expect("a temporary directory");
    let out = Command::new(&bin).current_dir(dir.path()).arg("--json").args(args).output().expect("mpc runs");
    assert!(out.status.success(), "mpc --json {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("mpc --json prints one JSON object")
}
