//! A planner's physics of its own (`--plan-timestep`, `--plan-cone`, `--plan-impratio`):
//! its rollouts step the planner's copy at its timestep, fewer physics steps to a control
//! step, while the world keeps its own; at the world's own settings nothing changes; and
//! every way to ask for it wrongly gets one clear error.

mod common;

use common::run_mpc_text as mpc;
use mpc_core::{
    rollout_cost, run_mpc, Cone, Data, Method, Model, PlanPhysics, PlannerConfig, Sim, Task, TaskFile, TaskName,
};
use ndarray::Array2;

/// go1-stand's file as it was until 2026-12-20, planning at the world's physics with no
/// gradient step, written into `dir` over the shipped model.
fn go1_stand_at_the_worlds_physics(dir: &std::path::Path) -> std::path::PathBuf {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let text = std::fs::read_to_string(root.join("mpc-core/tasks/go1-stand.toml")).unwrap();
    let model = root.join("mpc-core/models/go1.xml");
    let text = text.replace("model = \"../models/go1.xml\"", &format!("model = {:?}", model.to_str().unwrap()));
    let kept: String = text
        .lines()
        .filter(|l| !["plan-", "gradient-iters", "derivatives"].iter().any(|k| l.starts_with(k)))
        .map(|l| format!("{l}\n"))
        .collect();
    let path = dir.join("stand-at-the-worlds.toml");
    std::fs::write(&path, kept).unwrap();
    path
}

fn go1_stand() -> (Model, mpc_core::FileTask) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../mpc-core/tasks/go1-stand.toml");
    let file = TaskFile::read(path).unwrap();
    let model = Model::from_xml(file.model_path()).unwrap();
    let task = file.build(&model).unwrap();
    (model, task)
}

#[test]
fn a_coarse_rollout_steps_the_planners_timestep_through_the_same_control_period() {
    let (world, task) = go1_stand();
    let physics = PlanPhysics { timestep: Some(0.01), cone: Some(Cone::Pyramidal), impratio: Some(1.0) };
    let mut coarse = world.try_clone().unwrap();
    physics.apply(&mut coarse).unwrap();
    let frame_skip = physics.frame_skip(world.timestep(), task.frame_skip()).unwrap();
    assert_eq!(frame_skip, 2, "20 ms control at 10 ms");

    let mut start = Data::new(&world).unwrap();
    task.reset(&mut start).unwrap();
    let start = start.snapshot();
    let actions = Array2::from_shape_fn((5, world.nu()), |(t, j)| 0.3 * ((t + j) as f64).sin());
    let mut sim = Sim::new(&coarse, 1).unwrap().with_frame_skip(frame_skip).unwrap();
    let mut costs = [0.0];
    let samples = actions.clone().into_shape_with_order((1, 5, world.nu())).unwrap();
    sim.rollout_costs(&task, &start, samples.view(), &mut costs, &mut []).unwrap();
    assert_eq!(sim.mj_steps(), 5 * 2, "two physics steps a control step");

    // the same rollout by hand: the planner's model, two steps of 10 ms a control step
    let mut by_hand = Data::new(&coarse).unwrap();
    let retimed = mpc_core::Retimed::new(&task, 2);
    assert_eq!(rollout_cost(&mut by_hand, &retimed, &start, actions.view()).unwrap().to_bits(), costs[0].to_bits());
    assert!((by_hand.time() - 0.1).abs() < 1e-12, "5 control steps are 0.1 s: {}", by_hand.time());

    // and it is another model than the world's: the world's 50 fine steps land elsewhere
    let mut fine = Data::new(&world).unwrap();
    let fine_cost = rollout_cost(&mut fine, &task, &start, actions.view()).unwrap();
    assert!((fine.time() - by_hand.time()).abs() < 1e-12);
    assert_ne!(fine.qpos(), by_hand.qpos());
    assert_ne!(fine_cost.to_bits(), costs[0].to_bits());
}

#[test]
fn a_coarse_planner_keeps_its_bits_on_any_thread_count() {
    let (world, task) = go1_stand();
    let mut coarse = world.try_clone().unwrap();
    let physics = PlanPhysics { timestep: Some(0.01), ..PlanPhysics::default() };
    physics.apply(&mut coarse).unwrap();
    let sampling = PlannerConfig { gradient_iters: 0, ..task.defaults().unwrap().config };
    let config = PlannerConfig { method: Method::Ps, samples: 8, horizon: 6, ..sampling };
    let runs: Vec<_> = [1, 2, 3]
        .into_iter()
        .map(|threads| {
            let mut sim = Sim::new(&coarse, threads).unwrap().with_frame_skip(2).unwrap();
            let mut env = Data::new(&world).unwrap();
            run_mpc(&mut env, &mut sim, &task, &config, 4, 3, &mut ()).unwrap()
        })
        .collect();
    assert_eq!(runs[0].env_mj_steps, 4 * 10, "the world keeps its 10 steps of 2 ms");
    assert_eq!(runs[0].sim_mj_steps, 4 * 8 * 6 * 2, "the planner takes 2 of 10 ms");
    assert_eq!(runs[0], runs[1], "1 and 2 threads");
    assert_eq!(runs[0], runs[2], "1 and 3 threads");
}

#[test]
fn a_frame_skip_of_zero_is_refused() {
    let model = TaskName::Cartpole.model().unwrap();
    assert!(Sim::new(&model, 1).unwrap().with_frame_skip(0).is_err());
}

#[test]
fn the_cli_plans_coarser_when_asked_and_refuses_what_cannot_be() {
    let dir = tempfile::tempdir().unwrap();
    // MPPI: its plan weighs every cost, so another model gives another trajectory
    let file = go1_stand_at_the_worlds_physics(dir.path());
    let file = file.to_str().unwrap();
    let small =
        ["--task-file", file, "--method", "mppi", "--samples", "4", "--horizon", "4", "--steps", "3", "--no-rrd"];
    let run = |extra: &[&str]| {
        let csv = dir.path().join(format!("t{}.csv", extra.len()));
        let args = [&small[..], extra, &["--json", "--trajectory", csv.to_str().unwrap()]].concat();
        let (code, out, err) = mpc(dir.path(), &args);
        assert_eq!(code, Some(0), "{err}");
        (serde_json::from_str::<serde_json::Value>(&out).unwrap(), std::fs::read_to_string(csv).unwrap())
    };
    // the world's own timestep is the world's planner, bit for bit; the JSON says it was asked
    let (plain, plain_csv) = run(&[]);
    let (same, same_csv) = run(&["--plan-timestep", "0.002"]);
    assert!(plain_csv == same_csv, "the world's timestep changed the trajectory");
    assert!(plain.get("plan_physics").is_none(), "no key without the flags");
    assert_eq!(same["plan_physics"]["timestep"], 0.002);
    // a coarser, cheaper one plans with a fifth of the physics steps and another trajectory
    let (coarse, coarse_csv) = run(&["--plan-timestep", "0.01", "--plan-cone", "pyramidal", "--plan-impratio", "1"]);
    assert_eq!(coarse["sim_mj_steps"].as_u64().unwrap() * 5, plain["sim_mj_steps"].as_u64().unwrap());
    assert_eq!(coarse["env_mj_steps"], plain["env_mj_steps"]);
    assert_eq!(coarse["plan_physics"]["cone"], "pyramidal");
    assert!(coarse_csv != plain_csv, "the coarse planner gave the world's trajectory");

    // what cannot be: one line, exit 1 (clap's own usage errors exit 2), nothing written
    for (args, code, says) in [
        (&["--plan-timestep", "0.003"][..], 1, "does not divide the control period 0.02 s"),
        (&["--plan-timestep", "0"][..], 1, "does not divide"),
        (&["--plan-impratio", "-1"][..], 1, "impratio must be finite and > 0"),
        (&["--plan-cone", "round"][..], 2, "invalid value 'round'"),
    ] {
        let (got, out, err) = mpc(dir.path(), &[&small[..], args].concat());
        assert_eq!(got, Some(code), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: {out}");
        if code == 1 {
            assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        }
    }
    let (got, _, err) = mpc(dir.path(), &["--plan-timestep", "0.01", "--identify", "pole-mass", "--steps", "2"]);
    assert_eq!(got, Some(2), "{err}");
    assert!(err.contains("cannot be used with"), "{err}");
}

#[test]
fn a_task_file_sets_the_planners_physics_and_a_bad_one_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let models = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../mpc-core/models/go1.xml");
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../mpc-core/tasks/go1-stand.toml"),
    )
    .unwrap()
    .replace("model = \"../models/go1.xml\"", &format!("model = {:?}", models.to_str().unwrap()))
    .lines()
    .filter(|l| !l.starts_with("plan-")) // the file's own planning physics, given again below
    .map(|l| format!("{l}\n"))
    .collect::<String>();
    let with = |planner: &str| {
        let path = dir.path().join("stand.toml");
        std::fs::write(&path, text.replace("[planner]\n", &format!("[planner]\n{planner}\n"))).unwrap();
        TaskFile::read(&path).and_then(|f| {
            let model = Model::from_xml(f.model_path())?;
            f.build(&model)?.defaults()
        })
    };
    let physics = with("plan-timestep = 0.004\nplan-cone = \"pyramidal\"\nplan-impratio = 2").unwrap().physics;
    assert_eq!(physics, PlanPhysics { timestep: Some(0.004), cone: Some(Cone::Pyramidal), impratio: Some(2.0) });
    // the line inserted right after `[planner]`
    let at = text.lines().position(|l| l == "[planner]").unwrap() + 2;
    for (line, says) in [
        ("plan-timestep = 0.003", format!("stand.toml:{at}: planner.plan-timestep: ")),
        (
            "plan-cone = \"round\"",
            format!("stand.toml:{at}: planner.plan-cone: invalid configuration: unknown friction cone `round` (expected pyramidal or elliptic)"),
        ),
        ("plan-impratio = 0", format!("stand.toml:{at}: planner.plan-impratio: a number > 0, got 0")),
    ] {
        let err = with(line).unwrap_err().to_string();
        assert!(err.contains(&says), "{line}: {err}");
    }
}
