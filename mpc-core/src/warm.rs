//! Where a plan call starts: what the last control step's planning left behind.

use ndarray::{Array2, Array3, Axis};

use crate::error::{Error, Result};
use crate::planner::shift_mean;

/// The warm start of [`crate::plan`]: last step's mean plan and the elites it kept
/// (`PlannerConfig::keep_elites`), both shifted one tick. Keeping it outside the planner
/// leaves `plan` a pure function of its inputs; [`crate::Controller`] carries it.
#[derive(Debug, Clone, PartialEq)]
pub struct WarmStart {
    /// The mean plan, `(H, nu)`.
    pub mean: Array2<f64>,
    /// Kept elite sequences, best first, `(K, H, nu)`; K is 0 when memory is off.
    pub elites: Array3<f64>,
}

impl WarmStart {
    /// The first step's: an all-zero plan and no elites.
    pub fn zeros(horizon: usize, nu: usize) -> Self {
        WarmStart { mean: Array2::zeros((horizon, nu)), elites: Array3::zeros((0, horizon, nu)) }
    }

    /// A warm start from a mean plan alone, with no elites.
    pub fn from_mean(mean: Array2<f64>) -> Self {
        let (h, nu) = mean.dim();
        WarmStart { mean, elites: Array3::zeros((0, h, nu)) }
    }

    /// A finished plan's mean and kept elites, moved `ticks` ticks later: the warm start
    /// of a plan started that long after the state they were planned from.
    pub fn aged(mean: &Array2<f64>, elites: &Array3<f64>, ticks: usize) -> Self {
        let mut warm = WarmStart { mean: mean.clone(), elites: elites.clone() };
        (0..ticks).for_each(|_| warm.shift());
        warm
    }

    /// One tick later: every plan drops the action just executed, moves each later one
    /// slot earlier and gets 0 as its new last action.
    pub fn shift(&mut self) {
        shift_mean(self.mean.view_mut());
        self.elites.outer_iter_mut().for_each(shift_mean);
    }

    /// `Err` unless the mean is `(horizon, nu)` and every elite too.
    pub fn check(&self, horizon: usize, nu: usize) -> Result<()> {
        let (_, eh, enu) = self.elites.dim();
        if self.mean.dim() != (horizon, nu) || (eh, enu) != (horizon, nu) {
            return Err(Error::Shape(format!(
                "warm start is {:?} with elites {:?}, expected (horizon {horizon}, nu {nu})",
                self.mean.dim(),
                self.elites.dim()
            )));
        }
        Ok(())
    }

    /// Number of kept elites.
    pub fn kept(&self) -> usize {
        self.elites.len_of(Axis(0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ndarray::array;

    #[test]
    fn shifting_moves_the_mean_and_every_elite_one_tick() {
        let mut warm = WarmStart {
            mean: array![[1.0], [2.0], [3.0]],
            elites: array![[[4.0], [5.0], [6.0]], [[7.0], [8.0], [9.0]]],
        };
        warm.shift();
        assert_eq!(warm.mean, array![[2.0], [3.0], [0.0]]);
        assert_eq!(warm.elites, array![[[5.0], [6.0], [0.0]], [[8.0], [9.0], [0.0]]]);
        assert!(warm.check(3, 1).is_ok());
        assert!(matches!(warm.check(4, 1), Err(Error::Shape(_))));
        assert_eq!(WarmStart::zeros(3, 1).kept(), 0);
    }
}
