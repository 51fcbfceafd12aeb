//! `--realtime`: the world steps against the wall clock while the planner re-plans on its
//! own thread; every action comes from a plan at least one tick old; Ctrl-C ends it with
//! 130, the threads joined and no partial file left.

mod common;

use std::fs;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{mpc_binary, run_json, ChildGuard};

#[test]
fn a_realtime_run_keeps_the_clock_and_reports_its_plans() {
    let v = run_json(&["--realtime", "--steps", "25", "--samples", "8", "--no-rrd"]);
    let rt = &v["realtime"];
    assert!(v["wall_s"].as_f64().unwrap() >= 24.0 * 0.02, "25 ticks of 20 ms take at least 0.48 s: {v}");
    let plans = rt["plans"].as_u64().unwrap();
    assert!((1..=25).contains(&plans), "{rt}");
    assert!(rt["plan_age_p50"].as_u64().unwrap() >= 1, "a plan is used at least a tick after its state: {rt}");
    assert!(rt["ticks_without_new_plan"].as_u64().unwrap() >= 1, "the first tick has no plan yet: {rt}");
    let (ms_p50, ms_p99) = (rt["plan_ms_p50"].as_f64().unwrap(), rt["plan_ms_p99"].as_f64().unwrap());
    assert!(0.0 < ms_p50 && ms_p50 <= ms_p99, "each plan's work, in ms: {rt}");
    assert!(ms_p99 < 1e3 * v["wall_s"].as_f64().unwrap(), "no plan outlasts the episode: {rt}");
    assert_eq!(v["mpc"]["upright_frac"].as_f64().map(|f| (0.0..=1.0).contains(&f)), Some(true));
    let lockstep = run_json(&["--steps", "2", "--samples", "4", "--no-rrd"]);
    assert!(lockstep["realtime"].is_null());
}

#[cfg(unix)]
#[test]
fn ctrl_c_during_a_realtime_run_exits_130_and_leaves_no_partial_file() {
    let dir = tempfile::tempdir().unwrap();
    let child = ChildGuard::spawn(
        Command::new(mpc_binary())
            .current_dir(dir.path())
            .args(["--realtime", "--steps", "100000", "--samples", "8", "--trajectory", "t.csv", "--rrd", "r.rrd"])
            .stdout(Stdio::null())
            .stderr(Stdio::piped()),
    );
    std::thread::sleep(Duration::from_millis(600));
    let t0 = Instant::now();
    child.interrupt();
    let out = child.wait_with_output();
    assert!(t0.elapsed() < Duration::from_secs(10), "it stopped within a few ticks");
    assert_eq!(out.status.code(), Some(130), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("interrupted"));
    let left: Vec<_> = fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert!(left.is_empty(), "no partial file: {left:?}");
}

#[test]
fn an_agent_driven_by_hand_answers_from_its_newest_plan_at_that_plans_age() {
    use mpc_core::{with_agent, Cartpole, Controller, Data, Model, PlannerConfig, SeededNoise, Sim, Task};
    let model = Model::from_xml(common::asset("cartpole.xml")).unwrap();
    let task = Cartpole::new(&model).unwrap();
    let config = PlannerConfig { samples: 8, ..PlannerConfig::default() };
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let state = world.snapshot();
    // what a lock-step controller plans first from the same state and draws
    let mut lock_sim = Sim::new(&model, 1).unwrap();
    let first = Controller::new(&mut lock_sim, &task, config.clone(), SeededNoise::new(0))
        .unwrap()
        .act(&state, &mut ())
        .unwrap();
    let mut sim = Sim::new(&model, 2).unwrap();
    let ((now, later, past), plan_times) = with_agent(&mut sim, &task, &config, SeededNoise::new(0), |agent| {
        assert_eq!(agent.action_at(0), None, "nothing is planned before a state arrives");
        agent.observe(0, state.clone());
        let t0 = Instant::now();
        while agent.newest_plan_tick().is_none() {
            assert!(t0.elapsed() < Duration::from_secs(20) && !agent.failed(), "the agent never planned");
            std::thread::sleep(Duration::from_millis(1));
        }
        (agent.action_at(0), agent.action_at(3), agent.action_at(config.horizon))
    })
    .unwrap();
    assert!(!plan_times.is_empty(), "the agent's plans, each with its time");
    assert_eq!(now, Some((first, 0)), "the first plan is the lock-step controller's");
    assert_eq!(later.map(|(_, age)| age), Some(3), "read three ticks later, the plan is three ticks old");
    assert_eq!(past, None, "past the newest plan's horizon there is no action");
}

#[test]
fn a_poster_of_a_realtime_run_is_refused_before_any_work() {
    let out = common::run_mpc(&["--realtime", "--plot", "p.svg", "--steps", "3"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not record"));
}

/// With compensation the agent plans for the next tick: from the measured state rolled
/// one control step forward with the action the world read for this tick (zeros here,
/// there being no plan yet), stamped one tick later, so it is read at age 0.
#[test]
fn a_compensating_agent_plans_for_the_next_tick_from_where_this_ticks_action_lands() {
    use mpc_core::{with_agent, Cartpole, Controller, Data, Model, PlannerConfig, SeededNoise, Sim, Task};
    let model = Model::from_xml(common::asset("cartpole.xml")).unwrap();
    let task = Cartpole::new(&model).unwrap();
    let config = PlannerConfig { samples: 8, compensate_latency: true, ..PlannerConfig::default() };
    let mut world = Data::new(&model).unwrap();
    task.reset(&mut world).unwrap();
    let state = world.snapshot();
    mpc_core::step_task(&mut world, &task, &[0.0]).unwrap();
    let mut lock_sim = Sim::new(&model, 1).unwrap();
    let planned_for_next = Controller::new(&mut lock_sim, &task, config.clone(), SeededNoise::new(0))
        .unwrap()
        .act(&world.snapshot(), &mut ())
        .unwrap();
    let mut sim = Sim::new(&model, 2).unwrap();
    let ((tick, now, next), _) = with_agent(&mut sim, &task, &config, SeededNoise::new(0), |agent| {
        assert_eq!(agent.action_at(0), None);
        agent.observe(0, state.clone());
        let t0 = Instant::now();
        while agent.newest_plan_tick().is_none() {
            assert!(t0.elapsed() < Duration::from_secs(20) && !agent.failed(), "the agent never planned");
            std::thread::sleep(Duration::from_millis(1));
        }
        (agent.newest_plan_tick(), agent.action_at(0), agent.action_at(1))
    })
    .unwrap();
    assert_eq!(tick, Some(1), "the plan is for the next tick");
    assert_eq!(now, None, "nor is it read for the tick it was measured at");
    assert_eq!(next, Some((planned_for_next, 0)), "read at its tick, age 0: the plan from the predicted state");
}

/// Each tick's plan and the state it started from: without compensation the plan is
/// its state's (the two ages agree); with it the plan is for a later tick than its state
/// (the lead it predicted, at least one), so its state is older than the plan.
#[test]
fn a_compensating_agents_plans_are_for_later_ticks_than_their_states() {
    use mpc_core::{run_mpc_realtime, Cartpole, Data, Model, PlannerConfig, SeededNoise, Sim, Task};
    let model = Model::from_xml(common::asset("cartpole.xml")).unwrap();
    let task = Cartpole::new(&model).unwrap();
    for compensate_latency in [false, true] {
        let config = PlannerConfig { samples: 8, compensate_latency, ..PlannerConfig::default() };
        let mut world = Data::new(&model).unwrap();
        task.reset(&mut world).unwrap();
        let mut sim = Sim::new(&model, 2).unwrap();
        let noise = SeededNoise::new(0);
        let period = Duration::from_millis(20);
        let (_, stats) =
            run_mpc_realtime(&mut world, &mut sim, &task, &config, 30, noise, period, &|| false, &mut ()).unwrap();
        assert!(stats.plan_age.len() >= 20 && stats.plan_age.len() == stats.state_age.len(), "{stats:?}");
        // one planner thread, one plan at a time: their work fits in the episode's wall time
        assert_eq!(stats.plan_time.len(), stats.plans, "a time for every plan finished");
        let worked: f64 = stats.plan_time.iter().map(Duration::as_secs_f64).sum();
        assert!(0.0 < worked && worked <= stats.wall_s, "{worked} s of plans in {} s", stats.wall_s);
        let leads: Vec<usize> = stats.state_age.iter().zip(&stats.plan_age).map(|(s, p)| s - p).collect();
        match compensate_latency {
            false => assert!(leads.iter().all(|&l| l == 0), "{leads:?}"),
            true => assert!(leads.iter().all(|&l| l >= 1), "{leads:?}"),
        }
    }
}
