//! `mpc sweep` reports exactly what the single runs report.

mod common;

use common::{run_json, run_mpc};
use serde_json::Value;

fn without_wall(mut v: Value) -> Value {
    v.as_object_mut().unwrap().remove("wall_s");
    v
}

#[test]
fn a_sweep_matches_the_single_runs() {
    let out = run_mpc(&["sweep", "--seeds", "0..=1", "--methods", "cem,mppi", "--steps", "60", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let lines: Vec<Value> =
        String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 4);
    let mut i = 0;
    for method in ["cem", "mppi"] {
        for seed in ["0", "1"] {
            let single = run_json(&["--method", method, "--seed", seed, "--steps", "60", "--no-rrd"]);
            assert_eq!(without_wall(lines[i].clone()), without_wall(single), "{method} seed {seed}");
            i += 1;
        }
    }
}

#[test]
fn the_table_has_one_row_per_run() {
    let out = run_mpc(&["sweep", "--seeds", "3,4", "--methods", "mppi", "--steps", "30", "--samples", "8"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 2, "{text}");
    assert!(rows[0].starts_with("MPPI") && rows[0].split_whitespace().nth(1) == Some("3"), "{text}");
    assert!(out.stderr.is_empty(), "no progress bar when stderr is not a terminal");
}
