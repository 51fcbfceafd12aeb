//! Task files: the shipped ones load over their models and read the state the built-in
//! tasks read; a rollout and the world score a step from the same state alike; the
//! robots plan a few steps with the same bits on any thread count; and every kind of
//! bad file gets one error that names the file, the line and the key.

mod common;

use std::path::{Path, PathBuf};

use mpc_core::{
    advance_world, rollout_cost, run_mpc, Data, Error, FileTask, Method, Model, PlannerConfig, Sim, Task, TaskFile,
    TaskName,
};
use ndarray::Array2;

fn task_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../mpc-core/tasks").join(name)
}

fn load(name: &str) -> (Model, FileTask) {
    let file = TaskFile::read(task_file(name)).unwrap();
    let model = Model::from_xml(file.model_path()).unwrap();
    let task = file.build(&model).unwrap();
    (model, task)
}

/// The error a task file's text gives over the walker's model.
fn error_of(text: &str) -> String {
    let path = task_file("bad.toml");
    let model = TaskName::Walker.model().unwrap();
    match TaskFile::parse(&path, text.to_string()).and_then(|f| f.build(&model)) {
        Ok(_) => panic!("the file was accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

const GOOD: &str = r#"model = "../models/walker.xml"
frame_skip = 4
steps = 10
[[cost]]
residual = { body = "torso", quantity = "position", index = 2 }
target = 1.2
weight = 1
[progress]
residual = { body = "torso", index = 2 }
threshold = 0.8
"#;

#[test]
fn the_walker_file_costs_what_the_built_in_walker_costs() {
    let (model, file) = load("walker.toml");
    let walker = TaskName::Walker.build(&model).unwrap();
    assert_eq!((file.frame_skip(), file.success_threshold()), (walker.frame_skip(), walker.success_threshold()));
    assert_eq!(file.defaults().unwrap().steps, 500);
    assert_eq!(
        file.defaults().unwrap().config,
        PlannerConfig { method: Method::Cem, ..TaskName::Walker.defaults().config }
    );
    // the same states, reached by the same actions, cost the same (to rounding: the
    // built-in reads the torso's quaternion, the file its rotation matrix)
    let (mut a, mut b) = (Data::new(&model).unwrap(), Data::new(&model).unwrap());
    walker.reset(&mut a).unwrap();
    file.reset(&mut b).unwrap();
    assert_eq!(a.qpos(), b.qpos());
    for k in 0..40 {
        let action: Vec<f64> = (0..model.nu()).map(|u| ((k * 7 + u * 3) % 11) as f64 / 5.0 - 1.0).collect();
        let (ra, rb) =
            (advance_world(&mut a, &walker, &action, k).unwrap(), advance_world(&mut b, &file, &action, k).unwrap());
        assert_eq!(ra.qpos, rb.qpos, "step {k}");
        assert!((ra.cost - rb.cost).abs() < 1e-9 * ra.cost.abs().max(1.0), "step {k}: {} vs {}", ra.cost, rb.cost);
        assert_eq!(ra.progress, rb.progress, "step {k}");
    }
}

/// docs/results/go1-walk-trot.toml, the gait study: it loads over the Go1, and its trot
/// asks a foot's height only while that foot swings, FL with RR, then FR with RL.
#[test]
fn the_trot_study_asks_each_foot_only_while_it_swings() {
    let file =
        TaskFile::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/results/go1-walk-trot.toml")).unwrap();
    let model = Model::from_xml(file.model_path()).unwrap();
    let task = file.build(&model).unwrap();
    let feet: Vec<_> = task.terms.iter().filter(|t| t.name.ends_with("foot height - the trot's")).collect();
    let names: Vec<_> = feet.iter().map(|t| &t.name[..2]).collect();
    assert_eq!(names, ["FR", "FL", "RR", "RL"]);
    let swinging = |t: f64| feet.iter().map(|term| term.target.asks_at(t, 0)).collect::<Vec<_>>();
    assert_eq!(swinging(0.0), [false, true, true, false], "FL and RR mid-swing at 0 s");
    assert_eq!(swinging(0.25), [true, false, false, true], "FR and RL half a cycle later");
    assert_eq!(swinging(0.5), swinging(0.0), "2 Hz");
}

#[test]
fn a_rollout_and_the_world_score_a_step_from_the_same_state() {
    for name in ["go1-stand.toml", "go1-walk.toml", "h1-balance.toml", "walker.toml"] {
        let (model, task) = load(name);
        let mut world = Data::new(&model).unwrap();
        let mut rollout = Data::new(&model).unwrap();
        task.reset(&mut world).unwrap();
        let start = world.snapshot();
        // The world restarts from the snapshot, as the planner does: on MuJoCo 2.2.2 a Go1
        // reset to its keyframe and one restored from that reset's snapshot part by about
        // 1e-12 within a few steps (docs/task-files.md), so this checks what the costs
        // read, from one state.
        world.restore(&start).unwrap();
        let action: Vec<f64> = model
            .ctrl_ranges()
            .iter()
            .map(|&(lo, hi)| if lo.is_finite() { 0.3 * lo + 0.7 * hi } else { 0.2 })
            .collect();
        let record = advance_world(&mut world, &task, &action, 0).unwrap();
        let seq = Array2::from_shape_vec((1, model.nu()), action.clone()).unwrap();
        let cost = rollout_cost(&mut rollout, &task, &start, seq.view()).unwrap();
        assert_eq!(cost.to_bits(), record.cost.to_bits(), "{name}: rollout {cost} vs world {}", record.cost);
    }
}

#[test]
fn the_robots_load_with_menageries_sizes() {
    for (file, nq, nv, nu) in [("go1.xml", 19, 18, 12), ("h1.xml", 26, 25, 19)] {
        let model = Model::from_xml(common::asset(file)).unwrap();
        assert_eq!((model.nq(), model.nv(), model.nu(), model.timestep()), (nq, nv, nu, 0.002), "{file}");
    }
}

#[test]
fn a_robot_plans_a_few_steps_with_the_same_bits_on_any_thread_count() {
    for name in ["go1-stand.toml", "go1-walk.toml", "h1-balance.toml"] {
        let (model, task) = load(name);
        let config = PlannerConfig { method: Method::Ps, samples: 8, horizon: 6, ..task.defaults().unwrap().config };
        let runs: Vec<_> = [1, 2, 3]
            .into_iter()
            .map(|threads| {
                let mut env = Data::new(&model).unwrap();
                let mut sim = Sim::new(&model, threads).unwrap();
                run_mpc(&mut env, &mut sim, &task, &config, 4, 7, &mut ()).unwrap()
            })
            .collect();
        assert!(runs[0].steps.iter().all(|s| s.cost.is_finite()));
        assert_ne!(runs[0].steps[0].qpos, runs[0].steps[3].qpos, "{name}: the robot did not move");
        assert_eq!(runs[0], runs[1], "{name}: 1 and 2 threads");
        assert_eq!(runs[0], runs[2], "{name}: 1 and 3 threads");
    }
}

/// go1-stand starts where go1.xml's keyframe `back` puts the robot, written out in the
/// file, so that a model without that keyframe (Menagerie's `unitree_go1`) runs it too:
/// the same start, and the same first steps, as from the keyframe.
/// The gradient step's derivatives fan out over the planner's threads: a robot planning
/// with it gives the same bits on 1, 2 and 3 threads, and the step changes the plan.
#[test]
fn a_robot_with_the_gradient_step_gives_the_same_bits_on_any_thread_count() {
    let (model, task) = load("go1-stand.toml");
    let defaults = task.defaults().unwrap().config;
    assert_eq!((defaults.gradient_iters, defaults.derivatives), (1, mpc_core::Derivatives::Mujoco), "go1-stand's own");
    let config = PlannerConfig { method: Method::Ps, samples: 8, horizon: 5, ..defaults };
    let sampling = PlannerConfig { gradient_iters: 0, ..config.clone() };
    let play = |config: &PlannerConfig, threads| {
        let mut env = Data::new(&model).unwrap();
        let mut sim = Sim::new(&model, threads).unwrap();
        run_mpc(&mut env, &mut sim, &task, config, 3, 7, &mut ()).unwrap()
    };
    let one = play(&config, 1);
    assert_eq!(one, play(&config, 2), "1 and 2 threads");
    assert_eq!(one, play(&config, 3), "1 and 3 threads");
    assert_ne!(one.steps, play(&sampling, 1).steps, "the gradient step moved the plan");
}

#[test]
fn go1_stand_starts_from_its_keyframe_written_out_and_needs_no_keyframe() {
    let (model, task) = load("go1-stand.toml");
    let frame = model.keyframe("back").unwrap();
    assert_eq!((&task.start.qpos, &task.start.qvel, &task.start.ctrl), (&frame.qpos, &frame.qvel, &frame.ctrl));
    let text = std::fs::read_to_string(task_file("go1-stand.toml")).unwrap();
    let start = text.find("start.qpos").unwrap();
    let end = start + text[start..].find("start.ctrl").unwrap();
    let end = end + text[end..].find('\n').unwrap();
    let by_keyframe = format!("{}start = {{ keyframe = \"back\" }}{}", &text[..start], &text[end..]);
    let keyed = TaskFile::parse(task_file("go1-stand.toml"), by_keyframe).unwrap().build(&model).unwrap();
    let config = PlannerConfig { method: Method::Ps, samples: 8, horizon: 6, ..task.defaults().unwrap().config };
    let play = |task: &FileTask| {
        let mut env = Data::new(&model).unwrap();
        let mut sim = Sim::new(&model, 1).unwrap();
        run_mpc(&mut env, &mut sim, task, &config, 3, 7, &mut ()).unwrap()
    };
    assert_eq!(play(&task), play(&keyed), "the written-out start plays as the keyframe does");

    let xml = std::fs::read_to_string(common::asset("go1.xml")).unwrap();
    let (from, to) = (xml.find("<key name=\"back\"").unwrap(), xml.find("</keyframe>").unwrap());
    let without_back = format!("{}{}", &xml[..from], &xml[to..]);
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("go1.xml"), without_back).unwrap();
    let menagerie_like = Model::from_xml(dir.path().join("go1.xml")).unwrap();
    assert!(menagerie_like.keyframe("back").is_err(), "the keyframe is gone");
    let file = TaskFile::read(task_file("go1-stand.toml")).unwrap();
    assert_eq!(file.build(&menagerie_like).unwrap().start, task.start, "it starts on its back all the same");
    let bad = text.replace("start.ctrl = [0, 0.9,", "start.ctrl = [0.9,");
    let e = TaskFile::parse(task_file("go1-stand.toml"), bad).unwrap().build(&model).unwrap_err().to_string();
    assert!(
        e.contains("go1-stand.toml:") && e.contains("start.ctrl") && e.contains("11 values") && e.contains("nu = 12"),
        "{e}"
    );
}

#[test]
fn a_good_file_loads_and_its_mistakes_are_named_by_file_line_and_key() {
    assert!(error_of("").contains("missing field"), "an empty file is refused");
    let model = TaskName::Walker.model().unwrap();
    TaskFile::parse(task_file("good.toml"), GOOD.to_string()).unwrap().build(&model).unwrap();
    let cases: [(&str, &str, &[&str]); 12] = [
        (GOOD.replace("weight = 1", "wieght = 1").leak(), "bad.toml:7: wieght", &["unknown field", "weight"]),
        (
            GOOD.replace("body = \"torso\", quantity", "body = \"trso\", quantity").leak(),
            "bad.toml:5: cost[0].residual.body",
            &["trso", "torso", "thigh"],
        ),
        (
            GOOD.replace("target = 1.2", "target = [1.2, 0]").leak(),
            "bad.toml:6: cost[0].target",
            &["2 values", "residual of 1"],
        ),
        (
            GOOD.replace("weight = 1", "weight = 1\nnorm = \"cubic\"").leak(),
            "bad.toml:8: cost[0].norm",
            &["cubic", "quadratic, smooth-abs, l2"],
        ),
        (GOOD.replace("weight = 1", "weight = -1").leak(), "bad.toml:7: cost[0].weight", &["-1", ">= 0"]),
        (GOOD.replace("weight = 1", "weight = \"heavy\"").leak(), "bad.toml:7: cost[0].weight", &["expected f64"]),
        (
            format!(
                "{GOOD}[goal.course]  # shown\nwaypoints = [{{ at = 0.0, position = [1, 0, 1] }}]\npreview = \"no\"\n"
            )
            .leak(),
            "bad.toml:13: goal.course.preview",
            &["expected a boolean"],
        ),
        (
            GOOD.replace("body = \"torso\", quantity", "sensor = \"imu\", quantity").leak(),
            "bad.toml:5: cost[0].residual.sensor",
            &["imu", "its sensor names: none"],
        ),
        (
            GOOD.replace("index = 2 }\ntarget", "index = 5 }\ntarget").leak(),
            "bad.toml:5: cost[0].residual.index",
            &["index 5", "3 values"],
        ),
        (
            GOOD.replace("quantity = \"position\"", "quantity = \"spin\"").leak(),
            "bad.toml:5: cost[0].residual.quantity",
            &["spin", "zaxis"],
        ),
        (GOOD.replace("threshold = 0.8", "threshold = 0.8\n[planner]\nhorizn = 3").leak(), "", &[]),
        (
            GOOD.replace("steps = 10", "steps = 10\nstart = { keyframe = \"home\" }").leak(),
            "bad.toml:4: start.keyframe",
            &["home", "its keyframe names: none"],
        ),
    ];
    for (text, place, words) in cases {
        if place.is_empty() {
            // planner keys are read when the defaults are asked for
            let task = TaskFile::parse(task_file("bad.toml"), text.to_string()).unwrap().build(&model).unwrap();
            let e = task.defaults().unwrap_err().to_string();
            assert!(e.contains("bad.toml:12: planner.horizn") && e.contains("horizon, samples"), "{e}");
            continue;
        }
        let e = error_of(text);
        assert!(e.contains(place), "expected `{place}` in: {e}");
        for w in words {
            assert!(e.contains(w), "expected `{w}` in: {e}");
        }
    }
    let missing = TaskFile::read(task_file("no-such.toml")).unwrap_err();
    assert!(matches!(missing, Error::Unreadable { .. }) && missing.to_string().contains("no-such.toml"), "{missing}");
}

#[test]
fn the_cli_plays_a_task_file_and_refuses_a_bad_one_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    // a shipped task file by name, and the same file by path, give the same bits
    let small = ["--method", "ps", "--samples", "4", "--horizon", "4", "--steps", "3", "--no-rrd", "--json"];
    let by_name = common::run_mpc_in(dir.path(), &[&["--task", "go1-stand"][..], &small].concat());
    assert!(by_name.status.success(), "{}", String::from_utf8_lossy(&by_name.stderr));
    let path = task_file("go1-stand.toml");
    let by_path = common::run_mpc_in(dir.path(), &[&["--task-file", path.to_str().unwrap()][..], &small].concat());
    assert!(by_path.status.success(), "{}", String::from_utf8_lossy(&by_path.stderr));
    let json = |out: &std::process::Output| -> serde_json::Value { serde_json::from_slice(&out.stdout).unwrap() };
    let (a, b) = (json(&by_name), json(&by_path));
    assert_eq!(a["task"], "go1-stand");
    assert_eq!((&a["mpc"], &a["steps"]), (&b["mpc"], &b["steps"]));
    assert_eq!(a["model"], "built-in go1.xml");
    assert!(b["model"].as_str().unwrap().ends_with("mpc-core/tasks/../models/go1.xml"), "{}", b["model"]);

    // a bad file: one error line that names the file, the line and the key, exit 1, no output
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, GOOD.replace("body = \"torso\", quantity", "body = \"trso\", quantity")).unwrap();
    let walker = common::asset("walker.xml");
    let out = common::run_mpc_in(
        dir.path(),
        &["--task-file", bad.to_str().unwrap(), "--model", walker.to_str().unwrap(), "--steps", "2"],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("bad.toml:5: cost[0].residual.body") && err.contains("torso"), "{err}");
    assert!(out.stdout.is_empty() && !dir.path().join("outputs").exists(), "nothing written");

    // `mpc tasks` lists the shipped task files after the built-in tasks
    let tasks = common::run_mpc_in(dir.path(), &["tasks"]);
    let text = String::from_utf8_lossy(&tasks.stdout);
    assert!(
        text.contains("go1-walk")
            && text.contains("h1-balance")
            && text.contains("walker-file")
            && text.find("cartpole") < text.find("go1-stand"),
        "{text}"
    );
    // a task that plans with another method than the chapter's CEM says so
    let says_ps = |name: &str| {
        let line = text.lines().find(|l| l.starts_with(&format!("{name} "))).unwrap();
        line.split_whitespace().take(10).any(|word| word == "ps")
    };
    assert!(says_ps("h1-balance") && says_ps("go1-stand"), "{text}");
    assert!(!says_ps("walker-file") && !says_ps("cartpole"), "{text}");
}

#[test]
fn a_push_moves_the_world_and_never_the_planners_model() {
    let (model, task) = load("h1-balance.toml");
    let push = task.pushes[0].clone();
    let (mut world, mut model_copy) = (Data::new(&model).unwrap(), Data::new(&model).unwrap());
    task.reset(&mut world).unwrap();
    task.reset(&mut model_copy).unwrap();
    let action = vec![0.0; model.nu()];
    let dt = task.control_dt();
    let steps = ((push.until / dt).ceil() as usize) + 1;
    for k in 0..steps {
        let before_push = world.time() < push.from - 1e-6;
        advance_world(&mut world, &task, &action, k).unwrap(); // the world's step: the push applies
        mpc_core::step_task(&mut model_copy, &task, &action).unwrap(); // a rollout's step: it never does
        assert_eq!(before_push, world.qvel() == model_copy.qvel(), "step {k}, time {}", world.time());
    }
    assert!(world.qvel() != model_copy.qvel(), "the push never reached the world");
}

#[test]
fn a_task_file_names_its_own_method_and_the_flag_still_wins() {
    let small = ["--steps", "1", "--samples", "2", "--horizon", "3", "--no-rrd"];
    let method = |args: &[&str]| common::run_json(&[args, &small].concat())["method"].clone();
    assert_eq!(method(&["--task", "h1-balance"]), "ps", "the file's own");
    assert_eq!(method(&["--task", "h1-balance", "--method", "mppi"]), "mppi", "the flag wins");
    assert_eq!(method(&["--task", "go1-stand"]), "ps", "the file's own");
    assert_eq!(method(&["--task", "walker-file", "--knots", "2"]), "cem", "a file that names none: the chapter's");
    assert_eq!(method(&["--task", "acrobot"]), "cem", "every built-in task: the chapter's");

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dance.toml");
    let walker = std::fs::read_to_string(task_file("walker.toml")).unwrap();
    let model = task_file("../models/walker.xml");
    let text = walker
        .replace("../models/walker.xml", model.to_str().unwrap())
        .replace("[planner]", "[planner]\nmethod = \"dance\"");
    std::fs::write(&path, text).unwrap();
    let out = common::run_mpc_in(dir.path(), &["--task-file", path.to_str().unwrap(), "--steps", "1"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("dance.toml:11: planner.method") && err.contains("unknown method `dance`"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
}
