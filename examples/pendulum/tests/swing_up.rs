//! The example's claims: the motor is too weak to lift the pendulum directly, yet the
//! planner pumps it up and holds it there, and random actions do not.

use std::f64::consts::FRAC_PI_2;

use mpc_core::{run_random, step_model, Data, Error, Method, Model, PlannerConfig, Task};
use pendulum_swingup::{model_path, swing_up, Pendulum, FRAME_SKIP};

/// Control steps of every episode here: 5 s at 50 Hz; the pole is up by about step 160.
const STEPS: usize = 250;

fn model() -> Model {
    Model::from_xml(model_path()).expect("the shipped pendulum loads")
}

fn assert_swings_up(method: Method) {
    let model = model();
    let task = Pendulum::new(&model).unwrap();
    let config = PlannerConfig { method, ..PlannerConfig::default() };
    for seed in [0, 1] {
        let episode = swing_up(&model, &task, &config, STEPS, seed, 1).unwrap();
        let m = episode.metrics(task.success_threshold());
        assert_eq!(m.upright_frac, 1.0, "{method} seed {seed}: {m:?}");
        // it had to pump: up only after more than one natural period (1.42 s = 71 steps)
        assert!(m.first_upright_step.is_some_and(|s| s > 70), "{method} seed {seed}: {m:?}");
        assert_eq!(episode.diverged_rollouts, 0);
    }
}

#[test]
fn cem_swings_it_up_and_holds_it() {
    assert_swings_up(Method::Cem);
}

#[test]
fn mppi_swings_it_up_and_holds_it() {
    assert_swings_up(Method::Mppi);
}

#[test]
fn ps_swings_it_up_and_holds_it() {
    assert_swings_up(Method::Ps);
}

#[test]
fn random_actions_never_bring_it_up() {
    let model = model();
    let task = Pendulum::new(&model).unwrap();
    for seed in [0, 1] {
        let m =
            run_random(&mut Data::new(&model).unwrap(), &task, STEPS, seed).unwrap().metrics(task.success_threshold());
        assert_eq!((m.upright_frac, m.first_upright_step), (0.0, None), "seed {seed}: {m:?}");
    }
}

#[test]
fn a_constant_max_torque_never_lifts_it_past_horizontal() {
    let model = model();
    let task = Pendulum::new(&model).unwrap();
    let (lo, hi) = model.ctrl_ranges()[0];
    for torque in [lo, hi] {
        let mut world = Data::new(&model).unwrap();
        task.reset(&mut world).unwrap();
        let mut highest: f64 = 0.0; // angle from hanging down, rad
        for _ in 0..STEPS {
            step_model(&mut world, &[torque], FRAME_SKIP).unwrap();
            highest = highest.max(world.qpos()[task.hinge].abs());
        }
        // the torque is held (applied control is the range's end), yet it only sways, to
        // about 0.86 rad = 49 deg, never near horizontal
        assert_eq!(world.ctrl(), [torque]);
        assert!(highest > 0.5 && highest < FRAC_PI_2 - 0.5, "ctrl {torque}: highest {highest} rad");
    }
}

#[test]
fn a_model_without_the_hinge_is_a_named_error() {
    let dir = std::env::temp_dir().join(format!("pendulum-swingup-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("no_hinge.xml");
    let xml = std::fs::read_to_string(model_path()).unwrap().replace("name=\"hinge\"", "name=\"elbow\"");
    std::fs::write(&path, xml.replace("joint=\"hinge\"", "joint=\"elbow\"")).unwrap();
    let loaded = Model::from_xml(&path);
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(matches!(Pendulum::new(&loaded.unwrap()), Err(Error::MissingJoint(name)) if name == "hinge"));
}
