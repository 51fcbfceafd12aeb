//! The state estimator on the chapter's cartpole with noisy sensors: the filter's
//! estimate is nearer the truth than the readings it is given, the planner swings the
//! pole up from it, and the bits do not depend on the thread count.

use mpc_core::{
    run_mpc_sensing, Cartpole, Data, Estimator, EstimatorConfig, Model, PlanFrom, PlannerConfig, Sensing, Sim, Task,
};

fn model() -> Model {
    Model::from_xml(concat!(env!("CARGO_MANIFEST_DIR"), "/models/cartpole-sensors.xml")).unwrap()
}

#[test]
fn the_filter_tracks_a_swinging_pole_better_than_its_readings() {
    let model = model();
    assert_eq!(model.nsensordata(), 4);
    let task = Cartpole::new(&model).unwrap();
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    world.qpos_mut()[1] = 2.0; // let it swing
    world.forward().unwrap();
    let mut filter = Estimator::new(&model, &world.snapshot(), task.frame_skip(), EstimatorConfig::default()).unwrap();
    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(7);
    let (mut filtered, mut read) = (0.0, 0.0);
    for k in 0..200 {
        let action = [(k as f64 * 0.1).sin()];
        mpc_core::step_model(&mut world, &action, task.frame_skip()).unwrap();
        let readings = mpc_core::control::estimator::noisy_readings(&mut world, 1.0, &mut rng).unwrap();
        let estimate = filter.update(&action, &readings).unwrap();
        filtered += (estimate.qvel[1] - world.qvel()[1]).powi(2) + (estimate.qpos[1] - world.qpos()[1]).powi(2);
        read += (readings[3] - world.qvel()[1]).powi(2) + (readings[1] - world.qpos()[1]).powi(2);
    }
    assert!(filtered < 0.25 * read, "the filter's squared error {filtered} against the readings' {read}");
    let p = filter.covariance();
    assert!((0..4).all(|i| p[(i, i)] > 0.0 && p[(i, i)] < 0.01), "a settled, positive covariance: {p}");
}

#[test]
fn planned_from_the_estimate_the_pole_swings_up_with_the_same_bits_on_any_thread_count() {
    let model = model();
    let task = Cartpole::new(&model).unwrap();
    let sensing = Sensing { plan_from: PlanFrom::Estimate(EstimatorConfig::default()), noise_scale: 1.0 };
    let play = |threads: usize| {
        let mut world = Data::new(&model).unwrap();
        let mut sim = Sim::new(&model, threads).unwrap();
        let config = PlannerConfig::default();
        run_mpc_sensing(&mut world, &model, &mut sim, &task, &config, 120, 0, sensing, &mut ()).unwrap()
    };
    let (episode, stats) = play(1);
    assert!(episode.metrics(task.success_threshold()).upright_frac >= 1.0, "up and held: {stats:?}");
    assert!(stats.rms_qpos < 0.01 && stats.rms_qvel < 0.1, "{stats:?}");
    assert_eq!(play(3).0, episode, "1 and 3 threads: the same steps, bit for bit");
}

#[test]
fn readings_as_the_state_need_a_sensor_on_every_coordinate() {
    let model = mpc_core::TaskName::Cartpole.model().unwrap(); // no sensors at all
    let task = Cartpole::new(&model).unwrap();
    let mut world = Data::new(&model).unwrap();
    let mut sim = Sim::new(&model, 1).unwrap();
    let config = PlannerConfig::default();
    let readings = Sensing { plan_from: PlanFrom::Readings, noise_scale: 1.0 };
    let e = run_mpc_sensing(&mut world, &model, &mut sim, &task, &config, 5, 0, readings, &mut ()).unwrap_err();
    assert!(e.to_string().contains("jointpos and a jointvel sensor on every joint"), "{e}");
    let filter = Sensing { plan_from: PlanFrom::Estimate(EstimatorConfig::default()), noise_scale: 1.0 };
    let e = run_mpc_sensing(&mut world, &model, &mut sim, &task, &config, 5, 0, filter, &mut ()).unwrap_err();
    assert!(e.to_string().contains("no sensors"), "{e}");
}
