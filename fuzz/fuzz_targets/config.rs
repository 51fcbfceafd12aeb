//! Arbitrary numbers into `PlannerConfig`: `validate()` must agree with the documented
//! ranges, and a valid, small configuration must plan on the cartpole from an arbitrary
//! start (NaN and inf included) and warm start without panicking: `Ok` with a plan in the
//! actuator's range, or a named `Err`.
#![no_main]

use std::sync::{Mutex, OnceLock};

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use mpc_core::planner::config::MAX_SAMPLED_ACTIONS;
use mpc_core::{plan, Cartpole, Data, Error, Method, Model, PlannerConfig, SeededNoise, Sim, Task, WarmStart};
use mpc_fuzz::{bucket, mark};
use ndarray::{Array2, Array3};

/// A count: mostly small (the region where plans run), sometimes any `usize`.
#[derive(Debug, Arbitrary)]
enum Count {
    Small(u8),
    Any(usize),
}

impl Count {
    fn get(&self) -> usize {
        match *self {
            Count::Small(n) => n as usize,
            Count::Any(n) => n,
        }
    }
}

#[derive(Debug, Arbitrary)]
struct Input {
    mppi: bool,
    horizon: Count,
    samples: Count,
    iters: Count,
    init_std: f64,
    elite_frac: f64,
    temperature: f64,
    seed: u64,
    /// The start state: cart x, pole angle, their velocities.
    start: [f64; 4],
    /// Every action of the warm-start mean plan.
    warm_start: f64,
}

/// The ranges `PlannerConfig::validate` documents, written out independently.
fn should_be_valid(c: &PlannerConfig) -> bool {
    c.horizon >= 1
        && c.samples >= 1
        && c.iters >= 1
        && c.init_std.is_finite()
        && c.init_std >= 0.0
        && c.elite_frac > 0.0
        && c.elite_frac <= 1.0
        && c.temperature.is_finite()
        && c.temperature > 0.0
        && c.samples.checked_mul(c.horizon).is_some_and(|a| a <= MAX_SAMPLED_ACTIONS)
}

/// The most `mj_step`s one input may cost: keeps every input well under a millisecond or so.
const MAX_ROLLOUT_ACTIONS: usize = 4096;

struct World {
    task: Cartpole,
    env: Data<&'static Model>,
    sim: Sim<&'static Model>,
}

fn world() -> &'static Mutex<World> {
    static WORLD: OnceLock<Mutex<World>> = OnceLock::new();
    WORLD.get_or_init(|| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/cartpole.xml");
        let model: &'static Model = Box::leak(Box::new(Model::from_xml(path).expect("the shipped model loads")));
        let task = Cartpole::new(model).expect("the cartpole");
        let env = Data::new(model).expect("data");
        let sim = Sim::new(model, 1).expect("one rollout data");
        Mutex::new(World { task, env, sim })
    })
}

fuzz_target!(|input: Input| {
    let config = PlannerConfig {
        method: if input.mppi { Method::Mppi } else { Method::Cem },
        horizon: input.horizon.get(),
        samples: input.samples.get(),
        iters: input.iters.get(),
        init_std: input.init_std,
        elite_frac: input.elite_frac,
        temperature: input.temperature,
        ..PlannerConfig::default()
    };
    let valid = config.validate();
    assert_eq!(valid.is_ok(), should_be_valid(&config), "validate() said {valid:?} for {config:?}");
    match valid {
        Err(Error::InvalidConfig(message)) => {
            assert!(!message.is_empty());
            mark(("invalid", message.split_whitespace().next().map(str::to_owned)));
            return;
        }
        Err(other) => panic!("validate() failed with a non-config error: {other}"),
        Ok(()) => {}
    }
    let n_elite = config.n_elite();
    assert!((1..=config.samples).contains(&n_elite), "n_elite {n_elite} of {} samples", config.samples);
    let actions = config.samples.saturating_mul(config.horizon).saturating_mul(config.iters);
    if actions > MAX_ROLLOUT_ACTIONS {
        return; // valid, but not small
    }

    let mut guard = world().lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let World { task, env, sim } = &mut *guard;
    task.reset(env).expect("the cartpole resets");
    let [x, theta, xdot, thetadot] = input.start;
    env.qpos_mut()[task.slider] = x;
    env.qpos_mut()[task.hinge] = theta;
    env.qvel_mut()[task.slider_dof] = xdot;
    env.qvel_mut()[task.hinge_dof] = thetadot;
    let start = env.snapshot();
    let mean = Array2::from_elem((config.horizon, 1), input.warm_start);
    let warm = WarmStart { mean, elites: Array3::zeros((0, config.horizon, 1)) };
    let mut noise = SeededNoise::new(input.seed);
    let finite_start = input.start.iter().all(|v| v.is_finite());
    match plan(sim, task, &start, &warm, &config, &mut noise, &mut ()) {
        Ok(p) => {
            assert_eq!(p.mean.dim(), (config.horizon, 1));
            assert_eq!(p.first_samples.dim(), (config.samples, config.horizon, 1));
            assert!(p.diverged < config.samples * config.iters, "{} diverged, yet a plan", p.diverged);
            for &a in p.first_samples.iter() {
                assert!((-1.0..=1.0).contains(&a), "a sampled action {a} outside ctrlrange [-1, 1] for {input:?}");
            }
            // The mean is an average of clipped samples, exact only up to rounding: MPPI's
            // weights need not sum to exactly 1 (found: -1.0000000000000022). The world
            // clips every executed action, so a few ulps past the range are harmless.
            for &a in p.mean.iter() {
                assert!(a.abs() <= 1.0 + 1e-12, "a mean action {a} outside ctrlrange [-1, 1] for {input:?}");
            }
            mark(("planned", input.mppi, bucket(p.diverged), finite_start, input.warm_start.is_finite()));
        }
        Err(Error::AllRolloutsDiverged) => mark(("all diverged", finite_start, input.warm_start.is_finite())),
        Err(other) => panic!("plan() on a valid configuration failed: {other} ({input:?})"),
    }
});
