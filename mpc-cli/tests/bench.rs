//! `mpc bench` on a task file with the planner's own physics: it times the episode the
//! run would play (the same `mj_step`s as `mpc --json` counts), writes one CSV row per
//! method and thread count, and names the planner's physics it timed. Timings are not
//! checked: they are the benchmark's to report, not a test's to judge; only that an
//! episode takes at least the time it spent inside MuJoCo.

mod common;

use common::run_mpc_text as mpc;

#[test]
fn bench_times_a_task_files_episode_at_the_planners_own_physics() {
    let dir = tempfile::tempdir().unwrap();
    let coarse = ["--plan-timestep", "0.01", "--plan-cone", "pyramidal"];
    let csv = dir.path().join("walker.csv");
    let bench = [
        &["bench", "--task", "walker-file", "--steps", "2", "--repeats", "1", "--plan-calls", "2"][..],
        &["--threads", "1,2", "--methods", "ps,mppi", "--csv", csv.to_str().unwrap()],
        &coarse,
    ]
    .concat();
    let (code, out, err) = mpc(dir.path(), &bench);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("plan physics: timestep 0.01 s, pyramidal cone (2 physics steps a control step)"), "{out}");
    assert!(out.contains("floor: mj_step of the planner's model"), "{out}");
    // every timed episode weighed against its own time inside MuJoCo: never less than it
    let inside: Vec<f64> = out
        .lines()
        .filter_map(|l| l.trim().strip_prefix("measured inside the same episodes: "))
        .map(|l| l.split('x').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(inside.len(), 4, "{out}");
    assert!(inside.iter().all(|r| (1.0..100.0).contains(r)), "{inside:?}");

    // the bench's episodes are the run's: the same physics steps, the planner's at 10 ms
    let rows = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<&str>> = rows.lines().skip(1).map(|l| l.split(',').collect()).collect();
    let cells: Vec<(&str, &str, &str)> = rows.iter().map(|r| (r[1], r[2], r[3])).collect();
    assert_eq!(
        cells,
        [
            ("rust:walker-file", "ps", "1"),
            ("rust:walker-file", "ps", "2"),
            ("rust:walker-file", "mppi", "1"),
            ("rust:walker-file", "mppi", "2")
        ]
    );
    for (row, method) in rows.iter().zip(["ps", "ps", "mppi", "mppi"]) {
        let run = [&["--task", "walker-file", "--steps", "2", "--method", method, "--json", "--no-rrd"][..], &coarse];
        let (code, json, err) = mpc(dir.path(), &run.concat());
        assert_eq!(code, Some(0), "{err}");
        let json: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(row[5], json["mj_steps"].to_string(), "{row:?}");
        // N 256 x H 30 x 2 steps of 10 ms, 2 plan calls; the world's 4 steps of 5 ms, 2 control steps
        assert_eq!(json["mj_steps"], 2 * 256 * 30 * 2 + 2 * 4);
    }

    // a timestep that does not divide the control period: one line, nothing written
    let bad = dir.path().join("bad.csv");
    let (code, out, err) = mpc(
        dir.path(),
        &["bench", "--task", "walker-file", "--plan-timestep", "0.003", "--csv", bad.to_str().unwrap()],
    );
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("does not divide the control period"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(out.is_empty() && !bad.exists(), "{out}");
}

/// The planner's flags change what is timed as they change an episode: the episode a
/// bench times at `--horizon 5 --samples 8` is that run's, `mj_step` for `mj_step`; the
/// chapter's Python reference is at its own settings only.
#[test]
fn bench_times_the_planner_its_flags_ask_for() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("cartpole.csv");
    let flags = ["--horizon", "5", "--samples", "8"];
    let bench = [
        &["bench", "--steps", "3", "--repeats", "1", "--plan-calls", "2", "--threads", "1", "--methods", "cem"][..],
        &["--csv", csv.to_str().unwrap()],
        &flags,
    ]
    .concat();
    let (code, out, err) = mpc(dir.path(), &bench);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("one rollout (H 5 = 10 mj_steps)"), "{out}");
    assert!(out.contains("1 thread(s), 16 rollouts"), "8 samples x the chapter's 2 iterations: {out}");
    let rows = std::fs::read_to_string(&csv).unwrap();
    let row: Vec<&str> = rows.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(row[1], "rust:cartpole", "not the chapter's settings: {row:?}");
    let run = [&["--steps", "3", "--method", "cem", "--json", "--no-rrd"][..], &flags].concat();
    let (code, json, err) = mpc(dir.path(), &run);
    assert_eq!(code, Some(0), "{err}");
    let json: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(row[5], json["mj_steps"].to_string(), "{row:?}");

    let python = [&["bench", "--python", "python3", "--samples", "8"][..]].concat();
    let (code, _, err) = mpc(dir.path(), &python);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("--python times the chapter's reference"), "{err}");
    let (code, _, err) = mpc(dir.path(), &["bench", "--compensate-latency"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("changes nothing in a bench"), "{err}");
}
