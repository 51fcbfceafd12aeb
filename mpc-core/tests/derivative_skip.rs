//! `derivative_skip` (MJPC's): a task file's `[planner]` key, read into the planner's
//! config and refused with its file, line and key when it is not a whole number; and a
//! plan of go1-walk whose gradient step skips is another plan than the one that
//! linearises every step, with its bits on any thread count.

use std::path::{Path, PathBuf};

use mpc_core::{plan, Data, Model, PlannerConfig, SeededNoise, Sim, Task, TaskFile, WarmStart};

/// go1-walk's file with its own `derivative-skip` line (every sixth step, since
/// 2026-12-21) replaced by `line`.
fn go1_walk_with(line: &str) -> (PathBuf, String) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tasks/go1-walk.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let own = text.lines().find(|l| l.starts_with("derivative-skip = ")).expect("go1-walk skips");
    let text = text.replace(own, line);
    (path, text)
}

#[test]
fn a_task_file_sets_the_skip_and_a_bad_one_is_named_by_line_and_key() {
    let (path, text) = go1_walk_with("derivative-skip = 3");
    let file = TaskFile::parse(path.clone(), text).unwrap();
    let model = Model::from_xml(file.model_path()).unwrap();
    assert_eq!(file.build(&model).unwrap().defaults().unwrap().config.derivative_skip, 3);
    let shipped = TaskFile::parse(path.clone(), std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(shipped.build(&model).unwrap().defaults().unwrap().config.derivative_skip, 5, "the file's own");
    let (path, text) = go1_walk_with("");
    let unsaid = TaskFile::parse(path.clone(), text).unwrap();
    assert_eq!(unsaid.build(&model).unwrap().defaults().unwrap().config.derivative_skip, 0, "off unless said");
    let (path, text) = go1_walk_with("derivative-skip = -1");
    let e = TaskFile::parse(path, text).unwrap().build(&model).unwrap().defaults().unwrap_err().to_string();
    assert!(e.contains("go1-walk.toml:") && e.contains("planner.derivative-skip") && e.contains(">= 0"), "{e}");
}

#[test]
fn a_plan_that_skips_derivatives_is_another_plan_with_the_same_bits_on_any_thread_count() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tasks/go1-walk.toml");
    let file = TaskFile::read(&path).unwrap();
    let model = Model::from_xml(file.model_path()).unwrap();
    let task = file.build(&model).unwrap();
    let defaults = task.defaults().unwrap().config;
    let mut data = Data::new(&model).unwrap();
    task.reset(&mut data).unwrap();
    let start = data.snapshot();
    let plan_with = |config: &PlannerConfig, threads: usize| {
        let mut sim = Sim::new(&model, threads).unwrap();
        let warm = WarmStart::zeros(config.horizon, model.nu());
        let mut noise = SeededNoise::new(3);
        plan(&mut sim, &task, &start, &warm, config, &mut noise, &mut ()).unwrap().mean
    };
    let (skipping, linearising) = (defaults.clone(), PlannerConfig { derivative_skip: 0, ..defaults.clone() });
    assert_eq!(skipping.derivative_skip, 5);
    let (every, skipped) = (plan_with(&linearising, 1), plan_with(&skipping, 1));
    assert_ne!(every, skipped, "interpolated dynamics, another plan");
    assert_eq!(plan_with(&skipping, 2), skipped, "the same bits on 2 threads");
    assert_eq!(plan_with(&skipping, 3), skipped, "and on 3");
}
