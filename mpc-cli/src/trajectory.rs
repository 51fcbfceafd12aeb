//! The trajectory file (`--trajectory`): the realised MPC episode, one row per control
//! step, with the identified parameters' estimates as extra columns where there are any.

use std::fmt::Write;

use mpc_core::{AnyTask, BuiltinTask, Episode};

/// The realised MPC episode, one row per control step. Floats use Rust's shortest
/// round-trip form, so they parse back to the same bits.
pub fn trajectory_csv(task: &AnyTask, episode: &Episode) -> String {
    let AnyTask::Builtin(BuiltinTask::Cartpole(task)) = task else { return generic_trajectory_csv(episode) };
    let mut s = String::from("step,action,x,theta,xdot,thetadot,cost,upright_cos\n");
    for (t, r) in episode.steps.iter().enumerate() {
        let theta = mpc_core::cartpole::wrap_angle(r.qpos[task.hinge]);
        let _ = writeln!(
            s,
            "{t},{},{},{theta},{},{},{},{}",
            r.action[0], r.qpos[task.slider], r.qvel[task.slider_dof], r.qvel[task.hinge_dof], r.cost, r.progress
        );
    }
    s
}

/// The factors in force at each of `steps` control steps, from estimates made at
/// `(step, factors)` (the first at step 0).
pub fn estimates_per_step(estimates: &[(usize, Vec<f64>)], steps: usize) -> Vec<Vec<f64>> {
    let mut per_step = Vec::with_capacity(steps);
    let mut current = 0;
    for step in 0..steps {
        while current + 1 < estimates.len() && estimates[current + 1].0 <= step {
            current += 1;
        }
        per_step.push(estimates.get(current).map(|e| e.1.clone()).unwrap_or_default());
    }
    per_step
}

/// `csv` (a header, then one row per step) with a column `estimate_NAME` per identified
/// parameter: the factor on the planner's belief in force at that step.
pub fn with_estimates(csv: String, names: &[&str], estimates: &[(usize, Vec<f64>)]) -> String {
    let mut lines = csv.lines();
    let Some(header) = lines.next() else { return csv };
    let mut s = header.to_string();
    names.iter().for_each(|n| s += &format!(",estimate_{n}"));
    s.push('\n');
    let rows: Vec<&str> = lines.collect();
    for (row, factors) in rows.iter().zip(estimates_per_step(estimates, rows.len())) {
        s += row;
        factors.iter().for_each(|f| s += &format!(",{f}"));
        s.push('\n');
    }
    s
}

/// Any task's realised episode: `step,action_0..,qpos_0..,qvel_0..,cost,progress`.
fn generic_trajectory_csv(episode: &Episode) -> String {
    let Some(first) = episode.steps.first() else { return String::new() };
    let mut s = String::from("step");
    for (name, n) in [("action", first.action.len()), ("qpos", first.qpos.len()), ("qvel", first.qvel.len())] {
        (0..n).for_each(|i| s += &format!(",{name}_{i}"));
    }
    s += ",cost,progress\n";
    for (t, r) in episode.steps.iter().enumerate() {
        let _ = write!(s, "{t}");
        r.action.iter().chain(&r.qpos).chain(&r.qvel).for_each(|v| s += &format!(",{v}"));
        let _ = writeln!(s, ",{},{}", r.cost, r.progress);
    }
    s
}
