//! What a plan call returns ([`Plan`]), and where the next one starts ([`WarmStart`]):
//! what the last control step's planning left behind, shifted one tick.

use ndarray::{s, Array2, Array3, ArrayViewMut2, Axis};

use crate::error::{Error, Result};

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

/// What one control step's planning returns.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The refined mean plan, `(H, nu)`; its first row is the action to execute now.
    pub mean: Array2<f64>,
    /// The elites kept for the next step (`keep_elites`), best first, `(K, H, nu)`, unshifted.
    pub elites: Array3<f64>,
    /// The first iteration's samples, `(N, H, nu)`, kept only to show the fan-out.
    pub first_samples: Array3<f64>,
    /// How many rollouts diverged (NaN/inf) and were scored as infinitely bad.
    pub diverged: usize,
}

/// Warm start for the next tick: drop the action just executed, move every later
/// action one slot earlier, and fill the new last slot with 0.
pub fn shift_mean(mut mean: ArrayViewMut2<f64>) {
    let h = mean.nrows();
    for t in 1..h {
        let (mut earlier, later) = mean.multi_slice_mut((s![t - 1, ..], s![t, ..]));
        earlier.assign(&later);
    }
    if h > 0 {
        mean.row_mut(h - 1).fill(0.0);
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
