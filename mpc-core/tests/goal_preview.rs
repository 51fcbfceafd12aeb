//! A task file's goal with `preview = false`: the planner's rollouts are scored against
//! the goal as it stood when the plan was made, never the waypoint a rollout runs into;
//! the world (and a goal with the default preview) is scored against the goal of its
//! own time.

use std::path::{Path, PathBuf};

use mpc_core::{rollout_cost, Data, FileTask, Model, Retimed, Sim, State, Task, TaskFile};
use ndarray::{Array2, Array3};

fn go1_walk() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tasks/go1-walk.toml")
}

/// go1-walk's file with its course's `preview` set, over its model.
fn walk(preview: bool) -> (Model, FileTask) {
    let text = std::fs::read_to_string(go1_walk()).unwrap();
    let text: String = text
        .lines()
        .filter(|line| !line.starts_with("preview"))
        .map(|line| match line {
            "mocap = \"goal\"" => format!("{line}\npreview = {preview}\n"),
            _ => format!("{line}\n"),
        })
        .collect();
    let file = TaskFile::parse(go1_walk(), text).unwrap();
    let model = Model::from_xml(file.model_path()).unwrap();
    let task = file.build(&model).unwrap();
    assert_eq!(task.goals[0].preview, preview);
    (model, task)
}

/// The Go1 standing at its start, the clock at `time`.
fn standing_at(model: &Model, task: &FileTask, time: f64) -> State {
    let mut data = Data::new(model).unwrap();
    task.reset(&mut data).unwrap();
    data.set_time(time);
    data.forward().unwrap();
    data.snapshot()
}

/// Ten control steps of the standing pose: 0.2 s, past the course's first move at 6 s
/// from a plan made at 5.9 s.
fn standing_pose(model: &Model) -> Array2<f64> {
    let pose = [0.0, 0.9, -1.8];
    Array2::from_shape_fn((10, model.nu()), |(_, u)| pose[u % 3])
}

#[test]
fn without_preview_a_plan_sees_the_goal_of_its_own_time() {
    let (model, task) = walk(false);
    let pose = standing_pose(&model);
    let action = pose.row(0).to_vec();
    let mut data = Data::new(&model).unwrap();
    data.restore(&standing_at(&model, &task, 6.1)).unwrap();
    let after = task.state_cost(&data, &action); // the world's: the second goal, 1 m away
    let planned = task.planned_cost(&data, &action, 5.9);
    data.set_time(5.9);
    let before = task.state_cost(&data, &action); // the first goal, where the Go1 stands
    assert_eq!(planned.to_bits(), before.to_bits());
    assert!(after > before + 1.0, "the move costs: {after} against {before}");
}

#[test]
fn the_planners_rollouts_are_scored_as_the_plan_sees_the_task() {
    for preview in [false, true] {
        let (model, task) = walk(preview);
        let start = standing_at(&model, &task, 5.9);
        let seq = standing_pose(&model);
        let samples = Array3::from_shape_fn((1, seq.nrows(), seq.ncols()), |(_, t, u)| seq[[t, u]]);
        let mut sim = Sim::new(&model, 1).unwrap();
        let mut costs = [0.0];
        sim.rollout_costs(&task, &start, samples.view(), &mut costs, &mut []).unwrap();
        let mut data = Data::new(&model).unwrap();
        let world = rollout_cost(&mut data, &task, &start, seq.view()).unwrap();
        let seen = Retimed::new(&task, task.frame_skip()).planned_at(start.time);
        let planned = rollout_cost(&mut data, &seen, &start, seq.view()).unwrap();
        assert_eq!(costs[0].to_bits(), planned.to_bits(), "preview {preview}");
        if preview {
            assert_eq!(planned.to_bits(), world.to_bits(), "with preview the plan sees what the world will");
        } else {
            assert!(world > planned + 1.0, "the rollout ran into the next goal: {world} against {planned}");
        }
    }
}
