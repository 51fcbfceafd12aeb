//! Planar walker: a torso on two legs of thigh, leg and foot, in the x-z plane, with
//! contacts against the floor (dm_control's, MJPC's and hydrax's walker). Six motors
//! have to keep 28.5 kg up on two feet and carry it forward at a commanded speed: the
//! first task here where contacts decide everything and a rollout costs several times
//! the cartpole's.

use std::ops::Deref;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::task::cost::{CostTable, Norm, Term};
use crate::task::record::StepRecord;
use crate::task::task_trait::Task;

/// Physics steps per control step: 4 x 5 ms = 50 Hz control.
pub const FRAME_SKIP: usize = 4;

/// The torso height the cost asks for at least, m (dm_control's stand height).
pub const STAND_HEIGHT: f64 = 1.2;

/// Success: the torso's centre never drops below this, m.
pub const FALL_HEIGHT: f64 = 0.8;

/// The commanded forward speed, m/s.
pub const SPEED: f64 = 1.0;

/// Success: the mean forward speed over the last [`SPEED_WINDOW_S`] within this fraction
/// of [`SPEED`].
pub const SPEED_TOLERANCE: f64 = 0.2;

/// The window the speed is measured over, at the end of the episode, s.
pub const SPEED_WINDOW_S: f64 = 5.0;

/// The cost, the peers' walker terms: torso height (only below [`STAND_HEIGHT`]),
/// torso upright 3, forward speed toward [`SPEED`] 1, control 0.1. The height weight is
/// 30, not the peers' 10: at 10 the torso dipped under the fall line in passing on two
/// of ten seeds (predictive sampling, to 0.755 m and 0.774 m; docs/experiments.md).
pub const COST: CostTable<4> = CostTable([
    Term { name: "torso height below 1.2 m", weight: 30.0, norm: Norm::Quadratic },
    Term { name: "1 - torso upright cos", weight: 3.0, norm: Norm::Quadratic },
    Term { name: "forward speed - 1 m/s", weight: 1.0, norm: Norm::Quadratic },
    Term { name: "control", weight: 0.1, norm: Norm::Quadratic },
]);

/// The walker on a model with a body `torso` on slides `rootz`, `rootx` and hinge
/// `rooty`, and six actuators.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Walker {
    torso: usize,
    rootx_dof: usize,
    control_dt: f64,
}

impl Walker {
    /// Finds the torso and its root joints by name; a missing one is an error that names it.
    pub fn new(model: &Model) -> Result<Self> {
        if model.nu() < 6 {
            return Err(Error::Task(format!("the walker needs six actuators, the model has {}", model.nu())));
        }
        for joint in ["rootz", "rooty"] {
            model.joint_qpos_index(joint)?;
        }
        Ok(Walker {
            torso: model.body_index("torso")?,
            rootx_dof: model.joint_dof_index("rootx")?,
            control_dt: model.timestep() * FRAME_SKIP as f64,
        })
    }

    /// Height of the torso's centre above the floor, m.
    pub fn torso_height<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        data.body_xpos(self.torso)[2]
    }

    /// The z component of the torso's long axis: 1 upright, 0 lying down.
    pub fn torso_upright<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        let [_, qx, qy, _] = data.body_xquat(self.torso);
        1.0 - 2.0 * (qx * qx + qy * qy)
    }

    /// The torso's forward (x) speed, m/s.
    pub fn forward_speed<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        data.qvel()[self.rootx_dof]
    }

    /// Control steps in [`SPEED_WINDOW_S`].
    fn window(&self) -> usize {
        ((SPEED_WINDOW_S / self.control_dt).round() as usize).max(1)
    }

    /// The mean forward speed over the last [`SPEED_WINDOW_S`] of `steps` (all of them
    /// when there are fewer), m/s.
    pub fn final_speed(&self, steps: &[StepRecord]) -> f64 {
        let last = &steps[steps.len().saturating_sub(self.window())..];
        last.iter().map(|s| s.qvel[self.rootx_dof]).sum::<f64>() / last.len().max(1) as f64
    }
}

impl Task for Walker {
    fn frame_skip(&self) -> usize {
        FRAME_SKIP
    }

    /// Standing straight at rest, feet on the floor (the model's own pose).
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        data.reset()?;
        data.forward()
    }

    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        let height = (self.torso_height(data) - STAND_HEIGHT).min(0.0);
        let upright = 1.0 - self.torso_upright(data);
        let speed = self.forward_speed(data) - SPEED;
        COST.cost([&[height], &[upright], &[speed], action])
    }

    /// The torso's height, m: above [`FALL_HEIGHT`] it has not fallen.
    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        self.torso_height(data)
    }

    fn success_threshold(&self) -> f64 {
        FALL_HEIGHT
    }

    /// Never below [`FALL_HEIGHT`], and the mean forward speed over the last
    /// [`SPEED_WINDOW_S`] within [`SPEED_TOLERANCE`] of [`SPEED`]; an episode shorter
    /// than that window has not shown it walks.
    fn succeeded(&self, steps: &[StepRecord]) -> bool {
        steps.len() >= self.window()
            && steps.iter().all(|s| s.progress >= FALL_HEIGHT)
            && (self.final_speed(steps) - SPEED).abs() <= SPEED_TOLERANCE * SPEED
    }
}
