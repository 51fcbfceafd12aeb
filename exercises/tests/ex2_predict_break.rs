//! ex2_predict_break: the claim of option B, on exactly the commands the exercise's
//! README gives: a three-step horizon never brings the pole up, from the same start as
//! an unbroken run that does; three samples fail the same way.

use exercises::readme::commands;
mod common;

use common::run_json;
use serde_json::Value;

fn metric(v: &Value, who: &str, name: &str) -> f64 {
    v[who][name].as_f64().unwrap_or_else(|| panic!("{who}.{name} is a number: {v}"))
}

/// The README's ex2 runs that break `what` or nothing, as (command, JSON), in order.
fn ex2_runs(what: &str) -> Vec<(String, Value)> {
    let runs = commands("ex2_predict_break");
    assert!(runs.len() >= 3, "exercises/README.md gives ex2 an unbroken run and broken ones: {runs:?}");
    runs.iter()
        .filter(|args| match args.iter().position(|a| a == "--break") {
            Some(i) => args.get(i + 1).is_some_and(|b| b == what),
            None => true,
        })
        .map(|args| {
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            (format!("mpc {}", args.join(" ")), run_json(&args))
        })
        .collect()
}

/// Checks every broken run with `--break what` against the unbroken one; returns how many.
fn check_broken(runs: &[(String, Value)], what: &str, field: &str) -> usize {
    let (unbroken_cmd, unbroken) = runs.iter().find(|(_, v)| v["break"].is_null()).expect("an unbroken run");
    assert_eq!(metric(unbroken, "mpc", "upright_frac"), 1.0, "{unbroken_cmd}: {unbroken}");
    let mut count = 0;
    for (cmd, v) in runs.iter().filter(|(_, v)| v["break"] == what) {
        let tag = format!("{cmd}: {v}");
        assert_eq!(v["seed"], unbroken["seed"], "same start as the unbroken run: {tag}");
        assert_eq!(v[field].as_u64(), Some(3), "{tag}");
        // B, not A (no change) nor C (about half): the pole never comes up at all
        assert_eq!(metric(v, "mpc", "upright_frac"), 0.0, "{tag}");
        assert!(v["mpc"]["first_upright_step"].is_null(), "{tag}");
        assert!(metric(v, "mpc", "mean_cost") > metric(unbroken, "mpc", "mean_cost"), "{tag}");
        count += 1;
    }
    count
}

#[test]
fn ex2_a_three_step_horizon_never_brings_the_pole_up() {
    let runs = ex2_runs("horizon");
    assert_eq!(check_broken(&runs, "horizon", "horizon"), 2, "ex2 breaks the horizon of CEM and MPPI");
}

#[test]
fn ex2_three_samples_never_bring_the_pole_up_either() {
    let runs = ex2_runs("samples");
    assert_eq!(check_broken(&runs, "samples", "samples"), 1, "ex2's follow-up is --break samples");
}
