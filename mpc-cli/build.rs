//! Gives the `mpc` binary an rpath to a MuJoCo outside the system's folders, and the git
//! commit it was built from (`MPC_GIT_COMMIT`, the provenance of `mpc sweep --shard`).
//!
//! mujoco-sys links such a MuJoCo (a pip wheel's, through `MUJOCO_DIR`) and says where it
//! is (`DEP_MUJOCO_LIB_DIR`). `cargo run` and `cargo test` find it on their own; the rpath
//! lets `target/release/mpc` run by itself too. Debian's MuJoCo needs none.
use std::process::Command;

/// `git ARGS` in this crate's folder, its output trimmed; `None` without git or a repository.
fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    if let Ok(dir) = std::env::var("DEP_MUJOCO_LIB_DIR") {
        println!("cargo:rustc-link-arg-bins=-Wl,-rpath,{dir}");
    }
    let commit = git(&["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into());
    println!("cargo:rustc-env=MPC_GIT_COMMIT={commit}");
    // Rebuild the stamp when HEAD moves: a checkout, or a commit on the branch (loose or
    // packed). Only files that exist: cargo reruns a script whose watched file is missing
    // on every build.
    let branch = git(&["symbolic-ref", "-q", "HEAD"]);
    for path in ["HEAD", "packed-refs"].into_iter().chain(branch.as_deref()) {
        if let Some(file) = git(&["rev-parse", "--git-path", path]) {
            if std::path::Path::new(&file).exists() {
                println!("cargo:rerun-if-changed={file}");
            }
        }
    }
    println!("cargo:rerun-if-changed=build.rs");
}
