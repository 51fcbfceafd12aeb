//! The chapter's claims, checked on the real binary: MPC swings the pole up and holds
//! it with zero learning; a crippled plan never does; random never does.

mod common;

use common::run_json;
use serde_json::Value;

fn frac(v: &Value, who: &str) -> f64 {
    v[who]["upright_frac"].as_f64().unwrap()
}
fn cost(v: &Value, who: &str) -> f64 {
    v[who]["mean_cost"].as_f64().unwrap()
}

#[test]
fn cem_mppi_and_ps_swing_up_and_hold_for_seeds_0_1_2() {
    for method in ["cem", "mppi", "ps"] {
        for seed in ["0", "1", "2"] {
            let v = run_json(&["--method", method, "--seed", seed]);
            let tag = format!("{method} seed {seed}: {v}");
            assert_eq!(frac(&v, "mpc"), 1.0, "{tag}");
            assert_eq!(frac(&v, "random"), 0.0, "{tag}");
            // Far below random: the chapter's 1.21 against 1.99.
            assert!(cost(&v, "mpc") < 1.45, "{tag}");
            assert!(cost(&v, "random") > 1.8, "{tag}");
            let first = v["mpc"]["first_upright_step"].as_u64().expect("the pole comes up");
            assert!((50..100).contains(&first), "{tag}");
            assert_eq!(v["mj_steps"].as_u64(), Some(120 * 2 * 64 * 25 * 2 + 240), "{tag}");
        }
    }
}

#[test]
fn a_crippled_plan_never_brings_the_pole_up() {
    for brk in ["horizon", "samples"] {
        for method in ["cem", "mppi"] {
            for seed in ["0", "1", "2"] {
                let v = run_json(&["--method", method, "--seed", seed, "--break", brk]);
                let tag = format!("--break {brk} {method} seed {seed}: {v}");
                assert_eq!(frac(&v, "mpc"), 0.0, "{tag}");
                assert_eq!(frac(&v, "random"), 0.0, "{tag}");
                assert_eq!(v["break"], brk, "{tag}");
                let (h, n) = (v["horizon"].as_u64().unwrap(), v["samples"].as_u64().unwrap());
                assert_eq!(if brk == "horizon" { h } else { n }, 3, "{tag}");
            }
        }
    }
}
