//! Each task's table names its own progress: the cartpole's in the chapter's words, any
//! other task's by its progress readout, threshold and success rule; the sweep's columns
//! likewise.

use std::process::Command;

fn mpc(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_mpc")).args(args).args(["--steps", "3", "--no-rrd"]).output().unwrap();
    assert!(out.status.success(), "mpc {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn a_tasks_table_names_its_own_progress() {
    let cartpole = mpc(&[]);
    assert!(cartpole.contains("mean cost  upright frac\n"), "{cartpole}");
    assert!(cartpole.contains("\nupright (cos >= 0.9) first at step: "), "{cartpole}");
    assert!(!cartpole.contains("settled") && !cartpole.contains("progress"), "{cartpole}");

    let particle = mpc(&["--task", "particle"]);
    assert!(particle.contains("mean cost  settled frac\n"), "{particle}");
    assert!(particle.contains("progress: minus the distance to the goal, m; \"settled frac\" is the share of the episode's last quarter at or above -0.02\n"), "{particle}");
    assert!(particle.contains("progress at or above -0.02 first at step: "), "{particle}");
    assert!(
        particle.contains("past an obstacle; mean error < 0.02 m after 1 s)"),
        "the built-in task's summary: {particle}"
    );
    assert!(!particle.contains("upright"), "{particle}");

    // a task file's [progress] name and threshold, and its description
    let walker = mpc(&["--task", "walker-file"]);
    assert!(walker.contains("progress: torso height, m; "), "{walker}");
    assert!(walker.contains("at or above 0.8\n"), "{walker}");
    assert!(walker.contains("success: MPC no, random no  (the walker as a task file"), "{walker}");
}

#[test]
fn the_sweeps_columns_use_the_cartpoles_words_only_for_a_grid_with_it() {
    let header = |args: &[&str]| {
        mpc(&[&["sweep", "--seeds", "0", "--methods", "ps"], args].concat()).lines().next().unwrap().to_string()
    };
    assert!(header(&[]).contains("upright frac  first upright"), "{}", header(&[]));
    assert!(
        header(&["--task", "particle"]).contains("settled frac  first reached"),
        "{}",
        header(&["--task", "particle"])
    );
    assert!(
        header(&["--tasks", "particle,cartpole"]).contains("upright frac"),
        "a mixed grid keeps the chapter's words"
    );
}
