//! The latency model: a plan started at step k is used from step k + L, the world
//! running meanwhile on the newest finished plan at its age. L = 0 is the chapter's
//! loop bit for bit; any L repeats bit for bit on any thread count; bad latencies are
//! one clear error before any work.

mod common;

use common::{assert_each_fails, asset, run_mpc_in};
use mpc_core::{
    run_mpc, run_mpc_with_latency, Cartpole, Data, Episode, Latency, LatencyStats, Model, PlannerConfig, Sim,
};

fn cartpole() -> (Model, Cartpole) {
    let model = Model::from_xml(asset("cartpole.xml")).unwrap();
    let task = Cartpole::new(&model).unwrap();
    (model, task)
}

fn delayed(config: &PlannerConfig, steps: usize, latency: Latency, threads: usize) -> (Episode, LatencyStats) {
    let (model, task) = cartpole();
    let mut env = Data::new(&model).unwrap();
    let mut sim = Sim::new(&model, threads).unwrap();
    let noise = config.noise.seeded(0, config.beta);
    run_mpc_with_latency(&mut env, &mut sim, &task, config, steps, noise, latency, &mut ()).unwrap()
}

#[test]
fn no_latency_is_the_chapters_loop_bit_for_bit() {
    let config = PlannerConfig { samples: 16, ..PlannerConfig::default() };
    let (model, task) = cartpole();
    let (mut env, mut sim) = (Data::new(&model).unwrap(), Sim::new(&model, 2).unwrap());
    let lock_step = run_mpc(&mut env, &mut sim, &task, &config, 40, 0, &mut ()).unwrap();
    let (episode, stats) = delayed(&config, 40, Latency::Steps(0), 2);
    assert_eq!(episode, lock_step);
    assert_eq!((stats.plans, stats.steps_without_plan), (40, 0));
    assert!(stats.plan_age.iter().all(|&age| age == 0));
}

#[test]
fn a_plan_is_used_from_l_steps_after_its_state_and_the_bits_repeat_on_any_thread_count() {
    let config = PlannerConfig { samples: 16, ..PlannerConfig::default() };
    let (one, stats) = delayed(&config, 30, Latency::Steps(3), 1);
    // nothing is finished for the first 3 steps: the world gets zeros
    assert!(one.steps[..3].iter().all(|s| s.action == [0.0]), "{:?}", &one.steps[..3]);
    assert!(one.steps[3..].iter().any(|s| s.action != [0.0]));
    // plans back to back, one every 3 steps, each read at ages 3, 4, 5
    assert_eq!((stats.plans, stats.steps_without_plan), (10, 3));
    assert_eq!(stats.latency_steps, vec![3; 10]);
    assert_eq!(stats.plan_age[..6], [3, 4, 5, 3, 4, 5]);
    assert_eq!(one.sim_mj_steps, 10 * 16 * 2 * 25 * 2, "a tenth of the lock-step planning");
    for threads in [2, 3] {
        assert_eq!(delayed(&config, 30, Latency::Steps(3), threads), (one.clone(), stats.clone()), "{threads} threads");
    }
    let (lock_step, _) = delayed(&config, 30, Latency::Steps(0), 1);
    assert_ne!(lock_step, one, "latency changes what the world gets");
}

#[test]
fn latency_from_work_counts_the_plans_own_mj_steps() {
    let config = PlannerConfig { samples: 16, ..PlannerConfig::default() };
    // one plan: 16 x 2 iters x 25 x 2 = 1600 mj_steps; the control period is 20 ms
    for (us, expected) in [(1.0, 1), (12.4, 1), (12.6, 2), (40.0, 4)] {
        let (_, stats) = delayed(&config, 12, Latency::FromWork { us_per_mj_step: us }, 2);
        assert_eq!(stats.latency_steps[0], expected, "{us} us per mj_step");
        assert_eq!(Latency::FromWork { us_per_mj_step: us }.steps(1600, 0.02), expected);
    }
}

#[test]
fn a_bad_latency_is_one_clear_error_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], i32, &str)] = &[
        (&["--latency-steps", "13"][..], 1, "needs a horizon of at least 26"),
        (&["--latency-steps", "3", "--horizon", "5"], 1, "needs a horizon of at least 6"),
        (&["--latency-from-work", "-1"], 1, "must be finite and > 0"),
        (&["--latency-from-work", "NaN"], 1, "must be finite and > 0"),
        (&["--latency-steps", "1", "--latency-from-work", "1"], 2, "cannot be used with"),
        (&["--latency-steps", "-1"], 2, "unexpected argument"),
        (&["--compensate-latency"], 1, "--compensate-latency needs --latency-steps, --latency-from-work or --realtime"),
    ];
    assert_each_fails(dir.path(), cases, &["--steps", "3", "--samples", "4", "--no-rrd"]);
    let serve = [(&["serve", "--compensate-latency", "--latency-steps", "1"][..], 1, "is for an episode")];
    assert_each_fails(dir.path(), &serve, &["--listen", "127.0.0.1:0"]);
    let out = run_mpc_in(dir.path(), &["--latency-steps", "2", "--steps", "6", "--samples", "4", "--no-rrd", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["latency"]["fixed_steps"], 2);
    assert_eq!((v["latency"]["plans"].as_u64(), v["latency"]["steps_without_plan"].as_u64()), (Some(3), Some(2)));
    let out = run_mpc_in(dir.path(), &["--steps", "2", "--samples", "4", "--no-rrd", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["latency"].is_null(), "no latency model unless asked for");
    // a task whose own default compensates (go1-walk's, for the clock) still plays in lock
    // step: only the flag asks for a latency
    let args = ["--task", "go1-walk", "--steps", "2", "--samples", "4", "--horizon", "4", "--no-rrd", "--json"];
    let out = run_mpc_in(dir.path(), &args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!((v["compensate_latency"].as_bool(), v["latency"].is_null()), (Some(true), true));
}

/// With compensation, a plan started at k is planned from the state predicted for k + L
/// (the world's actions meanwhile rolled through the model) and its first action is
/// the one for k + L: it is read at ages 0 to L - 1, never older.
#[test]
fn a_compensated_plan_starts_where_the_world_will_be_and_is_read_from_its_first_action() {
    let config = PlannerConfig { samples: 16, compensate_latency: true, ..PlannerConfig::default() };
    let (one, stats) = delayed(&config, 30, Latency::Steps(3), 1);
    assert!(one.steps[..3].iter().all(|s| s.action == [0.0]), "nothing finished yet: zeros");
    assert_eq!(stats.plan_age[..6], [0, 1, 2, 0, 1, 2]);
    // the first plan starts from 3 steps of zeros rolled through the model: the world's own state at step 3
    struct FirstStart(Option<mpc_core::State>);
    impl mpc_core::Observer for FirstStart {
        fn on_plan(&mut self, step: usize, start: &mpc_core::State, _plan: &mpc_core::Plan) {
            if self.0.is_none() {
                assert_eq!(step, 3, "the plan is for the step it will be used at");
                self.0 = Some(start.clone());
            }
        }
    }
    let (model, task) = cartpole();
    let (mut env, mut sim) = (Data::new(&model).unwrap(), Sim::new(&model, 1).unwrap());
    let mut first = FirstStart(None);
    let noise = config.noise.seeded(0, config.beta);
    run_mpc_with_latency(&mut env, &mut sim, &task, &config, 4, noise, Latency::Steps(3), &mut first).unwrap();
    let predicted = first.0.expect("a plan was made");
    let world_at_3 = &one.steps[2]; // recorded after step 2: the state step 3 starts from
    assert_eq!((predicted.qpos.as_slice(), predicted.qvel.as_slice()), (&world_at_3.qpos[..], &world_at_3.qvel[..]));
    for threads in [2, 3] {
        assert_eq!(delayed(&config, 30, Latency::Steps(3), threads), (one.clone(), stats.clone()), "{threads} threads");
    }
    // L = 0 needs no look-ahead: the chapter's loop, bit for bit
    let lock_step = delayed(&PlannerConfig { compensate_latency: false, ..config.clone() }, 30, Latency::Steps(0), 1);
    assert_eq!(delayed(&config, 30, Latency::Steps(0), 1), lock_step);
    let uncompensated = delayed(&PlannerConfig { compensate_latency: false, ..config }, 30, Latency::Steps(3), 1);
    assert_ne!(uncompensated.0, one);
}

/// The acrobot's balance has no margin for a plan one step old; planned for the step it
/// is used at, it holds.
#[test]
fn the_acrobot_holds_under_a_one_step_latency_only_with_compensation() {
    let model = Model::from_xml(asset("acrobot.xml")).unwrap();
    let task = mpc_core::Acrobot::new(&model).unwrap();
    let defaults = PlannerConfig { method: mpc_core::Method::Ps, ..mpc_core::TaskName::Acrobot.defaults().config };
    let run = |config: &PlannerConfig| {
        let (mut env, mut sim) = (Data::new(&model).unwrap(), Sim::new(&model, 2).unwrap());
        let noise = config.noise.seeded(0, config.beta);
        run_mpc_with_latency(&mut env, &mut sim, &task, config, 400, noise, Latency::Steps(1), &mut ()).unwrap().0
    };
    let held = |e: &Episode| e.progress()[300..].iter().all(|&p| p >= -0.2);
    assert!(held(&run(&PlannerConfig { compensate_latency: true, ..defaults.clone() })), "compensated, it fell");
    assert!(!held(&run(&defaults)), "a one-step-old plan held the top");
}
