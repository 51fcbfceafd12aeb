//! A finished plan and the tick its first action is for: what a schedule whose plans
//! take time serves from, in lock step ([`crate::control::latency`]) and against the
//! clock ([`crate::control::realtime`]). A plan whose first action is for tick `k0`,
//! read at tick `k`, gives its action `k - k0`; the next plan starts warm from it, moved
//! to its own tick.

use ndarray::{Array2, Array3};

use crate::planner::warm::WarmStart;
use crate::task::step::clipped;

/// A finished plan: its mean sequence and kept elites, and the tick of its first action.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TimedPlan {
    /// The tick the plan's first action is for.
    pub(crate) tick: usize,
    pub(crate) mean: Array2<f64>,
    pub(crate) elites: Array3<f64>,
}

impl TimedPlan {
    /// Its action for `tick`, clipped to `ranges`; `None` before its tick or past its
    /// horizon.
    pub(crate) fn action(&self, tick: usize, ranges: &[(f64, f64)]) -> Option<Vec<f64>> {
        let row = tick.checked_sub(self.tick).filter(|&r| r < self.mean.nrows())?;
        Some(clipped(self.mean.row(row), ranges))
    }

    /// The warm start of a plan for `tick` (at or after this plan's): this plan and its
    /// elites moved a row per tick between the two.
    pub(crate) fn warm_start(&self, tick: usize) -> WarmStart {
        WarmStart::aged(&self.mean, &self.elites, tick - self.tick)
    }
}

/// The warm start of a plan for `tick` from `plan`, or from zeros where there is none.
pub(crate) fn warm_start_from(plan: Option<&TimedPlan>, tick: usize, horizon: usize, nu: usize) -> WarmStart {
    plan.map_or_else(|| WarmStart::zeros(horizon, nu), |p| p.warm_start(tick))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan_at(tick: usize) -> TimedPlan {
        let mean = Array2::from_shape_fn((3, 1), |(r, _)| r as f64);
        TimedPlan { tick, mean, elites: Array3::zeros((0, 3, 1)) }
    }

    #[test]
    fn a_plan_serves_its_rows_from_its_tick_to_its_horizon() {
        let plan = plan_at(5);
        let ranges = [(-10.0, 10.0)];
        assert_eq!(plan.action(4, &ranges), None);
        assert_eq!(plan.action(5, &ranges), Some(vec![0.0]));
        assert_eq!(plan.action(7, &ranges), Some(vec![2.0]));
        assert_eq!(plan.action(8, &ranges), None);
        assert_eq!(plan.action(7, &[(-1.0, 1.0)]), Some(vec![1.0]), "clipped to the range");
    }
}
