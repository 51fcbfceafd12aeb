//! A task seen through a model that steps at a timestep of its own: the same cost, start
//! and goals, its control step taken in another number of physics steps. This is how the
//! planner sees the world's task when its copy of the model plans coarser
//! ([`crate::planner::plan_physics`]). Made for one plan ([`Retimed::planned_at`]), it
//! scores its rollouts as that plan sees the task ([`Task::planned_cost`]).

use std::ops::Deref;

use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::Result;
use crate::task::cost::{Residuals, ResidualsRead};
use crate::task::record::StepRecord;
use crate::task::task_trait::Task;

/// `task`, its control step `frame_skip` physics steps long; everything else is `task`'s.
#[derive(Debug, Clone, Copy)]
pub struct Retimed<'a, T> {
    task: &'a T,
    frame_skip: usize,
    plan_time: Option<f64>,
}

impl<'a, T: Task> Retimed<'a, T> {
    /// `task` with `frame_skip` physics steps per control step.
    pub fn new(task: &'a T, frame_skip: usize) -> Self {
        Retimed { task, frame_skip, plan_time: None }
    }

    /// The same, its cost and residuals those of a plan made at `plan_time`
    /// ([`Task::planned_cost`]).
    pub fn planned_at(self, plan_time: f64) -> Self {
        Retimed { plan_time: Some(plan_time), ..self }
    }
}

impl<T: Task> Task for Retimed<'_, T> {
    fn frame_skip(&self) -> usize {
        self.frame_skip
    }
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        self.task.reset(data)
    }
    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        match self.plan_time {
            Some(t) => self.task.planned_cost(data, action, t),
            None => self.task.state_cost(data, action),
        }
    }
    fn residuals<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], out: &mut Residuals) -> bool {
        match self.plan_time {
            Some(t) => self.task.planned_residuals(data, action, t, out),
            None => self.task.residuals(data, action, out),
        }
    }
    fn residuals_read(&self) -> ResidualsRead {
        self.task.residuals_read()
    }
    fn planned_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], plan_time: f64) -> f64 {
        self.task.planned_cost(data, action, plan_time)
    }
    fn planned_residuals<M: Deref<Target = Model>>(
        &self,
        data: &Data<M>,
        action: &[f64],
        plan_time: f64,
        out: &mut Residuals,
    ) -> bool {
        self.task.planned_residuals(data, action, plan_time, out)
    }
    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        self.task.progress(data)
    }
    fn success_threshold(&self) -> f64 {
        self.task.success_threshold()
    }
    fn before_step<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        self.task.before_step(data)
    }
    fn disturb<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        self.task.disturb(data)
    }
    fn succeeded(&self, steps: &[StepRecord]) -> bool {
        self.task.succeeded(steps)
    }
}
