//! The library on the shipped model: exact rewinds, the update rules, named errors.

mod common;

use common::asset;
use mpc_core::{cem_update, mppi_update, rollout_cost, Cartpole, Data, Error, Model, Task};
use ndarray::{array, Array2, Array3};

fn cartpole() -> Model {
    Model::from_xml(asset("cartpole.xml")).expect("the shipped model loads")
}

fn sequence(h: usize, phase: f64) -> Array2<f64> {
    Array2::from_shape_fn((h, 1), |(t, _)| (0.3 * t as f64 + phase).sin())
}

#[test]
fn a_rollout_depends_only_on_its_start_and_its_actions() {
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    // a start somewhere in the middle of a swing
    for t in 0..30 {
        mpc_core::step_model(&mut world, &[if t % 10 < 5 { 1.0 } else { -1.0 }], 2).unwrap();
    }
    let start = world.snapshot();
    let seq = sequence(25, 0.0);

    let mut fresh = Data::new(&model).unwrap();
    let fresh_cost = rollout_cost(&mut fresh, &task, &start, seq.view()).unwrap();
    let fresh_end = fresh.snapshot();

    let mut used = Data::new(&model).unwrap();
    for k in 0..20 {
        rollout_cost(&mut used, &task, &start, sequence(25, k as f64).view()).unwrap();
    }
    let used_cost = rollout_cost(&mut used, &task, &start, seq.view()).unwrap();
    assert_eq!(fresh_cost.to_bits(), used_cost.to_bits());
    assert_eq!(fresh_end, used.snapshot());
    assert!(fresh_end.qpos.iter().zip(&start.qpos).any(|(a, b)| a != b), "the rollout moved the model");
}

#[test]
fn cem_with_one_elite_and_mppi_near_zero_temperature_both_pick_the_best_sample() {
    let samples = Array3::from_shape_fn((5, 4, 1), |(i, t, _)| ((i * 7 + t * 3) % 11) as f64 / 5.0 - 1.0);
    let costs = array![3.0, 1.5, 0.25, 2.0, 0.75];
    let best = samples.index_axis(ndarray::Axis(0), 2).to_owned();
    let (cem_mean, cem_std) = cem_update(samples.view(), costs.view(), 1);
    let mppi_mean = mppi_update(samples.view(), costs.view(), 1e-3);
    assert_eq!(cem_mean, best);
    assert!(cem_std.iter().all(|&s| s == mpc_core::planner::CEM_STD_FLOOR));
    assert!((&mppi_mean - &best).iter().all(|d| d.abs() < 1e-12), "{mppi_mean} vs {best}");
    // and at a warm temperature MPPI really averages: it is not the best sample
    let warm = mppi_update(samples.view(), costs.view(), 10.0);
    assert!((&warm - &best).iter().any(|d| d.abs() > 1e-3));
}

#[test]
fn cem_refits_to_the_elites() {
    let samples = Array3::from_shape_vec((4, 1, 1), vec![1.0, 3.0, -2.0, 10.0]).unwrap();
    let costs = array![1.0, 2.0, 5.0, 0.5];
    let (mean, std) = cem_update(samples.view(), costs.view(), 2); // elites: 10 and 1
    assert_eq!(mean[[0, 0]], 5.5);
    assert_eq!(std[[0, 0]], 4.5 + mpc_core::planner::CEM_STD_FLOOR);
}

#[test]
fn missing_joints_and_files_are_named_errors() {
    let dir = tempfile::tempdir().unwrap();
    let no_hinge = dir.path().join("no_hinge.xml");
    let xml = std::fs::read_to_string(asset("cartpole.xml")).unwrap().replace("name=\"hinge\"", "name=\"elbow\"");
    std::fs::write(&no_hinge, xml).unwrap();
    let model = Model::from_xml(&no_hinge).unwrap();
    assert!(matches!(Cartpole::new(&model), Err(Error::MissingJoint(name)) if name == "hinge"));

    let err = Model::from_xml(dir.path().join("absent.xml")).unwrap_err();
    assert!(matches!(err, Error::Load { .. }), "{err}");
    let bad = dir.path().join("bad.xml");
    std::fs::write(&bad, "<mujoco><worldbody><body></mujoco>").unwrap();
    let err = Model::from_xml(&bad).unwrap_err().to_string();
    assert!(err.contains("bad.xml") && err.len() > 30, "{err}");

    // a task file that is not there is a typed error that says it is missing
    let err = mpc_core::TaskFile::read(dir.path().join("absent.toml")).unwrap_err();
    let missing = matches!(&err, Error::Unreadable { source, .. } if source.kind() == std::io::ErrorKind::NotFound);
    assert!(missing && err.to_string().contains("absent.toml:0: (file): cannot read it"), "{err}");
}

#[test]
fn recorded_noise_replays_the_default_run_bit_for_bit() {
    use mpc_core::{run_mpc_with, Method, PlannerConfig, RecordedNoise, Recorder, SeededNoise, Sim};
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    for method in [Method::Cem, Method::Mppi, Method::Ps] {
        let config = PlannerConfig { method, samples: 16, ..Default::default() };
        let mut env = Data::new(&model).unwrap();
        let mut sim = Sim::new(&model, 2).unwrap();
        let default = mpc_core::run_mpc(&mut env, &mut sim, &task, &config, 30, 7, &mut ()).unwrap();
        let mut recorder = Recorder::new(SeededNoise::new(7));
        let recorded = run_mpc_with(&mut env, &mut sim, &task, &config, 30, &mut recorder, &mut ()).unwrap();
        assert_eq!(recorder.draws.len(), 30 * 2 * 16 * 25, "{method}: one block per iteration");
        let mut replay = RecordedNoise::new(recorder.draws.clone());
        let replayed = run_mpc_with(&mut env, &mut sim, &task, &config, 30, &mut replay, &mut ()).unwrap();
        assert_eq!(replay.remaining(), 0);
        assert_eq!(default, recorded, "{method}: recording changes nothing");
        assert_eq!(default, replayed, "{method}: the replay is the same run");
        // and other draws give another run
        let mut shifted = RecordedNoise::new(recorder.draws.iter().map(|d| -d).collect());
        let other = run_mpc_with(&mut env, &mut sim, &task, &config, 30, &mut shifted, &mut ()).unwrap();
        assert_ne!(default, other, "{method}");
    }
}

/// A 20-step cartpole episode of seed 4 at N 16, run by `run_mpc`, with what it ran on.
fn short_episode() -> (Model, Cartpole, mpc_core::PlannerConfig, mpc_core::Episode) {
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    let config = mpc_core::PlannerConfig { samples: 16, ..Default::default() };
    let episode = {
        let (mut env, mut sim) = (Data::new(&model).unwrap(), mpc_core::Sim::new(&model, 1).unwrap());
        mpc_core::run_mpc(&mut env, &mut sim, &task, &config, 20, 4, &mut ()).unwrap()
    };
    (model, task, config, episode)
}

#[test]
fn the_controller_is_the_episode_runner_in_a_users_loop() {
    use mpc_core::{Controller, SeededNoise, Sim};
    let (model, task, config, episode) = short_episode();
    let mut sim = Sim::new(&model, 1).unwrap();
    // The same episode, driven by hand the way a robot's loop would.
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let mut controller = Controller::new(&mut sim, &task, config, SeededNoise::new(4)).unwrap();
    for record in &episode.steps {
        let action = controller.act(&world.snapshot(), &mut ()).unwrap();
        assert_eq!(action, record.action);
        mpc_core::step_model(&mut world, &action, task.frame_skip()).unwrap();
        assert_eq!(world.qpos(), &record.qpos[..]);
    }
    assert_eq!(controller.mean().dim(), (25, 1));
    assert_eq!(controller.mean().row(24)[0], 0.0, "the warm start is shifted with 0 appended");
}

#[test]
fn a_resumed_controller_carries_on_the_same_run_through_another_sim() {
    use mpc_core::{Controller, PlannerConfig, SeededNoise, Sim};
    let (model, task, config, episode) = short_episode();
    // Ten steps through one Sim, then the warm start and noise handed to a controller
    // over a fresh Sim of two threads: the run goes on as if nothing changed.
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let (mut first, mut second) = (Sim::new(&model, 1).unwrap(), Sim::new(&model, 2).unwrap());
    let mut controller = Controller::new(&mut first, &task, config.clone(), SeededNoise::new(4)).unwrap();
    for (step, record) in episode.steps.iter().enumerate() {
        if step == 10 {
            let (warm, noise) = controller.into_parts();
            controller = Controller::resume(&mut second, &task, config.clone(), noise, warm).unwrap();
        }
        let action = controller.act(&world.snapshot(), &mut ()).unwrap();
        assert_eq!(action, record.action, "step {step}");
        mpc_core::step_model(&mut world, &action, task.frame_skip()).unwrap();
    }
    // a warm start of another horizon is refused, not truncated
    let (warm, noise) = controller.into_parts();
    let longer = PlannerConfig { horizon: 30, ..config };
    let err = Controller::resume(&mut first, &task, longer, noise, warm).unwrap_err();
    assert!(matches!(err, Error::Shape(_)), "{err}");
}

#[test]
fn a_nan_control_range_is_a_load_error_not_a_panic_when_clipping() {
    // MuJoCo's compiler rejects a reversed range but lets NaN through (found by hand
    // while fuzzing, fuzz/known/ctrlrange-nan.xml); clipping to it used to panic.
    let dir = tempfile::tempdir().unwrap();
    let shipped = std::fs::read_to_string(asset("cartpole.xml")).unwrap();
    for (range, loads) in [("nan nan", false), ("-1 nan", false), ("nan 1", false), ("-inf inf", true)] {
        let path = dir.path().join("range.xml");
        std::fs::write(&path, shipped.replace("ctrlrange=\"-1 1\"", &format!("ctrlrange=\"{range}\""))).unwrap();
        match Model::from_xml(&path) {
            Ok(model) => {
                assert!(loads, "ctrlrange {range} loaded");
                let mut data = Data::new(&model).unwrap();
                mpc_core::step_model(&mut data, &[0.5], 2).unwrap();
                assert_eq!(data.ctrl(), [0.5]);
            }
            Err(e) => {
                assert!(!loads, "ctrlrange {range}: {e}");
                assert!(matches!(e, Error::Load { .. }) && e.to_string().contains("NaN in its ctrlrange"), "{e}");
            }
        }
    }
}

#[test]
fn an_observer_sees_every_iteration_with_the_planners_own_numbers() {
    use mpc_core::{mppi_update, plan, Iteration, Method, Observer, PlannerConfig, SeededNoise, Sim};
    #[derive(Default)]
    struct Seen {
        iterations: Vec<(usize, ndarray::Array2<f64>, bool)>,
    }
    impl Observer for Seen {
        fn wants_rollout_paths(&self) -> bool {
            true
        }
        fn on_iteration(&mut self, it: &Iteration<'_>) {
            // the mean it reports is MPPI's update of the samples and costs it reports
            let recomputed = mppi_update(it.samples, it.costs, 0.25);
            let weights = it.weights(0.25);
            assert!((weights.sum() - 1.0).abs() < 1e-12);
            assert_eq!(it.elites(3).len(), 3);
            let paths = it.paths.expect("asked for");
            assert_eq!(paths.dim(), (it.samples.dim().0, it.samples.dim().1, 2));
            self.iterations.push((it.index, it.mean.to_owned(), recomputed == it.mean));
        }
    }
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let mut sim = Sim::new(&model, 2).unwrap();
    let config = PlannerConfig { method: Method::Mppi, samples: 12, iters: 3, ..Default::default() };
    let mut seen = Seen::default();
    let planned = plan(
        &mut sim,
        &task,
        &world.snapshot(),
        &mpc_core::WarmStart::zeros(25, 1),
        &config,
        &mut SeededNoise::new(1),
        &mut seen,
    )
    .unwrap();
    let indices: Vec<usize> = seen.iterations.iter().map(|i| i.0).collect();
    assert_eq!(indices, [0, 1, 2]);
    assert!(seen.iterations.iter().all(|i| i.2), "every reported mean is the update of what was reported");
    assert_eq!(seen.iterations[2].1, planned.mean, "the last iteration's mean is the plan");
}

#[test]
fn timing_the_engine_changes_no_bit_and_counts_only_once_asked() {
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let start = world.snapshot();
    let seq = sequence(25, 0.5);

    let mut plain = Data::new(&model).unwrap();
    let plain_cost = rollout_cost(&mut plain, &task, &start, seq.view()).unwrap();
    assert_eq!(plain.engine_time(), None);

    let mut timed = Data::new(&model).unwrap();
    timed.time_engine();
    let timed_cost = rollout_cost(&mut timed, &task, &start, seq.view()).unwrap();
    assert_eq!(plain_cost.to_bits(), timed_cost.to_bits());
    assert_eq!(plain.snapshot(), timed.snapshot());
    // 25 control steps of 2 mj_steps, and the restore's one mj_forward, each timed
    let time = timed.engine_time().expect("asked for");
    assert!(time.step > std::time::Duration::ZERO && time.forward > std::time::Duration::ZERO, "{time:?}");
    timed.step(1).unwrap();
    assert!(timed.engine_time().unwrap().step > time.step, "another step adds its time");
}
