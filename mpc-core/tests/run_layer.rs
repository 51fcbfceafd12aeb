//! The run layer both front ends stand on (`mpc_core::run`): a task picked by name or
//! file, one episode and its baseline, and its report, as the CLI and Python give them.

mod common;

use common::asset;
use mpc_core::run::{play, play_as, Asked, ModelSource, Playing, Report, TaskChoice};
use mpc_core::{
    run_mpc, run_mpc_with_latency, run_random, Data, Error, Latency, PlanPhysics, PlannerConfig, Shipped, Sim, TaskName,
};

#[test]
fn a_task_is_picked_by_name_or_by_file_and_an_unknown_name_lists_the_known_ones() {
    assert_eq!(TaskChoice::of("acrobot", None).unwrap(), TaskChoice::Builtin(TaskName::Acrobot));
    assert_eq!(TaskChoice::of("go1-walk", None).unwrap(), TaskChoice::Shipped(Shipped::find("go1-walk").unwrap()));
    let file = asset("no-such.toml");
    assert_eq!(TaskChoice::of("acrobot", Some(&file)).unwrap(), TaskChoice::File(file.clone()), "a file wins");
    match TaskChoice::of("nope", None) {
        Err(Error::InvalidConfig(message)) => {
            assert!(message.starts_with("unknown task `nope` (expected one of cartpole, "), "{message}");
            assert!(message.contains("h1-balance"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    // a missing task file is the file's own error, its `io::Error` kept
    match TaskChoice::of("cartpole", Some(&file)).unwrap().load(None) {
        Err(Error::Unreadable { source, .. }) => assert_eq!(source.kind(), std::io::ErrorKind::NotFound),
        other => panic!("{other:?}"),
    }
}

#[test]
fn one_word_names_a_task_or_a_task_files_path_and_a_compiled_model_replaces_the_tasks_own() {
    // what an agent's `task_id` is: a built-in task, a shipped file, or a path on disk
    assert_eq!(TaskChoice::named("acrobot"), Some(TaskChoice::Builtin(TaskName::Acrobot)));
    assert_eq!(TaskChoice::named("h1-balance"), Some(TaskChoice::Shipped(Shipped::find("h1-balance").unwrap())));
    let walker = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tasks/walker.toml");
    let path = walker.to_str().unwrap();
    assert_eq!(TaskChoice::named(path), Some(TaskChoice::File(walker.clone())));
    assert_eq!(TaskChoice::named("no-such-task"), None);
    // over a model already compiled (here the cartpole at a 5 ms step): the task is built
    // over that model, which comes back; without one, over the task's own (10 ms)
    let xml = TaskName::Cartpole.mjcf().replace(r#"timestep="0.01""#, r#"timestep="0.005""#);
    let model = mpc_core::Model::from_xml_str("cartpole.xml", &xml).unwrap();
    let (task, world) = TaskChoice::named("cartpole").unwrap().load_over(Some(model)).unwrap();
    let (own, own_world) = TaskChoice::named("cartpole").unwrap().load_over(None).unwrap();
    assert_eq!((task.label(), world.timestep()), (own.label(), 0.005));
    assert_eq!(own_world.timestep(), 0.01);
    let (file_task, file_world) = TaskChoice::named(path).unwrap().load_over(None).unwrap();
    assert_eq!((file_task.label(), file_world.nu()), ("walker-file".to_string(), 6));
}

#[test]
fn a_model_file_replaces_the_tasks_own_and_the_source_names_it() {
    let own = TaskChoice::of("cartpole", None).unwrap().load(None).unwrap();
    assert_eq!(own.source, ModelSource::BuiltIn(TaskName::Cartpole));
    assert_eq!(own.source.to_string(), "built-in cartpole.xml");
    assert_eq!(own.source.mjcf(), Some(TaskName::Cartpole.mjcf()));
    let path = asset("cartpole.xml");
    let file = TaskChoice::of("cartpole", None).unwrap().load(Some(&path)).unwrap();
    assert_eq!(file.source.to_string(), path.display().to_string());
    assert_eq!(file.source.mjcf(), None);
    let shipped = TaskChoice::of("go1-stand", None).unwrap().load(None).unwrap();
    assert_eq!(shipped.source.to_string(), "built-in go1.xml");
    assert!(shipped.file_text.unwrap().contains("name = \"go1-stand\""));
}

#[test]
fn play_is_the_lock_step_episode_then_the_baseline_bit_for_bit() {
    let loaded = TaskChoice::of("cartpole", None).unwrap().load(None).unwrap();
    let config = PlannerConfig { samples: 16, horizon: 10, ..PlannerConfig::default() };
    let (model, task) = (&loaded.model, &loaded.task);
    let mut env = Data::new(model).unwrap();
    let mut sim = Sim::new(model, 2).unwrap();
    let played = play(&mut env, &mut sim, task, &config, 12, 3, &mut ()).unwrap();
    let mut env = Data::new(model).unwrap();
    let mut sim = Sim::new(model, 1).unwrap();
    let mpc = run_mpc(&mut env, &mut sim, task, &config, 12, 3, &mut ()).unwrap();
    let random = run_random(&mut env, task, 12, 3).unwrap();
    assert_eq!(played.mpc.steps, mpc.steps);
    assert_eq!(played.random.steps, random.steps);
    assert_ne!(played.mpc.steps, played.random.steps);
    assert!(played.latency.is_none() && played.realtime.is_none() && played.identified.is_none());
}

#[test]
fn play_as_another_schedule_is_that_runner_then_the_same_baseline() {
    let loaded = TaskChoice::of("cartpole", None).unwrap().load(None).unwrap();
    let config = PlannerConfig { samples: 16, horizon: 10, ..PlannerConfig::default() };
    let (model, task) = (&loaded.model, &loaded.task);
    let mut env = Data::new(model).unwrap();
    let mut sim = Sim::new(model, 2).unwrap();
    let playing = Playing::Latency(Latency::Steps(2));
    let played = play_as(&mut env, &mut sim, task, &config, 12, 3, playing, &mut ()).unwrap();
    let mut env = Data::new(model).unwrap();
    let mut sim = Sim::new(model, 1).unwrap();
    let noise = config.noise.seeded(3, config.beta);
    let (mpc, stats) =
        run_mpc_with_latency(&mut env, &mut sim, task, &config, 12, noise, Latency::Steps(2), &mut ()).unwrap();
    assert_eq!(played.mpc.steps, mpc.steps);
    assert_eq!(played.latency, Some(stats));
    assert_eq!(played.random.steps, run_random(&mut env, task, 12, 3).unwrap().steps);
    // two steps late is not the lock step
    let mut env = Data::new(model).unwrap();
    let lock_step = play(&mut env, &mut sim, task, &config, 12, 3, &mut ()).unwrap();
    assert_ne!(played.mpc.steps, lock_step.mpc.steps);
    assert_eq!(played.random.steps, lock_step.random.steps);
}

#[test]
fn the_report_is_the_clis_json_object_in_its_order() {
    let loaded = TaskChoice::of("cartpole", None).unwrap().load(None).unwrap();
    let config = PlannerConfig { samples: 8, horizon: 5, ..PlannerConfig::default() };
    let mut env = Data::new(&loaded.model).unwrap();
    let mut sim = Sim::new(&loaded.model, 1).unwrap();
    let played = play(&mut env, &mut sim, &loaded.task, &config, 4, 0, &mut ()).unwrap();
    let report = Report::new(Asked::new(0, 4, 1), &loaded.source, &loaded.task, &played);
    let text = report.json();
    assert!(
        text.starts_with(r#"{"task":"cartpole","seed":0,"method":"cem","break":null,"horizon":5,"samples":8,"#),
        "{text}"
    );
    assert!(text.ends_with(r#","latency":null,"identify":null,"realtime":null}"#), "{text}");
    assert!(!text.contains("plan_physics") && !text.contains("estimate"), "absent unless asked: {text}");
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(json["model"], "built-in cartpole.xml");
    assert_eq!(json["steps"], 4);
    assert_eq!(json["mj_steps"], played.mpc.sim_mj_steps + played.mpc.env_mj_steps);
    assert_eq!(json["mpc"]["mean_cost"].as_f64().unwrap().to_bits(), report.mpc.mean_cost.to_bits());

    // a planning physics of its own is named, each part null where the world's is kept
    let asked =
        Asked { plan_physics: PlanPhysics { timestep: Some(0.01), ..PlanPhysics::default() }, ..Asked::new(0, 4, 1) };
    let json: serde_json::Value =
        serde_json::from_str(&Report::new(asked, &loaded.source, &loaded.task, &played).json()).unwrap();
    assert_eq!(json["plan_physics"], serde_json::json!({"timestep": 0.01, "cone": null, "impratio": null}));
}
