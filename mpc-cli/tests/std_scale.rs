//! `std-scale = "ctrl-range"` (`--std-scale ctrl-range`): the sampling std a plan call
//! starts from is `init_std` times each actuator's half range, as MJPC scales its noise;
//! the default keeps `init_std` in the actuators' own units, bit for bit.

mod common;

use common::{asset, run_json};
use mpc_core::{
    plan, run_mpc, Data, Iteration, Method, Model, Observer, PlannerConfig, SeededNoise, Sim, StdScale, Task, TaskFile,
    WarmStart,
};

struct FirstStd(Option<ndarray::Array2<f64>>);

impl Observer for FirstStd {
    fn on_iteration(&mut self, it: &Iteration<'_>) {
        self.0.get_or_insert_with(|| it.std.to_owned());
    }
}

#[test]
fn ctrl_range_scales_each_actuators_std_by_its_half_range() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../mpc-core/tasks/h1-balance.toml");
    let file = TaskFile::read(path).unwrap();
    let model = Model::from_xml(file.model_path()).unwrap();
    let task = file.build(&model).unwrap();
    let mut data = Data::new(&model).unwrap();
    task.reset(&mut data).unwrap();
    let start = data.snapshot();
    let config = |std_scale| PlannerConfig {
        method: Method::Ps,
        samples: 4,
        horizon: 3,
        iters: 1,
        init_std: 0.1,
        std_scale,
        ..PlannerConfig::default()
    };
    let first_std = |std_scale| {
        let mut sim = Sim::new(&model, 1).unwrap();
        let mut seen = FirstStd(None);
        let warm = WarmStart::zeros(3, model.nu());
        plan(&mut sim, &task, &start, &warm, &config(std_scale), &mut SeededNoise::new(0), &mut seen).unwrap();
        seen.0.unwrap()
    };
    let scaled = first_std(StdScale::CtrlRange);
    for (j, &(lo, hi)) in model.ctrl_ranges().iter().enumerate() {
        let want = 0.1 * 0.5 * (hi - lo);
        assert!(scaled.column(j).iter().all(|&s| s == want), "actuator {j}: {:?} != {want}", scaled.column(j));
    }
    // the H1's motors span +-18 N m (elbows) to +-300 N m (knees)
    let at = |name: &str| scaled[[0, model.actuator_index(name).unwrap()]];
    assert_eq!((at("left_elbow"), at("left_knee")), (1.8, 30.0));
    assert!(first_std(StdScale::Uniform).iter().all(|&s| s == 0.1));
}

#[test]
fn on_a_range_of_plus_minus_one_both_scales_give_the_same_bits() {
    // the cartpole's motor spans [-1, 1]: half its range is 1, so the std is init_std either way
    let model = Model::from_xml(asset("cartpole.xml")).unwrap();
    let task = mpc_core::Cartpole::new(&model).unwrap();
    let episode = |std_scale| {
        let config = PlannerConfig { std_scale, ..PlannerConfig::default() };
        let (mut env, mut sim) = (Data::new(&model).unwrap(), Sim::new(&model, 2).unwrap());
        run_mpc(&mut env, &mut sim, &task, &config, 10, 3, &mut ()).unwrap()
    };
    let (uniform, ranged) = (episode(StdScale::Uniform), episode(StdScale::CtrlRange));
    let actions = |e: &mpc_core::Episode| e.steps.iter().map(|s| s.action.clone()).collect::<Vec<_>>();
    assert_eq!(actions(&uniform), actions(&ranged));
}

#[test]
fn the_cli_and_task_files_take_it_and_name_a_bad_one() {
    let plain = run_json(&["--task", "particle", "--steps", "2", "--no-rrd"]);
    assert!(plain.get("std_scale").is_none(), "no key by default: {plain}");
    let ranged = run_json(&["--task", "particle", "--steps", "2", "--no-rrd", "--std-scale", "ctrl-range"]);
    assert_eq!(ranged["std_scale"], "ctrl-range");

    let dir = tempfile::tempdir().unwrap();
    let walker = std::fs::read_to_string(asset("../mpc-core/tasks/walker.toml")).unwrap();
    let walker = walker.replace("../models/walker.xml", asset("../mpc-core/models/walker.xml").to_str().unwrap());
    let write = |name: &str, scale: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, walker.replace("init-std = 0.3", &format!("init-std = 0.3\nstd-scale = {scale}")))
            .unwrap();
        path
    };
    let good = write("good.toml", "\"ctrl-range\"");
    let v = run_json(&["--task-file", good.to_str().unwrap(), "--steps", "1", "--samples", "2", "--no-rrd"]);
    assert_eq!(v["std_scale"], "ctrl-range");
    let bad = write("bad.toml", "\"wide\"");
    let out = common::run_mpc_in(dir.path(), &["--task-file", bad.to_str().unwrap(), "--steps", "1"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("planner.std-scale") && err.contains("unknown std scale `wide`"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
}
