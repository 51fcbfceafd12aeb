//! Fewer rollouts: the icem preset does the chapter's task on 2.3% of its model steps;
//! every opt-in option keeps same seed, same bits, for any thread count; the memory and
//! the nominal are really evaluated; `mpc budget` reports what the single runs report.

mod common;

use std::fs;

use common::{asset, run_json, run_mpc as run_bin};
use mpc_core::{
    run_mpc, run_mpc_with, Cartpole, Controller, Data, Interp, Iteration, Method, Model, NoiseKind, Observer,
    PlannerConfig, RecordedNoise, Recorder, Sim, Spline, Task, WarmStart,
};
use ndarray::{Array2, Array3, Axis};
use serde_json::Value;

fn cartpole() -> Model {
    Model::from_xml(asset("cartpole.xml")).unwrap()
}

#[test]
fn the_icem_preset_swings_up_seeds_0_1_2_on_a_fortieth_of_the_model_steps() {
    for seed in ["0", "1", "2"] {
        let v = run_json(&["--preset", "icem", "--seed", seed, "--no-rrd"]);
        let tag = format!("icem seed {seed}: {v}");
        assert_eq!(v["mpc"]["upright_frac"], 1.0, "{tag}");
        assert_eq!(v["random"]["upright_frac"], 0.0, "{tag}");
        assert!(v["mpc"]["mean_cost"].as_f64().unwrap() < 1.45, "{tag}");
        let first = v["mpc"]["first_upright_step"].as_u64().expect("the pole comes up");
        assert!((50..100).contains(&first), "{tag}");
        // N 3, iters 1: 120 steps x 2 mj_steps x H 25 x 3 = 18,000, 2.3% of the default's 768,000
        assert_eq!(v["sim_mj_steps"], 18_000, "{tag}");
        assert_eq!(
            (v["preset"].as_str(), v["noise"].as_str(), v["samples"].as_u64()),
            (Some("icem"), Some("colored"), Some(3))
        );
    }
}

#[test]
fn flags_given_explicitly_win_over_the_preset() {
    let v = run_json(&["--preset", "icem", "--samples", "5", "--beta", "2", "--steps", "5", "--no-rrd"]);
    assert_eq!((v["samples"].as_u64(), v["iters"].as_u64(), v["beta"].as_f64()), (Some(5), Some(1), Some(2.0)), "{v}");
    assert_eq!((v["noise"].as_str(), v["keep_elites"].as_f64()), (Some("colored"), Some(0.3)), "{v}");
    let v = run_json(&["--preset", "icem", "--noise", "white", "--keep-elites", "0", "--steps", "5", "--no-rrd"]);
    assert_eq!(
        (v["noise"].as_str(), v["keep_elites"].as_f64(), v["samples"].as_u64()),
        (Some("white"), Some(0.0), Some(3))
    );
    // and without a preset every flag keeps the chapter's default
    let v = run_json(&["--steps", "5", "--no-rrd"]);
    assert_eq!((v["samples"].as_u64(), v["noise"].as_str(), v["knots"].as_u64()), (Some(64), Some("white"), Some(0)));
    assert_eq!((v["preset"].clone(), v["nominal"].as_bool()), (Value::Null, Some(false)));
}

/// The trajectory and the JSON (less wall_s and threads) of one small run.
fn bits(dir: &std::path::Path, name: &str, args: &[&str]) -> (Vec<u8>, Value) {
    let path = dir.join(name);
    let mut all = vec!["--json", "--no-rrd", "--seed", "4", "--steps", "40", "--trajectory", path.to_str().unwrap()];
    all.extend_from_slice(args);
    let out = run_bin(&all);
    assert!(out.status.success(), "{all:?}: {}", String::from_utf8_lossy(&out.stderr));
    let mut json: Value = serde_json::from_slice(&out.stdout).unwrap();
    json.as_object_mut().unwrap().remove("wall_s");
    json.as_object_mut().unwrap().remove("threads");
    (fs::read(path).unwrap(), json)
}

#[test]
fn every_option_gives_the_same_bits_twice_and_for_any_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let small = ["--samples", "8"];
    let options: [&[&str]; 8] = [
        &["--noise", "colored"],
        &["--noise", "colored", "--beta", "0"],
        &["--keep-elites", "0.5"],
        &["--nominal"],
        &["--knots", "5"],
        &["--knots", "4", "--interp", "zero"],
        &["--preset", "icem"],
        &["--preset", "spline", "--method", "mppi", "--iters", "2", "--keep-elites", "1", "--noise", "colored"],
    ];
    let plain = bits(dir.path(), "plain.csv", &small);
    for (i, option) in options.iter().enumerate() {
        let mut args = small.to_vec();
        args.extend_from_slice(option);
        let one = bits(dir.path(), &format!("{i}-1.csv"), &[&args[..], &["--threads", "1"]].concat());
        let again = bits(dir.path(), &format!("{i}-1b.csv"), &[&args[..], &["--threads", "1"]].concat());
        assert_eq!(one, again, "{option:?}: two runs differ");
        for threads in ["2", "3"] {
            let other = bits(dir.path(), &format!("{i}-{threads}.csv"), &[&args[..], &["--threads", threads]].concat());
            assert_eq!(one, other, "{option:?}: {threads} threads differ from 1");
        }
        assert_ne!(one.0, plain.0, "{option:?} changes nothing: is it wired in?");
    }
}

/// Keeps every iteration's samples.
#[derive(Default)]
struct Samples(Vec<Array3<f64>>);

impl Observer for Samples {
    fn on_iteration(&mut self, iteration: &Iteration<'_>) {
        self.0.push(iteration.samples.to_owned());
    }
}

#[test]
fn kept_elites_are_shifted_into_the_next_step_and_evaluated_there() {
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    for (knots, method) in [(0, Method::Cem), (5, Method::Mppi), (6, Method::Ps)] {
        let config = PlannerConfig { method, samples: 10, iters: 2, keep_elites: 1.0, knots, ..Default::default() };
        let (n_kept, spline) = (config.n_kept(), config.spline().unwrap());
        assert_eq!(n_kept, 1);
        let mut sim = Sim::new(&model, 1).unwrap();
        let mut world = Data::new(&model).unwrap();
        task.reset(&mut world).unwrap();
        let mut controller = Controller::new(&mut sim, &task, config.clone(), NoiseKind::White.seeded(2, 2.0)).unwrap();
        let mut seen = Samples::default();
        let mut expected: Option<Array3<f64>> = None;
        for _ in 0..6 {
            let action = controller.act(&world.snapshot(), &mut seen).unwrap();
            let plan = controller.last_plan().unwrap().clone();
            let (first, second) = (&seen.0[seen.0.len() - 2], &seen.0[seen.0.len() - 1]);
            if let Some(kept) = &expected {
                // last step's best, shifted one tick (and read at the knots), is the last sample
                let kept = spline.actions_of(spline.knots_of_all(kept.view()));
                assert_eq!(first.index_axis(Axis(0), 9), kept.index_axis(Axis(0), 0), "{method} knots {knots}");
            }
            // within the step: the first iteration's elite is the second's last sample
            let best = plan_best(first, &mut Sim::new(&model, 1).unwrap(), &task, &world);
            assert_eq!(second.index_axis(Axis(0), 9), best, "{method} knots {knots}");
            assert_eq!(plan.elites.dim(), (n_kept, 25, 1));
            let mut warm = WarmStart { mean: plan.mean.clone(), elites: plan.elites.clone() };
            warm.shift();
            assert_eq!(controller.warm(), &warm, "the controller carries the shifted elites");
            expected = Some(warm.elites);
            mpc_core::step_model(&mut world, &action, task.frame_skip()).unwrap();
        }
    }
}

/// The lowest-cost sequence of `samples` from the world's state, scored afresh.
fn plan_best(samples: &Array3<f64>, sim: &mut Sim<&Model>, task: &Cartpole, world: &Data<&Model>) -> Array2<f64> {
    let mut costs = vec![0.0; samples.len_of(Axis(0))];
    sim.rollout_costs(task, &world.snapshot(), samples.view(), &mut costs, &mut []).unwrap();
    let best = mpc_core::elite_indices(ndarray::ArrayView1::from(&costs), 1)[0];
    samples.index_axis(Axis(0), best).to_owned()
}

#[test]
fn the_nominal_is_the_first_sample_and_spline_samples_pass_through_their_knots() {
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    let config = PlannerConfig {
        method: Method::Mppi,
        samples: 6,
        iters: 1,
        nominal: true,
        knots: 5,
        interp: Interp::Linear,
        ..Default::default()
    };
    let mut sim = Sim::new(&model, 2).unwrap();
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let mut controller = Controller::new(&mut sim, &task, config, NoiseKind::Colored.seeded(1, 2.0)).unwrap();
    let spline = Spline::new(5, Interp::Linear, 25).unwrap();
    let mut seen = Samples::default();
    for _ in 0..5 {
        let warm = controller.warm().mean.clone();
        let action = controller.act(&world.snapshot(), &mut seen).unwrap();
        let samples = seen.0.last().unwrap();
        let nominal = spline.plan_of(spline.knots_of(warm.view()).view());
        assert_eq!(samples.index_axis(Axis(0), 0), nominal, "sample 0 is the warm start at its knots");
        // every sample is a straight line between knots 6 steps apart
        for seq in samples.outer_iter() {
            let a = seq.column(0);
            for t in 1..6 {
                assert!((a[t] - (a[0] + (a[6] - a[0]) * t as f64 / 6.0)).abs() < 1e-12, "{a}");
            }
        }
        mpc_core::step_model(&mut world, &action, task.frame_skip()).unwrap();
    }
}

#[test]
fn recorded_colored_noise_replays_the_run_and_knots_ask_for_fewer_draws() {
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    let config = PlannerConfig {
        samples: 4,
        iters: 1,
        noise: NoiseKind::Colored,
        keep_elites: 0.3,
        knots: 5,
        ..Default::default()
    };
    let mut env = Data::new(&model).unwrap();
    let mut sim = Sim::new(&model, 2).unwrap();
    let default = run_mpc(&mut env, &mut sim, &task, &config, 20, 9, &mut ()).unwrap();
    let mut recorder = Recorder::new(NoiseKind::Colored.seeded(9, config.beta));
    let recorded = run_mpc_with(&mut env, &mut sim, &task, &config, 20, &mut recorder, &mut ()).unwrap();
    assert_eq!(recorder.draws.len(), 20 * 4 * 5, "one (N, K, nu) block per iteration");
    let mut replay = RecordedNoise::new(recorder.draws.clone());
    let replayed = run_mpc_with(&mut env, &mut sim, &task, &config, 20, &mut replay, &mut ()).unwrap();
    assert_eq!(default, recorded);
    assert_eq!(default, replayed);
    let white = PlannerConfig { noise: NoiseKind::White, ..config };
    assert_ne!(default, run_mpc(&mut env, &mut sim, &task, &white, 20, 9, &mut ()).unwrap());
}

#[test]
fn out_of_range_options_are_named_errors_and_unknown_values_usage_errors() {
    for (args, name) in [
        (&["--beta", "9"][..], "beta"),
        (&["--beta", "-1"], "beta"),
        (&["--keep-elites", "2"], "keep_elites"),
        (&["--knots", "30"], "knots"),
        (&["--knots", "1", "--interp", "linear"], "knots"),
        (&["budget", "--samples", "4"], "--samples"),
    ] {
        let out = run_bin(args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.starts_with("error: ") && err.contains(name), "{args:?}: {err}");
    }
    for args in [&["--noise", "pink"][..], &["--interp", "cubic"], &["--preset", "fast"]] {
        assert_eq!(run_bin(args).status.code(), Some(2), "{args:?}");
    }
}

#[test]
fn budget_reports_what_the_single_runs_report() {
    let grid = ["--sample-grid", "2,3", "--iter-grid", "1", "--no-default", "--json"];
    let out = run_bin(&[&["budget", "--seeds", "0,1", "--methods", "cem", "--presets", "icem"][..], &grid].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rows: Vec<Value> =
        String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(rows.len(), 1, "{rows:?}");
    let row = &rows[0];
    let n = row["samples"].as_u64().expect("N 2 or 3 holds on seeds 0 and 1");
    assert_eq!(row["model_mj_steps"].as_u64(), Some(120 * 2 * 25 * n));
    assert_eq!(row["share_of_default"].as_f64(), Some((120 * 2 * 25 * n) as f64 / 768_000.0));
    let singles: Vec<Value> = ["0", "1"]
        .iter()
        .map(|s| run_json(&["--preset", "icem", "--samples", &n.to_string(), "--seed", s, "--no-rrd"]))
        .collect();
    assert!(singles.iter().all(|v| v["mpc"]["upright_frac"] == 1.0));
    let mean = singles.iter().map(|v| v["mpc"]["mean_cost"].as_f64().unwrap()).sum::<f64>() / 2.0;
    assert_eq!(row["mean_cost"].as_f64(), Some(mean));
    if n == 3 {
        let at_two = run_json(&["--preset", "icem", "--samples", "2", "--seed", "0", "--no-rrd"]);
        let at_two_1 = run_json(&["--preset", "icem", "--samples", "2", "--seed", "1", "--no-rrd"]);
        assert!(
            at_two["mpc"]["upright_frac"] != 1.0 || at_two_1["mpc"]["upright_frac"] != 1.0,
            "2 would have been smaller"
        );
    }
}

#[test]
fn budget_starts_with_the_chapters_default_as_the_reference() {
    let args =
        ["budget", "--seeds", "0", "--methods", "ps", "--presets", "spline", "--sample-grid", "4", "--steps", "30"];
    let out = run_bin(&[&args[..], &["--iter-grid", "1", "--json"]].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rows: Vec<Value> =
        String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let labels: Vec<_> = rows.iter().map(|r| (r["preset"].as_str().unwrap(), r["iters"].as_u64().unwrap())).collect();
    assert_eq!(labels, [("default", 2), ("spline", 1)], "{rows:?}");
    // 30 steps are too few to swing up: no N holds, and the row says so
    assert!(rows.iter().all(|r| r["samples"].is_null() && r["mean_cost"].is_null()), "{rows:?}");
    let table = run_bin(&[&args[..], &["--iter-grid", "1"]].concat());
    let text = String::from_utf8(table.stdout).unwrap();
    assert!(text.lines().nth(1).unwrap().contains("no N up to 64 held all 1 seeds"), "{text}");
}

/// A gradient step adds `mj_step`s of its own (finite differences, line search), which
/// N x H x iters does not count: the shares are read against what the default measured.
#[test]
fn budget_reads_shares_against_the_defaults_measured_work_with_a_gradient_step() {
    let args = ["budget", "--task", "particle", "--gradient-iters", "1", "--seeds", "0", "--methods", "cem"];
    let grid = ["--presets", "chapter", "--sample-grid", "64", "--iter-grid", "2", "--json", "--threads", "1"];
    let out = run_bin(&[&args[..], &grid].concat());
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rows: Vec<Value> =
        String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(rows.len(), 2, "{rows:?}");
    let sampling_only = 250 * 2 * 25 * 64 * 2;
    for row in &rows {
        assert!(row["model_mj_steps"].as_u64().expect("the particle holds seed 0") > sampling_only, "{row}");
        assert_eq!(row["share_of_default"].as_f64(), Some(1.0), "the same settings as the default: {row}");
    }
}
