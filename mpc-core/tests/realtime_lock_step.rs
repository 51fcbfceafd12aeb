//! Against the clock, a compensating agent whose every plan lands within its control
//! period is the lock-step loop at one tick of latency, bit for bit: the plan from the
//! state measured at tick k is predicted for k + 1 and first used there, as
//! `--latency-steps 1 --compensate-latency` does in lock step. (go1-walk measured it over
//! 900 ticks on a fast host: the same mean cost and `mj_step`s, docs/task-files.md.)

mod common;

use std::time::Duration;

use mpc_core::{
    run_mpc_realtime, run_mpc_with_latency, Cartpole, Data, Episode, Latency, Model, PlannerConfig, SeededNoise, Sim,
    Task,
};

/// Every realised step's action, state and cost, as bits.
fn bits(episode: &Episode) -> Vec<Vec<u64>> {
    let step = |s: &mpc_core::StepRecord| {
        s.action.iter().chain(&s.qpos).chain(&s.qvel).chain([&s.cost]).map(|x| x.to_bits()).collect()
    };
    episode.steps.iter().map(step).collect()
}

#[test]
fn a_clock_whose_plans_all_land_in_time_is_lock_step_at_one_tick_of_latency() {
    let model = Model::from_xml(common::asset("cartpole.xml")).unwrap();
    let task = Cartpole::new(&model).unwrap();
    let config = PlannerConfig { samples: 8, compensate_latency: true, ..PlannerConfig::default() };
    let steps = 25;
    // long against a plan of 8 cartpole rollouts, which takes well under a millisecond
    let period = Duration::from_millis(60);
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let mut sim = Sim::new(&model, 2).unwrap();
    let noise = SeededNoise::new(3);
    let (clocked, stats) =
        run_mpc_realtime(&mut world, &mut sim, &task, &config, steps, noise, period, &|| false, &mut ()).unwrap();
    assert_eq!(stats.plan_age.len(), steps - 1, "a plan for every tick but the first: {stats:?}");
    assert!(stats.plan_age.iter().all(|&age| age == 0), "each plan used at the tick it was made for: {stats:?}");
    assert!(stats.state_age.iter().all(|&age| age == 1), "from the state one tick before: {stats:?}");

    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let mut sim = Sim::new(&model, 1).unwrap();
    let noise = SeededNoise::new(3);
    let (locked, _) =
        run_mpc_with_latency(&mut world, &mut sim, &task, &config, steps, noise, Latency::Steps(1), &mut ()).unwrap();
    assert_eq!(clocked.steps.len(), steps);
    assert_eq!(bits(&clocked), bits(&locked), "the clock's episode is lock step's at one tick, bit for bit");
}
