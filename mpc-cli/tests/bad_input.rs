//! Whatever a user hands `mpc`, it answers with one clear error and a non-zero exit (or
//! does the work): it never hangs, never prints MuJoCo's "Press Enter", never writes
//! `MUJOCO_LOG.TXT`, and never leaves a truncated output behind.

mod common;

use std::fs;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use common::{asset, empty_file_words, mpc_binary, run_mpc_in, small_stack, stack_overflow_words, ChildGuard};

fn cartpole_xml() -> String {
    fs::read_to_string(asset("cartpole.xml")).unwrap()
}

/// Runs `mpc` in `dir` and checks what every failure must look like: exit 1, one
/// `error:` line naming `needle`, nothing on stdout, no MuJoCo log, no prompt.
fn assert_fails(dir: &Path, args: &[&str], needle: &str) {
    let out = run_mpc_in(dir, args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
    assert!(err.starts_with("error: ") && err.trim_end().lines().count() == 1, "{args:?}: not one line: {err}");
    assert!(err.contains(needle), "{args:?}: `{needle}` not in: {err}");
    assert!(out.stdout.is_empty(), "{args:?}: {}", String::from_utf8_lossy(&out.stdout));
    assert!(!err.contains("Press Enter"));
    assert!(!dir.join("MUJOCO_LOG.TXT").exists(), "{args:?} wrote MUJOCO_LOG.TXT");
}

#[test]
fn bad_models_get_one_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let write = |name: &str, text: &str| {
        fs::write(d.join(name), text).unwrap();
        name.to_string()
    };
    let cases = [
        ("missing.xml".to_string(), "no such file"),
        (".".to_string(), "is a directory"),
        (write("empty.xml", ""), empty_file_words()),
        (write("malformed.xml", "<mujoco><worldbody><body></mujoco>"), "XML_ERROR_MISMATCHED_ELEMENT"),
        (write("html.xml", "<html><body/></html>"), "Unrecognized XML model type"),
        (
            write(
                "noslider.xml",
                &cartpole_xml()
                    .replace("name=\"slider\"", "name=\"rail\"")
                    .replace("joint=\"slider\"", "joint=\"rail\""),
            ),
            "no joint named `slider`",
        ),
        (write("nohinge.xml", &cartpole_xml().replace("name=\"hinge\"", "name=\"elbow\"")), "no joint named `hinge`"),
        (
            write(
                "noact.xml",
                &cartpole_xml()
                    .replace("<motor name=\"push\" joint=\"slider\"", "<!-- ")
                    .replace("ctrlrange=\"-1 1\"/>", " -->"),
            ),
            "no actuator",
        ),
    ];
    for (model, needle) in cases {
        assert_fails(d, &["--model", &model, "--steps", "3", "--samples", "4"], needle);
    }
}

#[cfg(unix)]
#[test]
fn a_non_utf8_model_path_works() {
    use std::os::unix::ffi::OsStrExt;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(std::ffi::OsStr::from_bytes(b"cart\xffpole.xml"));
    fs::write(&path, cartpole_xml()).unwrap();
    let out = Command::new(mpc_binary())
        .current_dir(dir.path())
        .arg("--model")
        .arg(&path)
        .args(["--steps", "3", "--samples", "4", "--no-rrd", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["model"].as_str().unwrap().contains("cart\u{fffd}pole.xml"), "{v}");
}

#[test]
fn bad_numbers_are_rejected_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    for (args, needle) in [
        (&["--elite-frac", "0"][..], "elite_frac"),
        (&["--elite-frac", "-0.5"], "elite_frac"),
        (&["--temperature", "-1"], "temperature"),
        (&["--temperature", "NaN"], "temperature"),
        (&["--init-std", "-1"], "init_std"),
        (&["--init-std", "inf"], "init_std"),
        (&["--samples", "100000000", "--horizon", "100000000"], "too large"),
        (&["--samples", "20000000"], "too large"),
    ] {
        assert_fails(dir.path(), args, needle);
    }
    for args in [&["--threads", "0"][..], &["--threads", "100000"], &["--steps", "-1"], &["--device", "gpu"]] {
        let out = run_mpc_in(dir.path(), args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: usage errors are clap's");
    }
}

/// Runs `mpc` and waits at most `limit`; panics (after killing it) if it takes longer.
fn run_bounded(dir: &Path, args: &[&str], limit: Duration) -> Output {
    let mut child = ChildGuard::spawn(
        Command::new(mpc_binary())
            .current_dir(dir)
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped()),
    );
    let t0 = Instant::now();
    while !child.has_exited() {
        // The guard kills and reaps the child as the panic unwinds.
        assert!(t0.elapsed() <= limit, "mpc {args:?} ran past {limit:?}: the error did not come before the episode");
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output()
}

#[test]
fn bad_output_paths_fail_before_the_episode_runs() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::write(d.join("a_file"), "").unwrap();
    fs::create_dir(d.join("a_dir")).unwrap();
    // An episode of 10^8 steps would run for days: these must fail at once.
    for flag in ["--trajectory", "--rrd", "--plot"] {
        for (path, needle) in
            [("a_dir", "it is a directory"), ("a_file/out.x", "cannot write"), ("/proc/mpc/out.x", "cannot write")]
        {
            let out = run_bounded(d, &["--steps", "100000000", flag, path], Duration::from_secs(20));
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(1), "{flag} {path}: {err}");
            assert!(err.contains(needle) && err.contains(path), "{flag} {path}: {err}");
        }
    }
}

#[test]
fn missing_output_directories_are_created() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_mpc_in(
        dir.path(),
        &[
            "--steps",
            "3",
            "--samples",
            "4",
            "--trajectory",
            "new/t.csv",
            "--rrd",
            "deeper/still/r.rrd",
            "--plot",
            "p/p.svg",
        ],
    );
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for path in ["new/t.csv", "deeper/still/r.rrd", "p/p.svg"] {
        assert!(fs::metadata(dir.path().join(path)).unwrap().len() > 0, "{path}");
    }
}

#[cfg(unix)]
#[test]
fn sigint_during_the_episode_leaves_the_previous_files_and_nothing_partial() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    fs::create_dir(&out_dir).unwrap();
    for name in ["t.csv", "r.rrd", "p.svg"] {
        fs::write(out_dir.join(name), format!("previous {name}")).unwrap();
    }
    // The guard kills and reaps the child on every way out of this test, a panic included.
    let child = ChildGuard::spawn(
        Command::new(mpc_binary())
            .current_dir(dir.path())
            .args(["--steps", "1000000", "--trajectory", "out/t.csv", "--rrd", "out/r.rrd", "--plot", "out/p.svg"])
            .stdout(Stdio::null())
            .stderr(Stdio::piped()),
    );
    // Wait until the run has reserved its three temporary files, i.e. it is planning.
    let t0 = Instant::now();
    while fs::read_dir(&out_dir).unwrap().count() < 6 {
        assert!(t0.elapsed() < Duration::from_secs(20), "the run never reserved its outputs");
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(200));
    child.interrupt();
    let out = child.wait_with_output();
    assert_eq!(out.status.code(), Some(130), "{}", String::from_utf8_lossy(&out.stderr));
    let mut names: Vec<String> =
        fs::read_dir(&out_dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    assert_eq!(names, ["p.svg", "r.rrd", "t.csv"], "no partial file is left");
    for name in ["t.csv", "r.rrd", "p.svg"] {
        assert_eq!(fs::read_to_string(out_dir.join(name)).unwrap(), format!("previous {name}"));
    }
}

#[test]
fn a_diverging_world_is_a_clear_error_not_nan() {
    let dir = tempfile::tempdir().unwrap();
    // A motor this strong sends qacc past MuJoCo's limits on the first step.
    fs::write(dir.path().join("wild.xml"), cartpole_xml().replace("gear=\"10\"", "gear=\"1e12\"")).unwrap();
    assert_fails(dir.path(), &["--model", "wild.xml", "--steps", "5", "--samples", "4", "--json"], "diverged");
}

#[test]
fn a_mujoco_error_at_run_time_is_reported_with_mujocos_message() {
    let dir = tempfile::tempdir().unwrap();
    // The cartpole with a box falling onto a floor and a stack too small for the contacts:
    // it compiles (no contact at the start) and overflows MuJoCo's stack when the box lands.
    let xml = cartpole_xml()
        .replace("<flag contact=\"disable\"/>", "")
        .replace("<worldbody>", &format!("{}<worldbody><geom type=\"plane\" size=\"5 5 .1\" pos=\"0 0 -2\"/><body pos=\"0 2 -1\"><freejoint/><geom type=\"box\" size=\".1 .1 .1\"/></body><body pos=\"0.05 2 -0.7\"><freejoint/><geom type=\"box\" size=\".1 .1 .1\"/></body>", small_stack()));
    fs::write(dir.path().join("overflow.xml"), xml).unwrap();
    assert_fails(
        dir.path(),
        &["--model", "overflow.xml", "--steps", "200", "--samples", "4", "--no-rrd"],
        stack_overflow_words(),
    );
}

/// A reader that goes away (`mpc sweep | head`) ends the run as it ends any shell tool:
/// exit status 141, no panic, no backtrace.
#[test]
fn a_closed_pipe_on_stdout_ends_the_run_quietly() {
    let dir = tempfile::tempdir().unwrap();
    let sweep = ["sweep", "--seeds", "0..=3", "--steps", "5", "--samples", "4", "--no-rrd"];
    let mut child = Command::new(mpc_binary())
        .args(sweep)
        .current_dir(dir.path())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader is gone before the first line is written
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(141), "{err}");
    assert!(!err.contains("panicked") && !err.contains("Broken pipe"), "{err}");
}
