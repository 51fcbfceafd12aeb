//! Observers: see the planner's internals as it runs, instead of private hooks.

use ndarray::{ArrayView1, ArrayView2, ArrayView3};

use crate::engine::data::State;
use crate::planner::warm::Plan;
use crate::task::record::StepRecord;

/// One refinement iteration of [`crate::plan`], as the planner saw it.
#[derive(Debug, Clone, Copy)]
pub struct Iteration<'a> {
    /// 0-based iteration within this plan call.
    pub index: usize,
    /// The sampled sequences, clipped, `(N, H, nu)`.
    pub samples: ArrayView3<'a, f64>,
    /// Their rollout costs, `(N,)`; `+inf` for a rollout that diverged.
    pub costs: ArrayView1<'a, f64>,
    /// If the observer asked for them: each rollout's `qpos` after every control step,
    /// `(N, H, nq)`, straight from the planner's own rollouts.
    pub paths: Option<ArrayView3<'a, f64>>,
    /// The mean after this iteration's update, `(H, nu)`.
    pub mean: ArrayView2<'a, f64>,
    /// The std the next iteration samples with, `(H, nu)`.
    pub std: ArrayView2<'a, f64>,
}

/// Sees every iteration, every plan and every realised step. All methods default to
/// doing nothing; `()` is the observer that watches nothing.
pub trait Observer {
    /// Whether the planner should record rollout paths for [`Iteration::paths`]
    /// (costs one copy of `qpos` per control step of every rollout).
    fn wants_rollout_paths(&self) -> bool {
        false
    }
    /// After each refinement iteration of a plan call.
    fn on_iteration(&mut self, _iteration: &Iteration<'_>) {}
    /// After each control step's plan, before its first action is executed.
    fn on_plan(&mut self, _step: usize, _start: &State, _plan: &Plan) {}
    /// After each realised step of the world.
    fn on_step(&mut self, _step: usize, _record: &StepRecord) {}
}

impl Observer for () {}

/// Two observers as one: every call goes to both, the first first.
#[derive(Debug)]
pub struct Both<A, B>(pub A, pub B);

impl<A: Observer, B: Observer> Observer for Both<A, B> {
    fn wants_rollout_paths(&self) -> bool {
        self.0.wants_rollout_paths() || self.1.wants_rollout_paths()
    }
    fn on_iteration(&mut self, iteration: &Iteration<'_>) {
        self.0.on_iteration(iteration);
        self.1.on_iteration(iteration);
    }
    fn on_plan(&mut self, step: usize, start: &State, plan: &Plan) {
        self.0.on_plan(step, start, plan);
        self.1.on_plan(step, start, plan);
    }
    fn on_step(&mut self, step: usize, record: &StepRecord) {
        self.0.on_step(step, record);
        self.1.on_step(step, record);
    }
}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn wants_rollout_paths(&self) -> bool {
        (**self).wants_rollout_paths()
    }
    fn on_iteration(&mut self, iteration: &Iteration<'_>) {
        (**self).on_iteration(iteration);
    }
    fn on_plan(&mut self, step: usize, start: &State, plan: &Plan) {
        (**self).on_plan(step, start, plan);
    }
    fn on_step(&mut self, step: usize, record: &StepRecord) {
        (**self).on_step(step, record);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Steps(Vec<usize>, bool);
    impl Observer for Steps {
        fn wants_rollout_paths(&self) -> bool {
            self.1
        }
        fn on_step(&mut self, step: usize, _record: &StepRecord) {
            self.0.push(step);
        }
    }

    #[test]
    fn both_observers_see_every_call_and_paths_are_wanted_if_either_wants_them() {
        let (mut a, mut b) = (Steps::default(), Steps(vec![], true));
        let record = StepRecord { action: vec![0.0], qpos: vec![0.0], qvel: vec![0.0], cost: 0.0, progress: 0.0 };
        let mut both = Both(&mut a, &mut b);
        assert!(both.wants_rollout_paths());
        both.on_step(3, &record);
        both.on_step(4, &record);
        assert_eq!((a.0, b.0), (vec![3, 4], vec![3, 4]));
        assert!(!Both(Steps::default(), ()).wants_rollout_paths());
    }
}
