//! The MuJoCo release a build runs on: named in every report, checked at start-up, and
//! compared across releases.
//!
//! CI runs this suite once per release (Debian's 2.2.2, then pip's 3.17.0 and 4.0.1). Two
//! variables let a run reach past its own build:
//! - `MPC_VERSIONS_DIR`: a folder shared by those runs. Each writes its cartpole
//!   trajectory there and reports (never asserts) how far it parts from the others'.
//! - `MPC_OTHER_MUJOCO_LIB`: a `libmujoco.so.X.Y.Z` of another release, put in place of
//!   this build's library at run time, which must be one clear error.

mod common;

use std::fs;
use std::path::Path;
use std::process::Command;

use common::{mpc_binary, run_mpc_in};
use mpc_core::engine::built_version;

/// A trajectory file: its header and its rows of numbers.
fn read_csv(path: &Path) -> (String, Vec<Vec<f64>>) {
    let text = fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap_or_default().to_string();
    let rows = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    (header, rows)
}

/// How far two runs of one episode part: per column, the largest difference and the
/// first step where it passes 1e-9 (or "never").
fn parting(header: &str, ours: &[Vec<f64>], theirs: &[Vec<f64>]) -> String {
    let mut out = String::new();
    for (c, name) in header.split(',').enumerate().skip(1) {
        let diffs: Vec<f64> = ours.iter().zip(theirs).map(|(a, b)| (a[c] - b[c]).abs()).collect();
        let max = diffs.iter().copied().fold(0.0, f64::max);
        let first = diffs.iter().position(|&d| d > 1e-9).map_or("never".to_string(), |s| format!("step {s}"));
        out += &format!("  {name:12} max |diff| {max:.3e}, first past 1e-9: {first}\n");
    }
    out
}

#[test]
fn every_report_names_the_mujoco_that_ran_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_mpc_in(dir.path(), &["--seed", "0", "--steps", "5", "--no-rrd", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["mujoco"].as_str(), Some(built_version()), "{report}");
    assert_eq!(mpc_core::engine::loaded_version(), built_version());
}

#[test]
fn the_cartpole_trajectory_across_releases() {
    let Some(shared) = std::env::var_os("MPC_VERSIONS_DIR") else {
        eprintln!("MPC_VERSIONS_DIR is not set: nothing to compare with");
        return;
    };
    let shared = Path::new(&shared);
    fs::create_dir_all(shared).unwrap();
    let version = built_version();
    let ours_path = shared.join(format!("cartpole-{version}.csv"));
    let dir = tempfile::tempdir().unwrap();
    let path = ours_path.to_str().unwrap();
    let out = run_mpc_in(dir.path(), &["--seed", "0", "--no-rrd", "--json", "--trajectory", path]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // The chapter's row holds on every release, whatever the last bits do.
    assert_eq!(report["mpc"]["upright_frac"].as_f64(), Some(1.0), "{report}");

    let (header, ours) = read_csv(&ours_path);
    for entry in fs::read_dir(shared).unwrap() {
        let other = entry.unwrap().path();
        let name = other.file_name().unwrap().to_string_lossy().into_owned();
        let Some(other_version) = name.strip_prefix("cartpole-").and_then(|n| n.strip_suffix(".csv")) else {
            continue;
        };
        if other_version == version {
            continue;
        }
        let (other_header, theirs) = read_csv(&other);
        assert_eq!(other_header, header, "{name}: another trajectory format");
        assert_eq!(theirs.len(), ours.len(), "{name}: another number of steps");
        let report = format!(
            "MuJoCo {version} against {other_version}, cartpole seed 0 (chapter defaults):\n{}",
            parting(&header, &ours, &theirs)
        );
        eprint!("{report}");
        fs::write(shared.join(format!("parting-{version}-vs-{other_version}.txt")), report).unwrap();
    }
}

#[test]
fn another_release_at_run_time_is_one_clear_error() {
    let Some(other) = std::env::var_os("MPC_OTHER_MUJOCO_LIB") else {
        eprintln!("MPC_OTHER_MUJOCO_LIB is not set: no other release to load");
        return;
    };
    let other = Path::new(&other);
    let name = other.file_name().unwrap().to_string_lossy();
    let other_version = name.strip_prefix("libmujoco.so.").expect("MPC_OTHER_MUJOCO_LIB names a libmujoco.so.X.Y.Z");
    assert_ne!(other_version, built_version(), "MPC_OTHER_MUJOCO_LIB must be another release");
    // The loader looks for this build's file name: give it the other release's library under it.
    let swapped = tempfile::tempdir().unwrap();
    std::os::unix::fs::symlink(other, swapped.path().join(format!("libmujoco.so.{}", built_version()))).unwrap();
    let out = Command::new(mpc_binary())
        .current_dir(swapped.path())
        .env("LD_LIBRARY_PATH", swapped.path())
        .args(["--steps", "3", "--no-rrd"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains(&format!("loaded at run time is {other_version}")), "{err}");
    assert!(err.contains(&format!("built against {}", built_version())), "{err}");
    assert!(out.stdout.is_empty());
}
