//! What the pictures need from a run, captured through the planner's observer hook:
//! at every control step, the first iteration's sampled rollouts (the fan-out) and the
//! lowest-cost rollout of the last iteration, as the planner itself predicted them.

use mpc_core::{Iteration, Observer, Plan, State};
use ndarray::{Array2, Axis};

/// One control step's predictions, each a `(H, nq)` array of `qpos` after every step.
#[derive(Debug, Clone)]
pub struct StepFan {
    /// The positions the plan started from.
    pub start_qpos: Vec<f64>,
    /// The time the plan started at, s (where a moving goal was then).
    pub start_time: f64,
    /// The first `fan_out` rollouts of the first iteration.
    pub fan: Vec<Array2<f64>>,
    /// The lowest-cost rollout of the last iteration: the plan the planner leaned on.
    pub best: Array2<f64>,
}

/// An observer that keeps [`StepFan`]s for every control step.
#[derive(Debug)]
pub struct FanOutCapture {
    fan_out: usize,
    fan: Vec<Array2<f64>>,
    best: Option<Array2<f64>>,
    pub steps: Vec<StepFan>,
}

impl FanOutCapture {
    pub fn new(fan_out: usize) -> Self {
        FanOutCapture { fan_out, fan: Vec::new(), best: None, steps: Vec::new() }
    }
}

impl Observer for FanOutCapture {
    fn wants_rollout_paths(&self) -> bool {
        true
    }

    fn on_iteration(&mut self, it: &Iteration<'_>) {
        let Some(paths) = it.paths else { return };
        if it.index == 0 {
            self.fan = paths.outer_iter().take(self.fan_out).map(|p| p.to_owned()).collect();
        }
        let best = mpc_core::elite_indices(it.costs, 1)[0];
        self.best = Some(paths.index_axis(Axis(0), best).to_owned());
    }

    fn on_plan(&mut self, _step: usize, start: &State, _plan: &Plan) {
        let best = self.best.take().expect("on_iteration ran before on_plan");
        self.steps.push(StepFan {
            start_qpos: start.qpos.clone(),
            start_time: start.time,
            fan: std::mem::take(&mut self.fan),
            best,
        });
    }
}
