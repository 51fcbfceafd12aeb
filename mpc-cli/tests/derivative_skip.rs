//! `--derivative-skip N`: the run's JSON and table say it only when it skips (every other
//! run keeps its bytes), and the acrobot's gradient step then plays another episode.

use std::process::Command;

fn acrobot(extra: &[&str]) -> (String, String) {
    let args = ["--task", "acrobot", "--steps", "4", "--derivatives", "mujoco", "--no-rrd", "--threads", "1"];
    let run = |json: bool| {
        let mut command = Command::new(env!("CARGO_BIN_EXE_mpc"));
        command.args(args).args(extra);
        if json {
            command.arg("--json");
        }
        let out = command.output().unwrap();
        assert!(out.status.success(), "{extra:?}: {}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    (run(true), run(false))
}

#[test]
fn the_skip_is_said_only_when_it_skips_and_changes_the_episode() {
    let (every, every_table) = acrobot(&[]);
    let (zero, _) = acrobot(&["--derivative-skip", "0"]);
    let (skipping, skipping_table) = acrobot(&["--derivative-skip", "3"]);
    assert!(!every.contains("derivative_skip") && !every_table.contains("derivative_skip"), "{every}");
    let wall = |json: &str| json.split(",\"wall_s\"").next().unwrap().to_string();
    assert_eq!(wall(&zero), wall(&every), "a skip of 0 is the default, byte for byte");
    assert!(skipping.contains("\"derivatives\":\"mujoco\",\"derivative_skip\":3,"), "{skipping}");
    assert!(skipping_table.contains("derivative_skip=3"), "{skipping_table}");
    let cost = |json: &str| json.split("\"mean_cost\":").nth(1).unwrap().split(',').next().unwrap().to_string();
    assert_ne!(cost(&skipping), cost(&every), "interpolated dynamics, another episode");
}
