//! What `SetCostWeights`, `SetTaskParameters`, `SetMode` and `SetAnything` ask of a
//! [`Session`]: a [`Change`], checked whole before any of it is made.

use std::sync::Arc;

use mpc_core::task::file::quantity::Reading;
use mpc_core::{AnyTask, Mocap};

use super::{Session, MODE};
use crate::error::AgentError;

impl Session {
    /// Checks a change (new weights and parameters by name, the mode, mocap poses by
    /// body name) without making any of it.
    pub fn check(&self, change: &Change) -> Result<(), AgentError> {
        self.mocaps(change).map(|_| ())
    }

    /// Makes a change, every part checked before any is made.
    pub fn change(&mut self, change: &Change) -> Result<(), AgentError> {
        let mocaps = self.mocaps(change)?;
        if change.reset_weights || !change.weights.is_empty() || !change.parameters.is_empty() || !mocaps.is_empty() {
            self.rebuild_task(change, &mocaps)?;
        }
        for (mocap, pose) in mocaps {
            if let Ok(pos) = <[f64; 3]>::try_from(pose.pos.as_slice()) {
                self.world.set_mocap_pos(mocap, pos);
            }
            if let Ok(quat) = <[f64; 4]>::try_from(pose.quat.as_slice()) {
                self.world.set_mocap_quat(mocap, quat);
            }
        }
        Ok(())
    }

    /// Checks `change`, and finds the mocap bodies it moves.
    fn mocaps<'c>(&self, change: &'c Change) -> Result<Vec<(Mocap, &'c Pose)>, AgentError> {
        if !change.mode.is_empty() && change.mode != MODE {
            return Err(AgentError::InvalidArgument(format!("no mode `{}`: this task has one, `{MODE}`", change.mode)));
        }
        let terms: Vec<String> = self.cost_terms().into_iter().map(|t| t.name).collect();
        for (name, weight) in &change.weights {
            if !terms.contains(name) {
                return Err(AgentError::InvalidArgument(unknown("cost term", name, &terms)));
            }
            if !weight.is_finite() || *weight < 0.0 {
                return Err(AgentError::InvalidArgument(format!("the weight of `{name}` must be finite and >= 0")));
            }
        }
        let parameters: Vec<String> = self.parameters().into_iter().map(|p| p.0).collect();
        for (name, value) in &change.parameters {
            match value {
                _ if !parameters.contains(name) => {
                    return Err(AgentError::InvalidArgument(unknown("task parameter", name, &parameters)))
                }
                Parameter::Selection(s) => {
                    return Err(AgentError::InvalidArgument(format!(
                        "`{name}` is a number: it takes no selection (`{s}`)"
                    )))
                }
                Parameter::Numeric(v) if !v.is_finite() => {
                    return Err(AgentError::InvalidArgument(format!("`{name}` must be finite")))
                }
                Parameter::Numeric(_) => {}
            }
        }
        let mut mocaps = Vec::new();
        for (body, pose) in &change.mocap {
            let mocap = self.world.model().mocap(body).map_err(|e| AgentError::InvalidArgument(e.to_string()))?;
            let finite = pose.pos.iter().chain(&pose.quat).all(|v| v.is_finite());
            if !(pose.pos.is_empty() || pose.pos.len() == 3)
                || !(pose.quat.is_empty() || pose.quat.len() == 4)
                || !finite
            {
                return Err(AgentError::InvalidArgument(format!(
                    "mocap `{body}`: pos takes 3 finite numbers and quat 4 (or none), not {} and {}",
                    pose.pos.len(),
                    pose.quat.len()
                )));
            }
            mocaps.push((mocap, pose));
        }
        Ok(mocaps)
    }

    /// A new task with the change's weights, targets and goals (a task file's only).
    fn rebuild_task(&mut self, change: &Change, mocaps: &[(Mocap, &Pose)]) -> Result<(), AgentError> {
        let base = match (&self.task, &self.loaded) {
            (_, AnyTask::File(loaded)) if change.reset_weights => {
                let mut fresh = loaded.try_clone().map_err(|e| AgentError::Internal(e.to_string()))?;
                if let AnyTask::File(now) = &self.task {
                    // back to the file's weights only: targets and goals stay as set
                    for (term, set) in fresh.terms.iter_mut().zip(&now.terms) {
                        term.target = set.target.clone();
                    }
                    fresh.goals = now.goals.clone();
                }
                fresh
            }
            (AnyTask::File(now), _) => now.try_clone().map_err(|e| AgentError::Internal(e.to_string()))?,
            (AnyTask::Builtin(_), _) => return Ok(()), // nothing named to change: checked above
        };
        let mut task = base;
        for term in &mut task.terms {
            if let Some(weight) = change.weights.get(&term.name) {
                term.weight = *weight;
            }
            if let Some(Parameter::Numeric(v)) = change.parameters.get(&term.name) {
                if term.target.reading == Reading::Constant && term.target.constant.len() == 1 {
                    term.target.constant[0] = *v;
                }
            }
        }
        let t = self.world.time();
        for (mocap, pose) in mocaps {
            for goal in task.goals.iter_mut().filter(|g| g.mocap == Some(*mocap)) {
                let (mut position, mut heading) = goal.at(t);
                if let Ok(pos) = <[f64; 3]>::try_from(pose.pos.as_slice()) {
                    position = pos;
                }
                if let [w, x, y, z] = pose.quat[..] {
                    heading = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
                }
                goal.waypoints = vec![(f64::NEG_INFINITY, position, heading)];
            }
        }
        self.task = AnyTask::File(Arc::new(task));
        Ok(())
    }
}

fn unknown(what: &str, name: &str, known: &[String]) -> String {
    if known.is_empty() {
        format!("no {what} `{name}`: this task has none")
    } else {
        format!("no {what} `{name}` (this task's: {})", known.join(", "))
    }
}

/// A task parameter's new value.
#[derive(Debug, Clone, PartialEq)]
pub enum Parameter {
    /// A number.
    Numeric(f64),
    /// A choice by name.
    Selection(String),
}

/// A mocap body's new pose; an empty part stays as it is.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Pose {
    /// Position, 3 numbers or none.
    pub pos: Vec<f64>,
    /// Orientation (w, x, y, z), 4 numbers or none.
    pub quat: Vec<f64>,
}

/// What `SetCostWeights`, `SetTaskParameters`, `SetMode` and `SetAnything` change.
#[derive(Debug, Clone, Default)]
pub struct Change {
    /// Back to the task file's weights first.
    pub reset_weights: bool,
    /// Cost weights by term name.
    pub weights: std::collections::HashMap<String, f64>,
    /// Parameters by name.
    pub parameters: std::collections::HashMap<String, Parameter>,
    /// The mode, or empty.
    pub mode: String,
    /// Mocap poses by body name.
    pub mocap: std::collections::HashMap<String, Pose>,
}
