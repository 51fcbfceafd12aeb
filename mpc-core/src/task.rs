//! What the planner is asked to do: a cost you write down, a start state and a control period.

use std::ops::Deref;

use crate::episode::StepRecord;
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

    /// Moves what the task itself moves (a mocap goal, say) to where it is for the
    /// control step that starts at `data.time()`. Called before every control step, in
    /// the planner's rollouts and in the world alike, so both see the same goal. The
    /// default moves nothing.
    fn before_step<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        let _ = data;
    }

    /// Whether an episode whose realised steps were `steps` did the task. The default:
    /// progress at or above the threshold for the whole settle window, the last quarter
    /// of the episode (the chapter's "upright frac 1.00").
    fn succeeded(&self, steps: &[StepRecord]) -> bool {
        let progress: Vec<f64> = steps.iter().map(|s| s.progress).collect();
        let threshold = self.success_threshold();
        !progress.is_empty() && crate::episode::Metrics::of(&[], &progress, threshold).upright_frac >= 1.0
    }
}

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
