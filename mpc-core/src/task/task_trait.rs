//! What the planner is asked to do: a cost you write down, a start state and a control
//! period. Implement [`Task`] to write your own; the built-in ones are in `builtin/`.

use std::ops::Deref;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::Result;
use crate::task::cost::{Residuals, ResidualsRead};
use crate::task::record::{Metrics, StepRecord};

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

    /// The cost of [`Task::state_cost`] written as residuals, where the task can say so:
    /// fills `out` (its values and terms, cleared first) so that [`Residuals::cost`] is
    /// the state cost, and returns `true`. The gradient step then fits the cost by
    /// Gauss-Newton, differencing the residuals (about twice per state dimension)
    /// instead of the cost itself (about once per pair of dimensions: 1,225 evaluations
    /// a step on the Go1). The default returns `false`: the cost is a number only.
    fn residuals<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], out: &mut Residuals) -> bool {
        let _ = (data, action, out);
        false
    }

    /// What [`Task::residuals`] read of the state. A task that reads less than
    /// [`ResidualsRead::Everything`] (the default, always right) lets the gradient step
    /// skip the velocity columns of the residuals' Jacobian, which are then exactly zero,
    /// and, for poses only, recompute just the poses (`mj_kinematics`) for the others:
    /// the same fit, bit for bit, for a fraction of the forwards. Saying less than the
    /// residuals read gives a wrong fit.
    fn residuals_read(&self) -> ResidualsRead {
        ResidualsRead::Everything
    }

    /// [`Task::state_cost`] as a plan made at `plan_time` (the time of the state its
    /// rollouts start from) scores a rollout's state. A task that tells the planner only
    /// what is so when it plans (a task file's goal with `preview = false`, which moves
    /// on without notice) scores against that; the default is the state cost itself.
    fn planned_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], plan_time: f64) -> f64 {
        let _ = plan_time;
        self.state_cost(data, action)
    }

    /// [`Task::residuals`] as a plan made at `plan_time` sees them ([`Task::planned_cost`]).
    fn planned_residuals<M: Deref<Target = Model>>(
        &self,
        data: &Data<M>,
        action: &[f64],
        plan_time: f64,
        out: &mut Residuals,
    ) -> bool {
        let _ = plan_time;
        self.residuals(data, action, out)
    }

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

    /// What happens to the world and never to the planner's model (a push, say): called
    /// before every control step of the world only, never in a rollout. The default
    /// does nothing.
    fn disturb<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        let _ = data;
    }

    /// Whether an episode whose realised steps were `steps` did the task. The default:
    /// progress at or above the threshold for the whole settle window, the last quarter
    /// of the episode (the chapter's "upright frac 1.00").
    fn succeeded(&self, steps: &[StepRecord]) -> bool {
        let progress: Vec<f64> = steps.iter().map(|s| s.progress).collect();
        let threshold = self.success_threshold();
        !progress.is_empty() && Metrics::of(&[], &progress, threshold).upright_frac >= 1.0
    }
}
