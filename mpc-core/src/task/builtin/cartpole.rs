//! The chapter's task: swing a cartpole up from hanging straight down, and hold it.

use std::f64::consts::PI;
use std::ops::Deref;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::task::task_trait::Task;

// region: model
/// Physics steps per control step: 2 x 10 ms = 50 Hz control.
pub const FRAME_SKIP: usize = 2;

/// `cos` of the angle from upright at and above which the pole counts as up (~25.8 deg).
pub const UPRIGHT_COS: f64 = 0.9;

/// Wraps an angle to (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI); // [0, 2 pi)
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

/// Cartpole swing-up on a model with a slide joint `slider` (the cart) and a hinge
/// `hinge` (the pole, 0 = upright, pi = hanging down), driven by its first actuator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cartpole {
    /// Cart position index in qpos.
    pub slider: usize,
    /// Cart velocity index in qvel.
    pub slider_dof: usize,
    /// Pole angle index in qpos.
    pub hinge: usize,
    /// Pole angular velocity index in qvel.
    pub hinge_dof: usize,
}

impl Cartpole {
    /// Finds the joints by name; a missing one is an error that names it.
    pub fn new(model: &Model) -> Result<Self> {
        if model.nu() == 0 {
            return Err(Error::NoActuator);
        }
        Ok(Cartpole {
            slider: model.joint_qpos_index("slider")?,
            slider_dof: model.joint_dof_index("slider")?,
            hinge: model.joint_qpos_index("hinge")?,
            hinge_dof: model.joint_dof_index("hinge")?,
        })
    }

    /// The pole's angle from upright, wrapped: 0 up, +-pi down.
    pub fn theta<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        wrap_angle(data.qpos()[self.hinge])
    }

    /// The cart's offset from the rail centre, m.
    pub fn x<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        data.qpos()[self.slider]
    }

    /// cos(angle from upright): +1 exactly up, -1 hanging down. The honest "is it up?" readout.
    pub fn upright_cos<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        self.theta(data).cos()
    }
}

impl Task for Cartpole {
    fn frame_skip(&self) -> usize {
        FRAME_SKIP
    }

    /// Hanging straight down at rest, cart at the rail centre.
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        data.reset()?;
        data.qpos_mut()[self.slider] = 0.0;
        data.qpos_mut()[self.hinge] = PI;
        data.qvel_mut().fill(0.0);
        data.ctrl_mut().fill(0.0);
        data.forward()
    }

    /// Swing-up wants the pole upright, the cart near centre and the motion settled, so
    /// it does not whirl straight through the top. The chapter's terms and weights.
    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        let (qpos, qvel) = (data.qpos(), data.qvel());
        let theta = wrap_angle(qpos[self.hinge]);
        let x = qpos[self.slider];
        let effort: f64 = action.iter().map(|a| a * a).sum();
        (1.0 - theta.cos())                          // 0 upright, 2 hanging down (the dominant term)
            + 0.1 * x * x                            // keep the cart near centre
            + 0.01 * qvel[self.hinge_dof].powi(2)    // settle the pole (don't spin through the top)
            + 0.005 * qvel[self.slider_dof].powi(2)  // settle the cart
            + 0.001 * effort // mild effort penalty
    }

    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        self.upright_cos(data)
    }

    fn success_threshold(&self) -> f64 {
        UPRIGHT_COS
    }
}
// endregion: model

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_lands_in_half_open_interval() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert_eq!(wrap_angle(0.0), 0.0);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-5.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        for k in -50..50 {
            let w = wrap_angle(0.37 * k as f64);
            assert!(w > -PI && w <= PI, "{w}");
        }
    }
}
