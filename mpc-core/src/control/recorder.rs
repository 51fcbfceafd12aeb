//! What every episode runner keeps as it goes, kept in one place: the realised steps, the
//! world's `mj_step`s since its start, and the planner's rollouts that diverged. A runner
//! differs from another only in where each step's action comes from (a plan made now,
//! one made L steps ago, the agent's thread, a model it re-identifies); the record of
//! what the world did is this one.

use std::ops::Deref;

use crate::control::episode::{advance_world, Episode};
use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::Result;
use crate::planner::observer::Observer;
use crate::task::record::StepRecord;
use crate::task::task_trait::Task;

/// Steps of room reserved up front: a longer episode grows its record as it goes, so a
/// huge `steps` costs time, not an allocation failure at the start.
const PREALLOCATED_STEPS: usize = 1 << 12;

/// The record of one episode of the world, from its start.
#[derive(Debug)]
pub(crate) struct Recorder {
    steps: Vec<StepRecord>,
    env_start: u64,
    diverged_rollouts: usize,
}

impl Recorder {
    /// Puts `env` into the task's start state and starts counting, with room for `steps`.
    pub(crate) fn start<W, T>(env: &mut Data<W>, task: &T, steps: usize) -> Result<Recorder>
    where
        W: Deref<Target = Model>,
        T: Task,
    {
        task.reset(env)?;
        let env_start = env.mj_steps();
        Ok(Recorder { steps: Vec::with_capacity(steps.min(PREALLOCATED_STEPS)), env_start, diverged_rollouts: 0 })
    }

    /// Advances the world one control step with `action` ([`advance_world`]), shows the
    /// step to `observer` and keeps it.
    pub(crate) fn advance<W, T>(
        &mut self,
        env: &mut Data<W>,
        task: &T,
        action: &[f64],
        step: usize,
        observer: &mut dyn Observer,
    ) -> Result<()>
    where
        W: Deref<Target = Model>,
        T: Task,
    {
        let record = advance_world(env, task, action, step)?;
        observer.on_step(step, &record);
        self.steps.push(record);
        Ok(())
    }

    /// Keeps a step the world already took, and the rollouts of its plan that diverged.
    pub(crate) fn keep(&mut self, record: StepRecord, diverged_rollouts: usize) {
        self.steps.push(record);
        self.diverged_rollouts += diverged_rollouts;
    }

    /// Counts rollouts that diverged in a plan whose step is kept apart from it.
    pub(crate) fn diverged(&mut self, rollouts: usize) {
        self.diverged_rollouts += rollouts;
    }

    /// The episode: the steps kept, the world's `mj_step`s since the start, and the
    /// planner's `sim_mj_steps`.
    pub(crate) fn finish<W: Deref<Target = Model>>(self, env: &Data<W>, sim_mj_steps: u64) -> Episode {
        Episode {
            steps: self.steps,
            sim_mj_steps,
            env_mj_steps: env.mj_steps() - self.env_start,
            diverged_rollouts: self.diverged_rollouts,
        }
    }
}
