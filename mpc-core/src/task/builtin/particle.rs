//! A point mass tracking a goal that moves, among walls and an obstacle, with contacts:
//! MJPC's particle, with a goal the task itself moves (a mocap body) along the curve
//! `(0.25 sin t, 0.25 cos(t / pi))`. The planner knows where the goal will be, because
//! every rollout moves it exactly as the world does ([`Task::before_step`]).

use std::f64::consts::PI;
use std::ops::Deref;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::engine::readouts::Mocap;
use crate::error::{Error, Result};
use crate::task::cost::{CostTable, Norm, Term};
use crate::task::record::StepRecord;
use crate::task::task_trait::Task;

/// Physics steps per control step: 2 x 10 ms = 50 Hz control.
pub const FRAME_SKIP: usize = 2;

/// Where the particle starts, at rest: below the obstacle, with the goal beyond it.
pub const START: [f64; 2] = [0.0, -0.2];

/// Tracking counts from this time on (the first second is for getting there).
pub const SETTLE_S: f64 = 1.0;

/// Success: mean tracking error after [`SETTLE_S`] below this, m.
pub const MAX_MEAN_ERROR: f64 = 0.02;

/// The cost, MJPC's particle terms: position error 5, velocity 0.1, control 0.1.
pub const COST: CostTable<3> = CostTable([
    Term { name: "position - goal", weight: 50.0, norm: Norm::Quadratic },
    Term { name: "velocity", weight: 0.1, norm: Norm::Quadratic },
    Term { name: "control", weight: 0.1, norm: Norm::Quadratic },
]);

/// The goal's position at time `t`, s.
pub fn goal_at(t: f64) -> [f64; 2] {
    [0.25 * t.sin(), 0.25 * (t / PI).cos()]
}

/// The particle task on a model with slides `root_x`, `root_y`, two actuators and a mocap
/// body `goal`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particle {
    x: usize,
    y: usize,
    x_dof: usize,
    y_dof: usize,
    goal: Mocap,
    control_dt: f64,
}

impl Particle {
    /// Finds the joints and the goal by name; a missing one is an error that names it.
    pub fn new(model: &Model) -> Result<Self> {
        if model.nu() < 2 {
            return Err(Error::Task(format!("the particle needs two actuators (x, y), the model has {}", model.nu())));
        }
        Ok(Particle {
            x: model.joint_qpos_index("root_x")?,
            y: model.joint_qpos_index("root_y")?,
            x_dof: model.joint_dof_index("root_x")?,
            y_dof: model.joint_dof_index("root_y")?,
            goal: model.mocap("goal")?,
            control_dt: model.timestep() * FRAME_SKIP as f64,
        })
    }

    /// The particle's position in the plane.
    pub fn position<M: Deref<Target = Model>>(&self, data: &Data<M>) -> [f64; 2] {
        [data.qpos()[self.x], data.qpos()[self.y]]
    }

    /// Distance from the particle to the goal as the mocap body stands now, m.
    pub fn tracking_error<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        let ([px, py], [gx, gy, _]) = (self.position(data), data.mocap_pos(self.goal));
        (px - gx).hypot(py - gy)
    }
}

impl Task for Particle {
    fn frame_skip(&self) -> usize {
        FRAME_SKIP
    }

    /// At rest at [`START`], the goal where it is at time 0.
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        data.reset()?;
        data.qpos_mut()[self.x] = START[0];
        data.qpos_mut()[self.y] = START[1];
        data.qvel_mut().fill(0.0);
        data.ctrl_mut().fill(0.0);
        let [gx, gy] = goal_at(0.0);
        data.set_mocap_pos(self.goal, [gx, gy, 0.0]);
        data.forward()
    }

    /// Puts the goal where it will be when this control step ends, which is when the
    /// step's cost is read.
    fn before_step<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        let [gx, gy] = goal_at(data.time() + self.control_dt);
        data.set_mocap_pos(self.goal, [gx, gy, 0.0]);
    }

    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        let ([px, py], [gx, gy, _]) = (self.position(data), data.mocap_pos(self.goal));
        let velocity = [data.qvel()[self.x_dof], data.qvel()[self.y_dof]];
        COST.cost([&[px - gx, py - gy], &velocity, action])
    }

    /// Minus the tracking error, m: higher is better, 0 is on the goal.
    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        -self.tracking_error(data)
    }

    fn success_threshold(&self) -> f64 {
        -MAX_MEAN_ERROR
    }

    /// Mean tracking error over the control steps after [`SETTLE_S`] below [`MAX_MEAN_ERROR`].
    fn succeeded(&self, steps: &[StepRecord]) -> bool {
        let skip = (SETTLE_S / self.control_dt).round() as usize;
        let tracked = steps.get(skip..).unwrap_or(&[]);
        !tracked.is_empty()
            && -tracked.iter().map(|s| s.progress).sum::<f64>() / (tracked.len() as f64) < MAX_MEAN_ERROR
    }
}
