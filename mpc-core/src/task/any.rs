//! A task picked at run time: a built-in one by name, or one read from a task file.

use std::ops::Deref;
use std::sync::Arc;

use crate::engine::{Data, Model};
use crate::error::Result;
use crate::task::builtin::{BuiltinTask, TaskName};
use crate::task::cost::{Residuals, ResidualsRead};
use crate::task::file::file_task::FileTask;
use crate::task::record::StepRecord;
use crate::task::task_trait::Task;

/// A built-in task or a task file's, behind one type; it is a [`Task`] that forwards
/// to the one inside.
#[derive(Debug, Clone)]
pub enum AnyTask {
    /// A built-in task.
    Builtin(BuiltinTask),
    /// A task read from a file (shared: it is read once, and its model copy is not small).
    File(Arc<FileTask>),
}

impl AnyTask {
    /// The built-in task's name, or `None` for a task file's.
    pub fn builtin(&self) -> Option<TaskName> {
        match self {
            AnyTask::Builtin(task) => Some(task.name()),
            AnyTask::File(_) => None,
        }
    }

    /// The name the table, the JSON and the recording use.
    pub fn label(&self) -> String {
        match self {
            AnyTask::Builtin(task) => task.name().name().to_string(),
            AnyTask::File(task) => task.name.clone(),
        }
    }

    /// What its progress readout measures, for axis labels.
    pub fn progress_name(&self) -> String {
        match self {
            AnyTask::Builtin(task) => task.name().progress_name().to_string(),
            AnyTask::File(task) => task.progress.name.clone(),
        }
    }
}

/// Forwards a call to the task inside.
macro_rules! forward {
    ($self:ident, $task:ident => $call:expr) => {
        match $self {
            AnyTask::Builtin($task) => $call,
            AnyTask::File($task) => $call,
        }
    };
}

impl Task for AnyTask {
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
