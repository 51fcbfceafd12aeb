//! ex1_predict_planning: the claim of option C, on exactly the commands the exercise's
//! README gives: with no learning, MPC swings the pole up and holds it, for CEM and
//! MPPI, and the random baseline of the same run does not.

use exercises::readme::commands;
mod common;

use common::run_json;
use serde_json::Value;

fn metric(v: &Value, who: &str, name: &str) -> f64 {
    v[who][name].as_f64().unwrap_or_else(|| panic!("{who}.{name} is a number: {v}"))
}

#[test]
fn ex1_mpc_swings_up_with_no_learning_and_random_does_not() {
    let runs = commands("ex1_predict_planning");
    assert_eq!(runs.len(), 2, "exercises/README.md gives ex1 two commands (CEM, MPPI): {runs:?}");
    let mut methods = Vec::new();
    for args in &runs {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let v = run_json(&args);
        let tag = format!("mpc {}: {v}", args.join(" "));
        methods.push(v["method"].as_str().expect("method").to_string());
        assert_eq!(v["break"], Value::Null, "{tag}");
        // not A, not B: the pole comes up and stays up ...
        assert_eq!(metric(&v, "mpc", "upright_frac"), 1.0, "{tag}");
        assert!(v["mpc"]["first_upright_step"].is_u64(), "{tag}");
        // ... which random, in the same run, never does ...
        assert_eq!(metric(&v, "random", "upright_frac"), 0.0, "{tag}");
        // ... at a cost far below random's (the chapter: 1.21 against 1.99)
        assert!(metric(&v, "mpc", "mean_cost") < 0.75 * metric(&v, "random", "mean_cost"), "{tag}");
    }
    methods.sort();
    assert_eq!(methods, ["cem", "mppi"], "ex1 runs both methods");
}
