//! What the planner is asked to do: a cost you write down, a start state and a control period.

use std::ops::Deref;

use crate::error::Result;
use crate::mujoco::{Data, Model};

/// A control task over some MuJoCo model.
///
/// The cost is the task: there is no learned objective anywhere. One function scores
/// both the imagined rollouts (the planner) and the realised steps (the episode).
pub trait Task {
    /// Physics steps per control step: an action is held this long (the chapter's FRAME_SKIP).
    fn frame_skip(&self) -> usize;

    /// Puts `data` into the episode's start state.
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()>;

    /// Cost of the state `data` is in after applying `action` for one control step.
    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64;

    /// A scalar that says how well the task is going, recorded every realised step
    /// (the cartpole's upright cos). Success means `progress >= success_threshold()`.
    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64;

    /// The `progress` value at and above which the task counts as achieved.
    fn success_threshold(&self) -> f64;
}

/// Holds `action`, clipped to each actuator's `ctrlrange`, for one control step of
/// `frame_skip` physics steps (the chapter's `step_model`).
pub fn step_model<M: Deref<Target = Model>>(data: &mut Data<M>, action: &[f64], frame_skip: usize) -> Result<()> {
    data.set_ctrl_clipped(action);
    data.step(frame_skip)
}
