//! The honest ceiling, runnable: the planner dreams through its own model, which may
//! differ from the world's.

mod common;

use common::{asset, run_json, run_mpc};
use serde_json::Value;

fn results(mut v: Value) -> Value {
    for key in ["wall_s", "plan_model", "model_error"] {
        v.as_object_mut().unwrap().remove(key);
    }
    v
}

#[test]
fn the_same_model_for_the_planner_changes_nothing() {
    let model = asset("cartpole.xml");
    let default = run_json(&["--method", "mppi", "--steps", "60", "--no-rrd"]);
    let same = run_json(&["--method", "mppi", "--steps", "60", "--no-rrd", "--plan-model", model.to_str().unwrap()]);
    let unit = run_json(&["--method", "mppi", "--steps", "60", "--no-rrd", "--model-error", "gear=1"]);
    assert_eq!(same["plan_model"].as_str(), model.to_str());
    assert_eq!(unit["model_error"], serde_json::json!(["gear=1"]));
    assert_eq!(results(same), results(default.clone()));
    assert_eq!(results(unit), results(default));
}

#[test]
fn a_planner_model_four_times_too_long_never_swings_the_pole_up() {
    for method in ["cem", "ps"] {
        let exact = run_json(&["--method", method, "--no-rrd"]);
        let wrong = run_json(&["--method", method, "--no-rrd", "--model-error", "pole-length=4"]);
        assert_eq!(exact["mpc"]["upright_frac"], 1.0, "{method}");
        assert_eq!(wrong["mpc"]["upright_frac"], 0.0, "{method}: {wrong}");
        assert_eq!(wrong["random"], exact["random"], "the world is the same");
    }
}

#[test]
fn a_plan_model_of_another_shape_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let other = dir.path().join("other.xml");
    let xml = std::fs::read_to_string(asset("cartpole.xml")).unwrap().replace("name=\"hinge\"", "name=\"elbow\"");
    std::fs::write(&other, xml).unwrap();
    let out = run_mpc(&["--no-rrd", "--plan-model", other.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not have the world's joints"));
}
