//! Online identification: the world's transitions pin down a scaled parameter through
//! the engine, the planner then plans through the estimate, the runs repeat bit for bit
//! on any thread count, and bad flags are one clear error.

mod common;

use common::{assert_each_fails, asset, run_json, run_mpc_in};
use mpc_core::control::identify::{estimate_factor, prediction_error, scaled, Transition};
use mpc_core::{run_mpc_identifying, Cartpole, Data, Identify, Model, Parameter, PlannerConfig, Task};

fn cartpole() -> Model {
    Model::from_xml(asset("cartpole.xml")).unwrap()
}

/// 20 transitions of the true world under a pushing, swinging action sequence.
fn recorded(world: &Model, task: &Cartpole) -> Vec<Transition> {
    let mut data = Data::new(world).unwrap();
    task.reset(&mut data).unwrap();
    (0..20)
        .map(|t| {
            let before = data.snapshot();
            let action = vec![if t % 8 < 4 { 0.8 } else { -0.6 }];
            mpc_core::step_task(&mut data, task, &action).unwrap();
            Transition { before, action: data.ctrl().to_vec(), after: (data.qpos().to_vec(), data.qvel().to_vec()) }
        })
        .collect()
}

#[test]
fn the_identifier_recovers_a_known_scaling_from_a_short_recording() {
    let world = cartpole();
    let task = Cartpole::new(&world).unwrap();
    let transitions = recorded(&world, &task);
    let pole = world.body_index("pole").unwrap();
    for (parameter, belief) in [(Parameter::BodyLength(pole), 2.0), (Parameter::Gear, 0.25), (Parameter::Gear, 3.0)] {
        let believed = scaled(&world, parameter, belief).unwrap();
        assert!(prediction_error(&believed, &task, &transitions).unwrap() > 1e-4, "{parameter:?}: the belief is wrong");
        let factor = estimate_factor(&believed, &task, parameter, (0.1, 10.0), &transitions).unwrap();
        assert!((factor * belief - 1.0).abs() < 1e-4, "{parameter:?} x {belief}: estimated {factor}");
    }
    assert_eq!(prediction_error(&world, &task, &transitions).unwrap(), 0.0, "the true model predicts exactly");
}

#[test]
fn identification_runs_repeat_bit_for_bit_on_one_two_and_three_threads() {
    let world = cartpole();
    let task = Cartpole::new(&world).unwrap();
    let pole = Parameter::BodyLength(world.body_index("pole").unwrap());
    let belief = scaled(&world, pole, 2.0).unwrap();
    let config = PlannerConfig { samples: 12, ..PlannerConfig::default() };
    let identify = Identify { parameters: vec![pole], range: (0.1, 10.0), every: 5, window: 10 };
    let run = |threads| {
        let mut env = Data::new(&world).unwrap();
        let noise = config.noise.seeded(0, config.beta);
        run_mpc_identifying(&mut env, &belief, threads, &task, &config, 25, noise, identify.clone(), &mut ()).unwrap()
    };
    let one = run(1);
    let estimates = &one.1.estimates;
    assert_eq!(estimates.iter().map(|e| e.0).collect::<Vec<_>>(), [0, 5, 10, 15, 20]);
    assert!((estimates[1].1[0] - 0.5).abs() < 1e-3, "estimated {estimates:?}");
    assert_eq!(one.1.mj_steps, 42 * (5 + 10 + 10 + 10) * 2, "golden-section evaluations x transitions x frame skip");
    for threads in [2, 3] {
        assert_eq!(run(threads), one, "{threads} threads");
    }
}

#[test]
fn the_identifying_planner_holds_the_pole_where_the_wrong_model_drops_it() {
    let wrong = ["--method", "mppi", "--model-error", "pole-length=2", "--no-rrd"];
    assert!(run_json(&wrong)["mpc"]["upright_frac"].as_f64().unwrap() < 0.5);
    let v = run_json(&[&wrong[..], &["--identify", "pole-length"]].concat());
    assert_eq!(v["mpc"]["upright_frac"], 1.0, "{v}");
    let of_truth = v["identify"]["estimates_of_truth"].as_array().unwrap();
    assert_eq!(of_truth[0][1][0], 2.0, "it starts from its belief");
    let at_10 = of_truth[1][1][0].as_f64().unwrap();
    assert_eq!(of_truth[1][0], 10);
    assert!((at_10 - 1.0).abs() < 0.02, "within 2% of the truth after 10 steps: {at_10}");
    assert!(v["identify"]["mj_steps"].as_u64().unwrap() > 0);
}

#[test]
fn the_trajectory_file_carries_the_estimate_in_force_at_every_step() {
    let dir = tempfile::tempdir().unwrap();
    let args = ["--model-error", "gear=0.5", "--identify", "gear", "--identify-every", "5", "--steps", "12"];
    let out = run_mpc_in(dir.path(), &[&args[..], &["--samples", "8", "--no-rrd", "--trajectory", "t.csv"]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let csv = std::fs::read_to_string(dir.path().join("t.csv")).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().ends_with(",upright_cos,estimate_gear"));
    let estimates: Vec<f64> = lines.map(|l| l.rsplit(',').next().unwrap().parse().unwrap()).collect();
    assert_eq!(estimates.len(), 12);
    assert!(estimates[..5].iter().all(|&e| e == 1.0), "the belief until the first estimate: {estimates:?}");
    assert!(estimates[5..].iter().all(|&e| (e * 0.5 - 1.0).abs() < 1e-3), "then the truth: {estimates:?}");
}

#[test]
fn two_parameters_are_found_together() {
    let world = cartpole();
    let task = Cartpole::new(&world).unwrap();
    let transitions = recorded(&world, &task);
    let pole = Parameter::BodyLength(world.body_index("pole").unwrap());
    let parameters = [pole, Parameter::Gear];
    let believed = mpc_core::control::identify::scaled_all(&world, &parameters, &[2.0, 0.5]).unwrap();
    let (found, evaluations) = mpc_core::control::identify::estimate_factors(
        &believed,
        &task,
        &parameters,
        (0.1, 10.0),
        &[1.0, 1.0],
        &transitions,
    )
    .unwrap();
    assert!(evaluations > 3, "{evaluations} evaluations");
    assert!((found[0] * 2.0 - 1.0).abs() < 1e-3 && (found[1] * 0.5 - 1.0).abs() < 1e-3, "found {found:?}");
}

#[test]
fn bad_identification_flags_are_one_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], i32, &str)] = &[
        (&["--identify", "pole-width"][..], 2, "invalid value"),
        (&["--identify", "gear", "--identify-range", "2..1"], 2, "inverted"),
        (&["--identify", "gear", "--identify-range", "0..1"], 2, "must be finite, > 0"),
        (&["--identify", "gear", "--identify-every", "0"], 1, "every >= 1"),
        (&["--identify", "gear", "--ensemble", "gear=1..2"], 2, "cannot be used with"),
        (&["--identify-every", "3"], 2, "--identify"),
    ];
    assert_each_fails(dir.path(), cases, &["--steps", "3", "--samples", "4", "--no-rrd"]);
}
