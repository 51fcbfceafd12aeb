//! Double cartpole swing-up: the chapter's cart with a second pole on top of the first,
//! both hanging straight down, to be brought up and balanced (hydrax's double_cart_pole,
//! dm_control's two_poles). One motor on the cart has to swing two links it cannot touch,
//! and the upright balance is unstable in two directions at once.

use std::f64::consts::PI;
use std::ops::Deref;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::task::cost::{CostTable, Norm, Term};
use crate::task::task_trait::Task;

/// Physics steps per control step: 2 x 10 ms = 50 Hz control, as the chapter's.
pub const FRAME_SKIP: usize = 2;

/// `cos` of each pole's angle from upright at and above which it counts as up: the
/// chapter's threshold, for both poles at once.
pub const UPRIGHT_COS: f64 = crate::task::builtin::cartpole::UPRIGHT_COS;

/// The cost. Each pole's residual is the chord from where its end is to where it would
/// be upright (2 sin(theta / 2) for a 1 m pole, so its square is 2 (1 - cos theta)):
/// weight 0.5 makes each the chapter's `1 - cos`. Then the chapter's cart, speed and
/// effort terms and weights.
pub const COST: CostTable<6> = CostTable([
    Term { name: "lower pole end - upright", weight: 0.5, norm: Norm::Quadratic },
    Term { name: "upper pole end - upright", weight: 0.5, norm: Norm::Quadratic },
    Term { name: "cart position", weight: 0.1, norm: Norm::Quadratic },
    Term { name: "pole angular velocities", weight: 0.01, norm: Norm::Quadratic },
    Term { name: "cart velocity", weight: 0.005, norm: Norm::Quadratic },
    Term { name: "control", weight: 0.001, norm: Norm::Quadratic },
]);

/// The double cartpole on a model with a slide `slider` and hinges `hinge_1` (lower pole,
/// from upright) and `hinge_2` (upper pole, relative to the lower), driven by its first
/// actuator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DoubleCartpole {
    slider: usize,
    slider_dof: usize,
    hinge_1: usize,
    hinge_1_dof: usize,
    hinge_2: usize,
    hinge_2_dof: usize,
}

impl DoubleCartpole {
    /// Finds the joints by name; a missing one is an error that names it.
    pub fn new(model: &Model) -> Result<Self> {
        if model.nu() == 0 {
            return Err(Error::NoActuator);
        }
        Ok(DoubleCartpole {
            slider: model.joint_qpos_index("slider")?,
            slider_dof: model.joint_dof_index("slider")?,
            hinge_1: model.joint_qpos_index("hinge_1")?,
            hinge_1_dof: model.joint_dof_index("hinge_1")?,
            hinge_2: model.joint_qpos_index("hinge_2")?,
            hinge_2_dof: model.joint_dof_index("hinge_2")?,
        })
    }

    /// Each pole's angle from upright, absolute (the upper pole's is the sum of both
    /// hinges): 0 up, +-pi down, not wrapped.
    pub fn angles<M: Deref<Target = Model>>(&self, data: &Data<M>) -> [f64; 2] {
        let q = data.qpos();
        [q[self.hinge_1], q[self.hinge_1] + q[self.hinge_2]]
    }

    /// Each pole's cos from upright: +1 up, -1 hanging down.
    pub fn upright_cos<M: Deref<Target = Model>>(&self, data: &Data<M>) -> [f64; 2] {
        self.angles(data).map(f64::cos)
    }
}

impl Task for DoubleCartpole {
    fn frame_skip(&self) -> usize {
        FRAME_SKIP
    }

    /// Both poles hanging straight down at rest, the cart at the rail centre.
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        data.reset()?;
        data.qpos_mut()[self.slider] = 0.0;
        data.qpos_mut()[self.hinge_1] = PI;
        data.qpos_mut()[self.hinge_2] = 0.0;
        data.qvel_mut().fill(0.0);
        data.ctrl_mut().fill(0.0);
        data.forward()
    }

    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        let [lower, upper] = self.angles(data).map(|a| 2.0 * (a / 2.0).sin());
        let (x, qvel) = (data.qpos()[self.slider], data.qvel());
        let spin = [qvel[self.hinge_1_dof], qvel[self.hinge_1_dof] + qvel[self.hinge_2_dof]];
        COST.cost([&[lower], &[upper], &[x], &spin, &[qvel[self.slider_dof]], action])
    }

    /// The lower of the two poles' upright cos: both are up when this is.
    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        let [lower, upper] = self.upright_cos(data);
        lower.min(upper)
    }

    fn success_threshold(&self) -> f64 {
        UPRIGHT_COS
    }
}
