//! Acrobot swing-up: two links hanging straight down, a motor at the elbow only, and
//! the tip to be brought up to its highest point and held there (dm_control's and
//! MJPC's acrobot). The shoulder cannot push: the planner has to pump energy in through
//! the elbow over many swings, which a 0.5 s look-ahead cannot see; it plans 2 s ahead.

use std::f64::consts::PI;
use std::ops::Deref;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::task::cost::{CostTable, Norm, Term};
use crate::task::task_trait::Task;

/// Physics steps per control step: 4 x 10 ms = 25 Hz control.
pub const FRAME_SKIP: usize = 4;

/// Each link's length, m (models/acrobot.xml).
pub const LINK: f64 = 1.0;

/// Success, as dm_control measures it: the tip within this distance of its highest point, m.
pub const TIP_TOLERANCE: f64 = 0.2;

/// The cost: the tip's distance to its highest point; the energy short of standing
/// still at the top, in metres of lift (energy / (m g)), which is what makes a planner
/// pump through the elbow instead of folding the lower link up over a hanging upper one
/// (the tip distance alone has that local minimum); the joints' speeds; the control.
pub const COST: CostTable<4> = CostTable([
    Term { name: "tip - top", weight: 1.0, norm: Norm::Quadratic },
    Term { name: "energy - energy at the top", weight: 1.0, norm: Norm::Quadratic },
    Term { name: "joint velocity", weight: 0.001, norm: Norm::Quadratic },
    Term { name: "control", weight: 0.01, norm: Norm::Quadratic },
]);

/// The acrobot on a model with hinges `shoulder` and `elbow` and one actuator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Acrobot {
    /// Total energy standing still at the top, J.
    top_energy: f64,
    /// One link's weight m g, N (the potential from hanging to the top is 4 m g L):
    /// energy / weight is metres of lift.
    weight: f64,
    shoulder: usize,
    elbow: usize,
    shoulder_dof: usize,
    elbow_dof: usize,
}

impl Acrobot {
    /// Finds the joints by name; a missing one is an error that names it.
    pub fn new(model: &Model) -> Result<Self> {
        if model.nu() == 0 {
            return Err(Error::NoActuator);
        }
        let (shoulder, elbow) = (model.joint_qpos_index("shoulder")?, model.joint_qpos_index("elbow")?);
        let mut data = Data::new(model)?;
        data.qpos_mut()[shoulder] = 0.0;
        data.qpos_mut()[elbow] = 0.0;
        data.forward()?;
        let [potential, kinetic] = data.energy();
        // From hanging to the top the links' centres rise by 1 and 3 link lengths: 4 m g L.
        data.qpos_mut()[shoulder] = PI;
        data.forward()?;
        let lift = (potential - data.energy()[0]) / (4.0 * LINK);
        if lift.is_nan() || lift <= 0.0 {
            return Err(Error::Task("the acrobot's model computes no energy: add <flag energy=\"enable\"/>".into()));
        }
        Ok(Acrobot {
            top_energy: potential + kinetic,
            weight: lift,
            shoulder,
            elbow,
            shoulder_dof: model.joint_dof_index("shoulder")?,
            elbow_dof: model.joint_dof_index("elbow")?,
        })
    }

    /// The tip's position (x, z) relative to the shoulder, from the joint angles: the
    /// highest point is (0, 2).
    pub fn tip<M: Deref<Target = Model>>(&self, data: &Data<M>) -> [f64; 2] {
        let (q1, q2) = (data.qpos()[self.shoulder], data.qpos()[self.elbow]);
        [LINK * (q1.sin() + (q1 + q2).sin()), LINK * (q1.cos() + (q1 + q2).cos())]
    }

    /// The tip's distance to its highest point, m.
    pub fn tip_error<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        let [x, z] = self.tip(data);
        x.hypot(2.0 * LINK - z)
    }

    /// The energy short of standing still at the top, in metres of lift (energy / m g).
    pub fn energy_short<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        let [potential, kinetic] = data.energy();
        (potential + kinetic - self.top_energy) / self.weight
    }
}

impl Task for Acrobot {
    fn frame_skip(&self) -> usize {
        FRAME_SKIP
    }

    /// Both links hanging straight down, at rest.
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        data.reset()?;
        data.qpos_mut()[self.shoulder] = PI;
        data.qpos_mut()[self.elbow] = 0.0;
        data.qvel_mut().fill(0.0);
        data.ctrl_mut().fill(0.0);
        data.forward()
    }

    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        let [x, z] = self.tip(data);
        let short = self.energy_short(data);
        let velocity = [data.qvel()[self.shoulder_dof], data.qvel()[self.elbow_dof]];
        COST.cost([&[x, 2.0 * LINK - z], &[short], &velocity, action])
    }

    /// Minus the tip's distance to its highest point, m.
    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        -self.tip_error(data)
    }

    fn success_threshold(&self) -> f64 {
        -TIP_TOLERANCE
    }
}
