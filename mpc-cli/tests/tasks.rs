//! The task suite: every built-in task loads, starts with a finite cost, is planned
//! clearly better than the random baseline, repeats bit for bit on any thread count
//! (contacts included), and a model that lacks what a task needs is named in the error.

mod common;

use std::fs;

use common::{asset, run_mpc_in};
use mpc_core::{run_mpc, run_random, Data, Episode, Method, Model, PlannerConfig, Sim, StepRecord, Task, TaskName};

fn load(task: TaskName) -> (Model, mpc_core::BuiltinTask) {
    let model = Model::from_xml(asset(task.asset())).unwrap();
    let built = task.build(&model).unwrap();
    (model, built)
}

fn episode(task: TaskName, config: &PlannerConfig, steps: usize, seed: u64, threads: usize) -> Episode {
    let (model, built) = load(task);
    let mut env = Data::new(&model).unwrap();
    let mut sim = Sim::new(&model, threads).unwrap();
    run_mpc(&mut env, &mut sim, &built, config, steps, seed, &mut ()).unwrap()
}

fn random(task: TaskName, steps: usize, seed: u64) -> Episode {
    let (model, built) = load(task);
    let mut env = Data::new(&model).unwrap();
    run_random(&mut env, &built, steps, seed).unwrap()
}

#[test]
fn every_task_loads_and_its_cost_is_finite_at_the_start() {
    for task in TaskName::ALL {
        let (model, built) = load(task);
        assert_eq!(built.name(), task);
        let mut data = Data::new(&model).unwrap();
        built.reset(&mut data).unwrap();
        let cost = built.state_cost(&data, &vec![0.0; model.nu()]);
        assert!(cost.is_finite() && cost > 0.0, "{task}: start cost {cost}");
        let start = StepRecord {
            action: vec![0.0; model.nu()],
            qpos: data.qpos().to_vec(),
            qvel: data.qvel().to_vec(),
            cost,
            progress: built.progress(&data),
        };
        assert!(!built.succeeded(&[start]), "{task} starts already done");
        assert_eq!(task.name().parse::<TaskName>().unwrap(), task);
        task.defaults().config.validate_for(model.nu(), model.nq()).unwrap();
    }
}

#[test]
fn the_particle_tracks_its_moving_goal_and_random_does_not() {
    let (steps, config) = (120, PlannerConfig { samples: 32, ..TaskName::Particle.defaults().config });
    let (_, task) = load(TaskName::Particle);
    for seed in [0, 1] {
        let mpc = episode(TaskName::Particle, &config, steps, seed, 2);
        let rand = random(TaskName::Particle, steps, seed);
        // mean tracking error after the first second, m
        let error = |e: &Episode| -e.progress()[50..].iter().sum::<f64>() / (steps - 50) as f64;
        assert!(error(&mpc) < 0.03, "seed {seed}: MPC tracks to {} m", error(&mpc));
        assert!(error(&rand) > 5.0 * error(&mpc), "seed {seed}: random {} vs MPC {}", error(&rand), error(&mpc));
        assert!(!task.succeeded(&rand.steps));
    }
}

#[test]
fn the_acrobot_planner_pumps_energy_in_and_random_does_not() {
    let config = PlannerConfig { method: Method::Ps, ..TaskName::Acrobot.defaults().config };
    let steps = 60;
    let mpc = episode(TaskName::Acrobot, &config, steps, 0, 2);
    let rand = random(TaskName::Acrobot, steps, 0);
    let best = |e: &Episode| e.progress().into_iter().fold(f64::NEG_INFINITY, f64::max);
    // progress is minus the tip's distance to its highest point: 4 m hanging down
    assert!(best(&mpc) > -2.5, "the tip never came within 2.5 m of the top: {}", best(&mpc));
    assert!(best(&rand) < -3.5, "random lifted the tip to {}", best(&rand));
    assert!(mpc.metrics(-0.2).mean_cost < rand.metrics(-0.2).mean_cost);
}

/// The acrobot's top is held by the gradient step (`gradient_iters`), not by sampling:
/// the same samples without it never stay there.
#[test]
fn the_acrobot_is_caught_and_held_at_the_top_with_the_gradient_step_only() {
    let defaults = PlannerConfig { method: Method::Ps, ..TaskName::Acrobot.defaults().config };
    assert_eq!(defaults.gradient_iters, 2);
    let (steps, window) = (400, 100);
    let held = |e: &Episode| e.progress()[steps - window..].iter().all(|&p| p >= -0.2);
    let with = episode(TaskName::Acrobot, &defaults, steps, 5, 2);
    assert!(held(&with), "with iLQR the tip left the top in the last {window} steps");
    let without = episode(TaskName::Acrobot, &PlannerConfig { gradient_iters: 0, ..defaults }, steps, 5, 2);
    assert!(!held(&without), "sampling alone held the top");
}

#[test]
fn the_double_cartpole_planner_brings_both_poles_up_and_random_does_not() {
    let config = PlannerConfig { samples: 32, ..TaskName::DoubleCartpole.defaults().config };
    let steps = 100;
    let (_, task) = load(TaskName::DoubleCartpole);
    let best = |e: &Episode| e.progress().into_iter().fold(f64::NEG_INFINITY, f64::max);
    for seed in [0, 1] {
        let mpc = episode(TaskName::DoubleCartpole, &config, steps, seed, 2);
        let rand = random(TaskName::DoubleCartpole, steps, seed);
        // progress is the lower pole's upright cos of the two: -1 with both hanging down
        assert!(best(&mpc) >= task.success_threshold(), "seed {seed}: both poles never up: {}", best(&mpc));
        assert!(best(&rand) < 0.0, "seed {seed}: random brought both poles above horizontal: {}", best(&rand));
        assert!(mpc.metrics(0.9).mean_cost < rand.metrics(0.9).mean_cost);
    }
}

#[test]
fn the_walker_planner_keeps_it_up_and_moving_and_random_falls() {
    let config = PlannerConfig { samples: 32, ..TaskName::Walker.defaults().config };
    let steps = 50;
    let (model, task) = load(TaskName::Walker);
    let rootx = model.joint_dof_index("rootx").unwrap();
    let lowest = |e: &Episode| e.progress().into_iter().fold(f64::INFINITY, f64::min);
    let mpc = episode(TaskName::Walker, &config, steps, 0, 2);
    let rand = random(TaskName::Walker, steps, 0);
    // progress is the torso's height: 1.3 m standing, 0.8 m the fall line
    assert!(
        lowest(&mpc) > mpc_core::task::builtin::walker::FALL_HEIGHT,
        "MPC let the torso drop to {} m",
        lowest(&mpc)
    );
    assert!(
        lowest(&rand) < mpc_core::task::builtin::walker::FALL_HEIGHT,
        "random stayed up: lowest {} m",
        lowest(&rand)
    );
    let speed: f64 = mpc.steps[25..].iter().map(|s| s.qvel[rootx]).sum::<f64>() / 25.0;
    assert!(speed > 0.3, "MPC's mean forward speed over the second half second: {speed} m/s");
    assert!(mpc.metrics(0.8).mean_cost < rand.metrics(0.8).mean_cost);
    assert!(!task.succeeded(&rand.steps));

    // Success as the walker defines it, on steps made to walk at exactly 1 m/s, 1.2 m up.
    let walking = |n: usize| {
        let mut steps = vec![mpc.steps[0].clone(); n];
        steps.iter_mut().for_each(|s| (s.qvel[rootx], s.progress) = (1.0, 1.2));
        steps
    };
    assert!(task.succeeded(&walking(300)), "6 s of walking at the command");
    assert!(!task.succeeded(&walking(200)), "4 s is shorter than the 5 s speed window");
    let mut stumbled = walking(300);
    stumbled[10].progress = 0.79;
    assert!(!task.succeeded(&stumbled), "one step below the fall line");
    let mut slow = walking(300);
    slow[50..].iter_mut().for_each(|s| s.qvel[rootx] = 0.79);
    assert!(!task.succeeded(&slow), "0.79 m/s over the last 5 s");
    slow[50..].iter_mut().for_each(|s| s.qvel[rootx] = 0.81);
    assert!(task.succeeded(&slow), "0.81 m/s is within 20%");
}

#[test]
fn every_task_gives_the_same_bits_on_one_two_and_three_threads() {
    for task in [TaskName::Particle, TaskName::Acrobot, TaskName::DoubleCartpole, TaskName::Walker] {
        let config = PlannerConfig { samples: 12, horizon: 10, knots: 0, ..task.defaults().config };
        let one = episode(task, &config, 30, 3, 1);
        for threads in [2, 3] {
            assert_eq!(episode(task, &config, 30, 3, threads), one, "{task}: {threads} threads differ from one");
        }
    }
}

#[test]
fn the_particle_meets_the_obstacle_through_real_contacts() {
    let (model, task) = load(TaskName::Particle);
    let mut data = Data::new(&model).unwrap();
    task.reset(&mut data).unwrap();
    assert_eq!(data.ncon(), 0, "at the start the particle touches nothing");
    // Push straight up from (0, -0.2) into the obstacle at the centre for a second.
    for _ in 0..50 {
        mpc_core::step_task(&mut data, &task, &[0.0, 1.0]).unwrap();
    }
    data.forward().unwrap();
    assert!(data.ncon() > 0, "the particle went through the obstacle");
    assert!(data.qpos()[1] < -0.03, "stopped below the obstacle, at y = {}", data.qpos()[1]);
}

#[test]
fn readouts_name_what_is_missing_and_read_what_is_there() {
    let model = Model::from_xml(asset("particle.xml")).unwrap();
    let goal = model.mocap("goal").unwrap();
    let position = model.sensor("position").unwrap();
    assert_eq!(position.dim, 3);
    assert!(matches!(model.sensor("nope"), Err(mpc_core::Error::MissingSensor(n)) if n == "nope"));
    assert!(matches!(model.mocap("pointmass"), Err(mpc_core::Error::NotMocap(n)) if n == "pointmass"));
    assert!(matches!(model.mocap("nope"), Err(mpc_core::Error::MissingBody(_))));
    assert!(matches!(model.site_id("nope"), Err(mpc_core::Error::MissingSite(_))));
    let mut data = Data::new(&model).unwrap();
    data.set_mocap_pos(goal, [0.1, -0.2, 0.0]);
    data.qpos_mut().copy_from_slice(&[0.05, 0.07]);
    data.forward().unwrap();
    assert_eq!(data.mocap_pos(goal), [0.1, -0.2, 0.0]);
    assert_eq!(data.body_xpos(model.body_index("goal").unwrap()), [0.1, -0.2, 0.0]);
    assert_eq!(data.sensor_data(position), &[0.05, 0.07, 0.0]);
    assert_eq!(data.site_xpos(model.site_id("tip").unwrap()), Some([0.05, 0.07, 0.0]));
    assert_eq!(data.body_xquat(model.body_index("pointmass").unwrap()), [1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn a_bad_task_or_a_model_without_what_it_needs_is_one_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let particle = fs::read_to_string(asset("particle.xml")).unwrap();
    fs::write(dir.path().join("nogoal.xml"), particle.replace("mocap=\"true\"", "")).unwrap();
    let acrobot = fs::read_to_string(asset("acrobot.xml")).unwrap();
    fs::write(
        dir.path().join("noelbow.xml"),
        acrobot
            .replace("<joint name=\"elbow\"/>", "<joint name=\"knee\"/>")
            .replace("joint=\"elbow\"", "joint=\"knee\""),
    )
    .unwrap();
    let walker = fs::read_to_string(asset("walker.xml")).unwrap();
    fs::write(dir.path().join("noroot.xml"), walker.replace("name=\"rootx\"", "name=\"slide_x\"")).unwrap();
    let double = fs::read_to_string(asset("double_cartpole.xml")).unwrap();
    fs::write(dir.path().join("onepole.xml"), double.replace("name=\"hinge_2\"", "name=\"hinge_b\"")).unwrap();
    for (args, needle) in [
        (&["--task", "humanoid"][..], "unknown task `humanoid`"),
        (&["--task", "walker", "--model", "noroot.xml"], "no joint named `rootx`"),
        (&["--task", "particle", "--model", "nogoal.xml"], "not a mocap body"),
        (&["--task", "acrobot", "--model", "noelbow.xml"], "no joint named `elbow`"),
        (&["--task", "double-cartpole", "--model", "onepole.xml"], "no joint named `hinge_2`"),
    ] {
        let out = run_mpc_in(dir.path(), &[args, &["--steps", "3", "--samples", "4", "--no-rrd"]].concat());
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.starts_with("error: ") && err.trim_end().lines().count() == 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
    }
}

#[test]
fn the_cli_runs_a_task_at_its_own_defaults_and_reports_success() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_mpc_in(dir.path(), &["--task", "particle", "--steps", "80", "--samples", "16", "--json", "--no-rrd"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["task"], "particle");
    assert_eq!(v["horizon"], 25);
    assert_eq!(v["success"], true, "{v}");
    assert_eq!(v["random_success"], false);
    let out = run_mpc_in(dir.path(), &["--task", "acrobot", "--steps", "2", "--samples", "4", "--json", "--no-rrd"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!((v["horizon"].as_u64(), v["gradient_iters"].as_u64()), (Some(100), Some(2)), "the acrobot's own");
    let list = run_mpc_in(dir.path(), &["tasks"]);
    let text = String::from_utf8_lossy(&list.stdout);
    for task in TaskName::ALL {
        assert!(text.lines().any(|l| l.starts_with(task.name())), "{task} missing from `mpc tasks`: {text}");
    }
}

#[test]
fn every_task_draws_the_poster_of_its_own_progress_readout() {
    let dir = tempfile::tempdir().unwrap();
    for (task, readout, threshold) in [
        ("particle", "minus the distance to the goal, m", "threshold (-0.02)"),
        ("acrobot", "minus the distance from the tip to the top, m", "threshold (-0.2)"),
    ] {
        let file = format!("{task}.svg");
        let args = ["--task", task, "--steps", "12", "--samples", "8", "--plot", &file, "--plot-step", "5", "--no-rrd"];
        let out = run_mpc_in(dir.path(), &args);
        assert!(out.status.success(), "{task}: {}", String::from_utf8_lossy(&out.stderr));
        let svg = fs::read_to_string(dir.path().join(&file)).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "{task}: a whole SVG");
        for needle in [format!("the {task} · CEM"), format!("predicted {readout}"), threshold.to_string()] {
            assert!(svg.contains(&needle), "{task}: `{needle}` not in the poster");
        }
    }
}

#[test]
fn the_table_is_headed_by_the_task_and_its_model() {
    let dir = tempfile::tempdir().unwrap();
    for task in TaskName::ALL {
        let out = run_mpc_in(dir.path(), &["--task", task.name(), "--steps", "2", "--samples", "4", "--no-rrd"]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let text = String::from_utf8_lossy(&out.stdout);
        let heading = format!("# mpc {task} (built-in {})  seed=0 method=cem ", task.asset());
        assert!(text.starts_with(&heading), "{task}: {text}");
    }
    // the chapter's run, recognisable as it was, and a user's model named by its path
    let model = asset("cartpole.xml");
    let out = run_mpc_in(dir.path(), &["--model", model.to_str().unwrap(), "--steps", "2", "--no-rrd"]);
    let text = String::from_utf8_lossy(&out.stdout);
    let heading = format!("# mpc cartpole ({})  seed=0 method=cem H=25 N=64 iters=2 init_std=1 ", model.display());
    assert!(text.starts_with(&heading), "{text}");
}
