//! One control step, as rollouts and the world both take it: what the task moves, then
//! the action held for the task's frame skip, clipped to the actuators' ranges.

use std::ops::Deref;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::Result;
use crate::task::task_trait::Task;

/// One control step of `task` on `data`: [`Task::before_step`], then [`step_model`] for
/// the task's frame skip. Rollouts and the world both advance through this.
pub fn step_task<M: Deref<Target = Model>, T: Task>(data: &mut Data<M>, task: &T, action: &[f64]) -> Result<()> {
    task.before_step(data);
    step_model(data, action, task.frame_skip())
}

/// Holds `action`, clipped to each actuator's `ctrlrange`, for one control step of
/// `frame_skip` physics steps (the chapter's `step_model`).
pub fn step_model<M: Deref<Target = Model>>(data: &mut Data<M>, action: &[f64], frame_skip: usize) -> Result<()> {
    data.set_ctrl_clipped(action);
    data.step(frame_skip)
}

/// `action` clipped to each actuator's `(low, high)` range: what a plan's row becomes
/// when it is applied.
pub fn clipped(action: ndarray::ArrayView1<f64>, ranges: &[(f64, f64)]) -> Vec<f64> {
    action.iter().zip(ranges).map(|(a, &(lo, hi))| a.clamp(lo, hi)).collect()
}
