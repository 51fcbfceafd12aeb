//! The tasks: one file each, every one a [`Task`] over its own MJCF in `models/`. To
//! write your own, copy the file closest to it: a model with named joints, a start
//! state, a cost (most use a [`crate::cost::CostTable`]) and a progress readout with a
//! threshold that says when it is done.
//!
//! [`TaskName`] names the built-in ones and their defaults (steps, look-ahead, ...);
//! [`BuiltinTask`] is any of them behind one type, for code that picks one at run time.

pub mod acrobot;
pub mod cartpole;
pub mod double_cartpole;
pub mod particle;
pub mod walker;

use std::fmt;
use std::ops::Deref;
use std::str::FromStr;

pub use acrobot::Acrobot;
pub use cartpole::Cartpole;
pub use double_cartpole::DoubleCartpole;
pub use particle::Particle;
pub use walker::Walker;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::task::cost::{Residuals, ResidualsRead};
use crate::task::record::StepRecord;
use crate::task::task_trait::Task;

/// A built-in task.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TaskName {
    /// The chapter's cartpole swing-up (the default everywhere).
    #[default]
    Cartpole,
    /// Acrobot swing-up: two links, a motor at the elbow only.
    Acrobot,
    /// Double cartpole swing-up: two poles in series on the chapter's cart.
    DoubleCartpole,
    /// A point mass tracking a moving goal among walls and an obstacle, contacts on.
    Particle,
    /// A planar walker on two legs, walking at a commanded speed, contacts on.
    Walker,
}

impl TaskName {
    /// Every built-in task, in the order `mpc tasks` lists them.
    pub const ALL: [TaskName; 5] =
        [TaskName::Cartpole, TaskName::Acrobot, TaskName::DoubleCartpole, TaskName::Particle, TaskName::Walker];

    /// The lower-case name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            TaskName::Cartpole => "cartpole",
            TaskName::Acrobot => "acrobot",
            TaskName::DoubleCartpole => "double-cartpole",
            TaskName::Particle => "particle",
            TaskName::Walker => "walker",
        }
    }

    /// Its model's file name: in `mpc-core/models/` of this crate, and in the
    /// workspace's `assets/` (which links there).
    pub fn asset(self) -> &'static str {
        match self {
            TaskName::Cartpole => "cartpole.xml",
            TaskName::Acrobot => "acrobot.xml",
            TaskName::DoubleCartpole => "double_cartpole.xml",
            TaskName::Particle => "particle.xml",
            TaskName::Walker => "walker.xml",
        }
    }

    /// Its model's MJCF text, carried inside the crate (built in, so no file is needed).
    pub fn mjcf(self) -> &'static str {
        match self {
            TaskName::Cartpole => include_str!("../../../models/cartpole.xml"),
            TaskName::Acrobot => include_str!("../../../models/acrobot.xml"),
            TaskName::DoubleCartpole => include_str!("../../../models/double_cartpole.xml"),
            TaskName::Particle => include_str!("../../../models/particle.xml"),
            TaskName::Walker => include_str!("../../../models/walker.xml"),
        }
    }

    /// Its built-in model, compiled from [`TaskName::mjcf`] without touching the file
    /// system: `TaskName::Cartpole.model()` is the chapter's world wherever it runs.
    pub fn model(self) -> Result<Model> {
        Model::from_xml_str(self.asset(), self.mjcf())
    }

    /// One line on what it asks and when it counts as done.
    pub fn summary(self) -> &'static str {
        match self {
            TaskName::Cartpole => {
                "swing the pole up from hanging down and hold it (cos >= 0.9 over the last quarter); the chapter's"
            }
            TaskName::Acrobot => {
                "swing two links up with an elbow motor only; the tip within 0.2 m of its highest point over the last quarter"
            }
            TaskName::DoubleCartpole => {
                "swing two poles in series up from hanging down and hold both (each cos >= 0.9 over the last quarter)"
            }
            TaskName::Particle => {
                "track a goal moving on (0.25 sin t, 0.25 cos(t/pi)) past an obstacle; mean error < 0.02 m after 1 s"
            }
            TaskName::Walker => {
                "walk at 1 m/s on two legs; the torso never below 0.8 m, mean speed over the last 5 s within 20%"
            }
        }
    }

    /// What its progress readout ([`Task::progress`]) measures, for axis labels.
    pub fn progress_name(self) -> &'static str {
        match self {
            TaskName::Cartpole => "upright cos",
            TaskName::Acrobot => "minus the distance from the tip to the top, m",
            TaskName::DoubleCartpole => "min of the two poles' upright cos",
            TaskName::Particle => "minus the distance to the goal, m",
            TaskName::Walker => "torso height, m",
        }
    }

    /// The task over `model`, its joints and bodies found by name.
    pub fn build(self, model: &Model) -> Result<BuiltinTask> {
        Ok(match self {
            TaskName::Cartpole => BuiltinTask::Cartpole(Cartpole::new(model)?),
            TaskName::Acrobot => BuiltinTask::Acrobot(Acrobot::new(model)?),
            TaskName::DoubleCartpole => BuiltinTask::DoubleCartpole(DoubleCartpole::new(model)?),
            TaskName::Particle => BuiltinTask::Particle(Particle::new(model)?),
            TaskName::Walker => BuiltinTask::Walker(Walker::new(model)?),
        })
    }
}

impl fmt::Display for TaskName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for TaskName {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        TaskName::ALL.into_iter().find(|t| t.name() == s).ok_or_else(|| {
            let names: Vec<_> = TaskName::ALL.iter().map(|t| t.name()).collect();
            Error::InvalidConfig(format!("unknown task `{s}` (expected one of {})", names.join(", ")))
        })
    }
}

/// Any built-in task behind one type; it is a [`Task`] that forwards to the one inside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BuiltinTask {
    /// The chapter's cartpole.
    Cartpole(Cartpole),
    /// The acrobot.
    Acrobot(Acrobot),
    /// The double cartpole.
    DoubleCartpole(DoubleCartpole),
    /// The particle.
    Particle(Particle),
    /// The walker.
    Walker(Walker),
}

impl BuiltinTask {
    /// Which task this is.
    pub fn name(&self) -> TaskName {
        match self {
            BuiltinTask::Cartpole(_) => TaskName::Cartpole,
            BuiltinTask::Acrobot(_) => TaskName::Acrobot,
            BuiltinTask::DoubleCartpole(_) => TaskName::DoubleCartpole,
            BuiltinTask::Particle(_) => TaskName::Particle,
            BuiltinTask::Walker(_) => TaskName::Walker,
        }
    }
}

/// Forwards a call to the task inside.
macro_rules! forward {
    ($self:ident, $task:ident => $call:expr) => {
        match $self {
            BuiltinTask::Cartpole($task) => $call,
            BuiltinTask::Acrobot($task) => $call,
            BuiltinTask::DoubleCartpole($task) => $call,
            BuiltinTask::Particle($task) => $call,
            BuiltinTask::Walker($task) => $call,
        }
    };
}

impl Task for BuiltinTask {
    fn frame_skip(&self) -> usize {
        forward!(self, t => t.frame_skip())
    }
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        forward!(self, t => t.reset(data))
    }
    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        forward!(self, t => t.state_cost(data, action))
    }
    fn residuals<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], out: &mut Residuals) -> bool {
        forward!(self, t => t.residuals(data, action, out))
    }
    fn residuals_read(&self) -> ResidualsRead {
        forward!(self, t => t.residuals_read())
    }
    fn planned_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], plan_time: f64) -> f64 {
        forward!(self, t => t.planned_cost(data, action, plan_time))
    }
    fn planned_residuals<M: Deref<Target = Model>>(
        &self,
        data: &Data<M>,
        action: &[f64],
        plan_time: f64,
        out: &mut Residuals,
    ) -> bool {
        forward!(self, t => t.planned_residuals(data, action, plan_time, out))
    }
    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        forward!(self, t => t.progress(data))
    }
    fn success_threshold(&self) -> f64 {
        forward!(self, t => t.success_threshold())
    }
    fn before_step<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        forward!(self, t => t.before_step(data))
    }
    fn disturb<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        forward!(self, t => t.disturb(data))
    }
    fn succeeded(&self, steps: &[StepRecord]) -> bool {
        forward!(self, t => t.succeeded(steps))
    }
}
