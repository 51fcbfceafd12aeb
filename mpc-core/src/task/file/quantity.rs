//! A quantity read from the engine, resolved once from the names in the model: a sensor,
//! a body's, site's or joint's pose or motion, the control, a goal the task moves, a
//! gait's foot heights, or a constant. Reading one is a few array lookups, cheap enough
//! for every rollout step.
//!
//! What state it describes: after a control step MuJoCo has computed positions, sensors
//! and velocities at the start of the step's last `mj_step` (before its final
//! integration), while `qpos` and `qvel` hold the state after it. A body or sensor
//! quantity is therefore one physics step behind a joint quantity, in rollouts and in
//! the world alike: both are read from the same kind of data after the same call.

use std::ops::Deref;

use crate::engine::{Data, Model, Sensor};
use crate::task::cost::ResidualsRead;
use crate::task::file::gait::Gait;

/// What a body, site or joint quantity reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reading {
    /// A body's origin in the world (`xpos`), 3.
    BodyPosition(usize),
    /// Column `k` of a body's orientation: its x (0), y (1) or z (2) axis in the world, 3.
    BodyAxis(usize, usize),
    /// The centre of mass of a body's subtree (`subtree_com`), 3.
    SubtreeCom(usize),
    /// A body's linear velocity at its centre of mass, world axes, 3.
    BodyLinvel(usize),
    /// A body's angular velocity, world axes, 3.
    BodyAngvel(usize),
    /// The mass-weighted mean linear velocity of a body's subtree, 3.
    SubtreeLinvel(usize),
    /// A site's position in the world, 3.
    SitePosition(usize),
    /// Column `k` of a site's orientation, 3.
    SiteAxis(usize, usize),
    /// `qpos[adr..adr + len]`.
    JointPosition {
        /// First index in `qpos`.
        adr: usize,
        /// Coordinates.
        len: usize,
    },
    /// `qvel[adr..adr + len]`.
    JointVelocity {
        /// First index in `qvel`.
        adr: usize,
        /// Degrees of freedom.
        len: usize,
    },
    /// A sensor's values.
    Sensor(Sensor),
    /// The action applied this step, nu.
    Control,
    /// Goal `g`'s position at the data's time, 3.
    GoalPosition(usize),
    /// Goal `g`'s heading as a unit vector `(cos, sin, 0)`, 3.
    GoalHeading(usize),
    /// A gait's target height for each of its feet at the data's time
    /// ([`Quantity::gait`]), one a foot.
    GaitHeight,
    /// Fixed numbers.
    Constant,
}

/// A resolved quantity: what it reads, which of its components it keeps, and the
/// numbers of a constant.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// What it reads.
    pub reading: Reading,
    /// The components kept, in order; all of them when empty.
    pub index: Vec<usize>,
    /// A constant's values (empty otherwise).
    pub constant: Vec<f64>,
    /// Length of the full reading, before `index`.
    pub full_len: usize,
    /// Bodies of the subtree and their masses (for [`Reading::SubtreeLinvel`]).
    pub subtree: Vec<(usize, f64)>,
    /// The gait a [`Reading::GaitHeight`] reads.
    pub gait: Option<Gait>,
}

/// A goal the task moves: piecewise constant over time.
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    /// Its name in the file.
    pub name: String,
    /// `(from time, position, heading in radians)`, in time order.
    pub waypoints: Vec<(f64, [f64; 3], f64)>,
    /// The mocap body it moves, where the model has one for it.
    pub mocap: Option<crate::engine::Mocap>,
    /// Whether the planner's rollouts see where the goal will be (`true`, the file's
    /// default: a rollout that runs past a waypoint's `at` is scored against that
    /// waypoint), or only where it is when the plan is made (`preview = false`: as a
    /// goal a robot is told when it moves on, MJPC's mocap goals).
    pub preview: bool,
}

impl Goal {
    /// Position and heading as a rollout at time `t` of a plan made at `plan_time`
    /// sees them: at `t`, or at `plan_time` for a goal without preview.
    pub fn seen(&self, t: f64, plan_time: Option<f64>) -> ([f64; 3], f64) {
        match plan_time {
            Some(plan_time) if !self.preview => self.at(plan_time),
            _ => self.at(t),
        }
    }

    /// Position and heading at time `t` (the first waypoint's before it starts).
    pub fn at(&self, t: f64) -> ([f64; 3], f64) {
        let mut current = &self.waypoints[0];
        for w in &self.waypoints {
            if w.0 <= t {
                current = w;
            }
        }
        (current.1, current.2)
    }
}

impl Reading {
    /// What of the state it reads: poses, other positions, or anything.
    pub fn reads(&self) -> ResidualsRead {
        match self {
            Reading::BodyPosition(_)
            | Reading::BodyAxis(..)
            | Reading::SitePosition(_)
            | Reading::SiteAxis(..)
            | Reading::JointPosition { .. }
            | Reading::Control
            | Reading::GoalPosition(_)
            | Reading::GoalHeading(_)
            | Reading::GaitHeight
            | Reading::Constant => ResidualsRead::Poses,
            Reading::SubtreeCom(_) => ResidualsRead::Positions,
            Reading::BodyLinvel(_)
            | Reading::BodyAngvel(_)
            | Reading::SubtreeLinvel(_)
            | Reading::JointVelocity { .. } => ResidualsRead::Velocities,
            Reading::Sensor(_) => ResidualsRead::Everything,
        }
    }
}

impl Quantity {
    /// A constant.
    pub fn constant(values: Vec<f64>) -> Quantity {
        let full_len = values.len();
        Quantity {
            reading: Reading::Constant,
            index: Vec::new(),
            constant: values,
            full_len,
            subtree: Vec::new(),
            gait: None,
        }
    }

    /// How many numbers it yields.
    pub fn len(&self) -> usize {
        if self.index.is_empty() {
            self.full_len
        } else {
            self.index.len()
        }
    }

    /// Whether component `k` of a gait's heights asks anything at time `t`: its foot
    /// swings. Always true for any other quantity.
    pub fn asks_at(&self, t: f64, k: usize) -> bool {
        match &self.gait {
            None => true,
            Some(gait) => gait.swings(t, self.index.get(k).copied().unwrap_or(k)),
        }
    }

    /// Whether it yields no number at all.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Appends its values, read from `data` (and `action`, `goals`), to `out`.
    pub fn read<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], goals: &[Goal], out: &mut Vec<f64>) {
        self.read_planned(data, action, goals, None, out)
    }

    /// [`Quantity::read`] as a rollout of a plan made at `plan_time` reads it (the
    /// world's own reading where `plan_time` is `None`): a goal without preview is
    /// where it was when the plan was made ([`Goal::seen`]).
    pub fn read_planned<M: Deref<Target = Model>>(
        &self,
        data: &Data<M>,
        action: &[f64],
        goals: &[Goal],
        plan_time: Option<f64>,
        out: &mut Vec<f64>,
    ) {
        if let Some(gait) = &self.gait {
            let t = data.time();
            match self.index.is_empty() {
                true => out.extend((0..gait.phases.len()).map(|foot| gait.height(t, foot))),
                false => out.extend(self.index.iter().map(|&foot| gait.height(t, foot))),
            }
            return;
        }
        let mut full = [0.0; 3];
        let values: &[f64] = match self.reading {
            Reading::BodyPosition(b) => {
                full = data.body_xpos(b);
                &full
            }
            Reading::BodyAxis(b, k) => {
                let m = data.body_xmat(b);
                full = [m[k], m[3 + k], m[6 + k]];
                &full
            }
            Reading::SubtreeCom(b) => {
                full = data.subtree_com(b);
                &full
            }
            Reading::BodyLinvel(b) => {
                let v = data.body_velocity(b);
                full = [v[3], v[4], v[5]];
                &full
            }
            Reading::BodyAngvel(b) => {
                let v = data.body_velocity(b);
                full = [v[0], v[1], v[2]];
                &full
            }
            Reading::SubtreeLinvel(_) => {
                let mut total = 0.0;
                for &(body, mass) in &self.subtree {
                    let v = data.body_velocity(body);
                    (0..3).for_each(|k| full[k] += mass * v[3 + k]);
                    total += mass;
                }
                if total > 0.0 {
                    full.iter_mut().for_each(|x| *x /= total);
                }
                &full
            }
            Reading::SitePosition(s) => {
                full = data.site_xpos(s).expect("a site id resolved on this model");
                &full
            }
            Reading::SiteAxis(s, k) => {
                let m = data.site_xmat(s);
                full = [m[k], m[3 + k], m[6 + k]];
                &full
            }
            Reading::JointPosition { adr, len } => &data.qpos()[adr..adr + len],
            Reading::JointVelocity { adr, len } => &data.qvel()[adr..adr + len],
            Reading::Sensor(sensor) => data.sensor_data(sensor),
            Reading::Control => action,
            Reading::GoalPosition(g) => {
                full = goals[g].seen(data.time(), plan_time).0;
                &full
            }
            Reading::GoalHeading(g) => {
                let heading = goals[g].seen(data.time(), plan_time).1;
                full = [heading.cos(), heading.sin(), 0.0];
                &full
            }
            Reading::Constant => &self.constant,
            Reading::GaitHeight => unreachable!("a gait's heights are read above, from its gait"),
        };
        if self.index.is_empty() {
            out.extend_from_slice(values);
        } else {
            out.extend(self.index.iter().map(|&i| values[i]));
        }
    }
}
