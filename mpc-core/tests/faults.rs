//! MuJoCo faults through the library: a run-time error is an `Err` with MuJoCo's
//! message and the library stays usable; a diverged rollout scores as infinitely bad and
//! is counted; the planner's configuration space never panics.

mod common;

use std::ops::Deref;

use common::{asset, small_stack, stack_overflow_words};
use mpc_core::{plan, run_mpc, Cartpole, Data, Error, Method, Model, PlannerConfig, Sim, Task};
use mpc_core::{Derivatives, Interp, NoiseKind, SeededNoise, StdScale, WarmStart};
use proptest::prelude::*;

fn cartpole() -> Model {
    Model::from_xml(asset("cartpole.xml")).unwrap()
}

#[test]
fn a_mujoco_error_at_run_time_is_an_err_and_the_library_stays_usable() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("boxes.xml");
    // Compiles (no contact at the start), then overflows MuJoCo's stack when the boxes land.
    let xml = format!(
        r#"<mujoco>{}<worldbody><geom type="plane" size="5 5 .1"/>
        <body pos="0 0 1"><freejoint/><geom type="box" size=".1 .1 .1"/></body>
        <body pos="0.05 0 1.3"><freejoint/><geom type="box" size=".1 .1 .1"/></body>
        </worldbody></mujoco>"#,
        small_stack()
    );
    std::fs::write(&path, xml).unwrap();
    let model = Model::from_xml(&path).unwrap();
    let mut data = Data::new(&model).unwrap();
    let first_failure = (0..2000).find_map(|i| data.step(1).err().map(|e| (i, e)));
    let (step, err) = first_failure.expect("the stack overflows once the boxes land");
    assert!(matches!(&err, Error::Mujoco(m) if m.contains(stack_overflow_words())), "{err}");
    // The shim reset the data: it runs again from the start, and fails at the same step.
    assert_eq!(data.qpos()[2], 1.0, "reset to the model's initial state");
    let again = (0..2000).find_map(|i| data.step(1).err().map(|_| i));
    assert_eq!(again, Some(step));
    // And an ordinary episode in the same process still runs.
    let model = cartpole();
    let task = Cartpole::new(&model).unwrap();
    let mut env = Data::new(&model).unwrap();
    let mut sim = Sim::new(&model, 1).unwrap();
    let config = PlannerConfig { samples: 8, horizon: 10, ..Default::default() };
    let episode = run_mpc(&mut env, &mut sim, &task, &config, 5, 0, &mut ()).unwrap();
    assert_eq!(episode.steps.len(), 5);
}

/// The cartpole, with a cost that turns NaN whenever the cart is pushed hard right.
struct Fragile(Cartpole);

impl Task for Fragile {
    fn frame_skip(&self) -> usize {
        self.0.frame_skip()
    }
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> mpc_core::Result<()> {
        self.0.reset(data)
    }
    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        if action[0] > 0.8 {
            f64::NAN
        } else {
            self.0.state_cost(data, action)
        }
    }
    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        self.0.progress(data)
    }
    fn success_threshold(&self) -> f64 {
        self.0.success_threshold()
    }
}

#[test]
fn diverged_rollouts_score_infinitely_bad_and_are_counted() {
    let model = cartpole();
    let task = Fragile(Cartpole::new(&model).unwrap());
    let mut env = Data::new(&model).unwrap();
    task.reset(&mut env).unwrap();
    let start = env.snapshot();
    let mut sim = Sim::new(&model, 2).unwrap();
    for method in [Method::Cem, Method::Mppi] {
        let config = PlannerConfig { method, samples: 32, horizon: 5, iters: 1, ..Default::default() };
        let planned =
            plan(&mut sim, &task, &start, &WarmStart::zeros(5, 1), &config, &mut SeededNoise::new(3), &mut ()).unwrap();
        assert!(planned.diverged > 0 && planned.diverged < 32, "{method}: {}", planned.diverged);
        assert!(planned.mean.iter().all(|a| a.is_finite()), "{method}: no NaN reaches the plan");
        // The plan leans away from the NaN region: CEM's elites never go there at all.
        if method == Method::Cem {
            assert!(planned.mean.iter().all(|&a| a <= 0.8), "{}", planned.mean);
        }
    }
    let mut sim = Sim::new(&model, 1).unwrap();
    let config = PlannerConfig { samples: 16, horizon: 5, init_std: 0.5, ..Default::default() };
    let episode = run_mpc(&mut env, &mut sim, &task, &config, 5, 0, &mut ()).unwrap();
    assert!(episode.diverged_rollouts > 0);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Any configuration either plans or returns `InvalidConfig`; nothing panics.
    #[test]
    fn the_configuration_space_never_panics(
        horizon in 0usize..12,
        samples in prop_oneof![0usize..9, Just(usize::MAX), Just(1usize << 40)],
        iters in 0usize..3,
        init_std in prop_oneof![-2.0f64..3.0, Just(f64::NAN), Just(f64::INFINITY)],
        elite_frac in prop_oneof![-0.5f64..1.5, Just(f64::NAN)],
        temperature in prop_oneof![-1.0f64..2.0, Just(0.0), Just(f64::NAN), Just(f64::INFINITY)],
        method in prop_oneof![Just(Method::Cem), Just(Method::Mppi), Just(Method::Ps)],
        beta in prop_oneof![-1.0f64..6.0, Just(f64::NAN)],
        keep_elites in prop_oneof![-0.5f64..1.5, Just(f64::NAN)],
        knots in 0usize..14,
        (gradient_iters, derivative_skip, line_search_batch) in (0usize..2, 0usize..20, 0usize..8),
        wide_std in prop_oneof![Just(0.0f64), -1.0f64..2.0, Just(f64::NAN)],
        (nominal, colored, linear, ranged, mujocos) in any::<(bool, bool, bool, bool, bool)>(),
    ) {
        let noise = if colored { NoiseKind::Colored } else { NoiseKind::White };
        let interp = if linear { Interp::Linear } else { Interp::Zero };
        let std_scale = if ranged { StdScale::CtrlRange } else { StdScale::Uniform };
        let derivatives = if mujocos { Derivatives::Mujoco } else { Derivatives::TaskStep };
        let config = PlannerConfig {
            method, horizon, samples, iters, init_std, elite_frac, temperature,
            noise, beta, keep_elites, nominal, knots, interp, gradient_iters, compensate_latency: false, std_scale,
            derivatives, derivative_skip, line_search_batch, wide_std,
        };
        let model = cartpole();
        let task = Cartpole::new(&model).unwrap();
        let mut env = Data::new(&model).unwrap();
        let mut sim = Sim::new(&model, 1).unwrap();
        let valid = config.validate().is_ok();
        match run_mpc(&mut env, &mut sim, &task, &config, 2, 0, &mut ()) {
            Ok(episode) => {
                prop_assert!(valid);
                prop_assert!(episode.steps.iter().all(|s| s.cost.is_finite()));
            }
            Err(Error::InvalidConfig(_)) => prop_assert!(!valid || samples.checked_mul(horizon).is_none_or(|a| a > mpc_core::planner::config::MAX_SAMPLED_ACTIONS)),
            Err(e) => prop_assert!(false, "unexpected error {e}"),
        }
    }
}
