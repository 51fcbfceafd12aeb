//! Usage errors are clap's: one message and exit code 2, before any work.

use std::process::Command;

fn mpc(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_mpc")).args(args).output().unwrap()
}

#[test]
fn unknown_values_are_usage_errors() {
    for args in [&["--device", "cuda"][..], &["--method", "ppo"], &["--break", "model"], &["--samples", "many"]] {
        let out = mpc(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("invalid value"), "{args:?}");
    }
}

#[test]
fn out_of_range_numbers_are_runtime_errors_naming_the_setting() {
    for (args, name) in [
        (&["--samples", "0"][..], "samples"),
        (&["--horizon", "0"], "horizon"),
        (&["--iters", "0"], "iters"),
        (&["--steps", "0"], "steps"),
        (&["--elite-frac", "1.5"], "elite_frac"),
        (&["--temperature", "0"], "temperature"),
        (&["--init-std", "NaN"], "init_std"),
    ] {
        let out = mpc(args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.starts_with("error: ") && err.contains(name), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}
