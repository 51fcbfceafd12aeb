//! Same seed, same bits: the trajectory file and the JSON (but wall_s) of two runs match.

mod common;

use std::fs;

use common::run_mpc;
use serde_json::Value;

fn run_with_trajectory(dir: &std::path::Path, name: &str, extra: &[&str]) -> (Vec<u8>, Value) {
    let path = dir.join(name);
    let mut args = vec!["--json", "--seed", "1", "--trajectory", path.to_str().unwrap()];
    args.extend_from_slice(extra);
    let out = run_mpc(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let mut json: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(json["wall_s"].as_f64().unwrap() > 0.0);
    json.as_object_mut().unwrap().remove("wall_s");
    (fs::read(path).unwrap(), json)
}

#[test]
fn the_same_command_twice_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for method in ["cem", "mppi"] {
        let a = run_with_trajectory(dir.path(), &format!("{method}-a.csv"), &["--method", method]);
        let b = run_with_trajectory(dir.path(), &format!("{method}-b.csv"), &["--method", method]);
        assert_eq!(a.0, b.0, "{method}: trajectories differ");
        assert_eq!(a.1, b.1, "{method}: JSON differs");
    }
}

#[test]
fn trajectory_rows_parse_back_and_match_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, json) = run_with_trajectory(dir.path(), "t.csv", &["--method", "mppi"]);
    let text = String::from_utf8(csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("step,action,x,theta,xdot,thetadot,cost,upright_cos"));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|f| f.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 120);
    for (t, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), 8);
        assert_eq!(row[0], t as f64);
        assert!((-1.0..=1.0).contains(&row[1]), "action out of range: {row:?}");
        assert_eq!(row[7].to_bits(), row[3].cos().to_bits(), "upright_cos is cos(theta)");
    }
    let mean_cost = rows.iter().map(|r| r[6]).sum::<f64>() / rows.len() as f64;
    assert_eq!(mean_cost.to_bits(), json["mpc"]["mean_cost"].as_f64().unwrap().to_bits());
}

#[test]
fn any_thread_count_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for method in ["cem", "mppi"] {
        let one = run_with_trajectory(dir.path(), &format!("{method}-1.csv"), &["--method", method, "--threads", "1"]);
        for threads in ["2", "3", "8"] {
            let name = format!("{method}-{threads}.csv");
            let (csv, mut json) = run_with_trajectory(dir.path(), &name, &["--method", method, "--threads", threads]);
            assert_eq!(json.as_object_mut().unwrap().remove("threads").unwrap(), threads.parse::<u64>().unwrap());
            let mut expected = one.1.clone();
            expected.as_object_mut().unwrap().remove("threads");
            assert_eq!(csv, one.0, "{method}: trajectory with {threads} threads differs from 1");
            assert_eq!(json, expected, "{method}: JSON with {threads} threads differs from 1");
        }
    }
}
