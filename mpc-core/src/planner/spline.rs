//! Spline plans: each sampled sequence of H actions is set by K knots over the horizon,
//! held (`zero`) or joined by straight lines (`linear`) in between. The search then looks
//! for K x nu numbers instead of H x nu, and every plan it tries is smooth.

use std::str::FromStr;

use ndarray::{Array2, Array3, ArrayView2, ArrayView3, Axis};

use crate::error::{Error, Result};
use crate::named::parse_named;

/// How the actions between two knots are filled in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, strum::IntoStaticStr, strum::VariantArray, strum::Display)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[strum(serialize_all = "kebab-case")]
pub enum Interp {
    /// Zero-order hold: a knot's value holds until the next knot.
    Zero,
    /// Straight lines between knots; the first and last knots sit on the horizon's ends.
    #[default]
    Linear,
}

impl Interp {
    /// The lower-case name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

impl FromStr for Interp {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        parse_named(s, "interpolation")
    }
}

/// The map between a plan's knots `(K, nu)` and its actions `(H, nu)`. Knots sit on
/// whole control steps, so reading a plan's knots back from its actions is exact.
#[derive(Debug, Clone, PartialEq)]
pub struct Spline {
    /// The control step of each knot, increasing; `None` when every step is its own knot.
    times: Option<Vec<usize>>,
    /// For each of the H steps: the knot at or before it, and how far it is towards the next (0..1).
    weights: Vec<(usize, f64)>,
}

impl Spline {
    /// One knot per step: the planner's default, where the spline changes nothing.
    pub fn every_step() -> Self {
        Spline { times: None, weights: Vec::new() }
    }

    /// `knots` knots over a horizon of `horizon` steps; `Err` unless
    /// 1 <= knots <= horizon (2 <= knots for `Linear`).
    pub fn new(knots: usize, interp: Interp, horizon: usize) -> Result<Self> {
        let least = if interp == Interp::Linear { 2 } else { 1 };
        if knots < least || knots > horizon {
            return Err(Error::InvalidConfig(format!(
                "knots must be in {least}..={horizon} (the horizon) for {interp} interpolation, got {knots}"
            )));
        }
        // Linear: the first and last knots on the horizon's ends, rounded to whole steps
        // (distinct, as their spacing is at least one). Zero: K equal holds.
        let times: Vec<usize> = match interp {
            Interp::Linear => (0..knots).map(|j| (2 * j * (horizon - 1) + knots - 1) / (2 * (knots - 1))).collect(),
            Interp::Zero => (0..knots).map(|j| j * horizon / knots).collect(),
        };
        let weights = (0..horizon)
            .map(|t| {
                let j = times.iter().rposition(|&k| k <= t).expect("the first knot is at step 0");
                match (interp, times.get(j + 1)) {
                    (Interp::Linear, Some(&next)) => (j, (t - times[j]) as f64 / (next - times[j]) as f64),
                    _ => (j, 0.0),
                }
            })
            .collect();
        Ok(Spline { times: Some(times), weights })
    }

    /// Parameters per action dimension: K, or `horizon` when every step is a knot.
    pub fn len(&self, horizon: usize) -> usize {
        self.times.as_ref().map_or(horizon, Vec::len)
    }

    /// A plan's knots `(K, nu)`: its actions `(H, nu)` read at the knots' steps.
    pub fn knots_of(&self, actions: ArrayView2<f64>) -> Array2<f64> {
        match &self.times {
            None => actions.to_owned(),
            Some(times) => actions.select(Axis(0), times),
        }
    }

    /// The actions `(N, H, nu)` of N plans given by their knots `(N, K, nu)`.
    pub fn actions_of(&self, knots: Array3<f64>) -> Array3<f64> {
        if self.times.is_none() {
            return knots;
        }
        let (n, _, nu) = knots.dim();
        let last = knots.len_of(Axis(1)) - 1;
        Array3::from_shape_fn((n, self.weights.len(), nu), |(i, t, u)| {
            let (j, w) = self.weights[t];
            let here = knots[[i, j, u]];
            if w == 0.0 {
                here
            } else {
                (1.0 - w) * here + w * knots[[i, (j + 1).min(last), u]]
            }
        })
    }

    /// [`Spline::actions_of`] for one plan's knots `(K, nu)`.
    pub fn plan_of(&self, knots: ArrayView2<f64>) -> Array2<f64> {
        let (k, nu) = knots.dim();
        let one = knots.to_owned().into_shape_with_order((1, k, nu)).expect("same number of elements");
        self.actions_of(one).index_axis_move(Axis(0), 0)
    }

    /// The knots of N plans `(N, H, nu)`, `(N, K, nu)`.
    pub fn knots_of_all(&self, actions: ArrayView3<f64>) -> Array3<f64> {
        match &self.times {
            None => actions.to_owned(),
            Some(times) => actions.select(Axis(1), times),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ndarray::{array, Array};

    #[test]
    fn linear_knots_sit_on_the_ends_and_whole_steps() {
        let s = Spline::new(5, Interp::Linear, 25).unwrap();
        assert_eq!(s.times, Some(vec![0, 6, 12, 18, 24]));
        let s = Spline::new(4, Interp::Linear, 10).unwrap();
        assert_eq!(s.times, Some(vec![0, 3, 6, 9]));
        let s = Spline::new(3, Interp::Zero, 10).unwrap();
        assert_eq!(s.times, Some(vec![0, 3, 6]));
    }

    #[test]
    fn linear_joins_knots_with_straight_lines() {
        let s = Spline::new(3, Interp::Linear, 5).unwrap(); // knots at 0, 2, 4
        let plan = s.plan_of(array![[0.0], [1.0], [-1.0]].view());
        assert_eq!(plan.column(0).to_vec(), vec![0.0, 0.5, 1.0, 0.0, -1.0]);
    }

    #[test]
    fn zero_holds_each_knot_until_the_next() {
        let s = Spline::new(2, Interp::Zero, 5).unwrap(); // knots at 0, 2
        let plan = s.plan_of(array![[0.25], [-0.5]].view());
        assert_eq!(plan.column(0).to_vec(), vec![0.25, 0.25, -0.5, -0.5, -0.5]);
    }

    #[test]
    fn knots_read_back_exactly_from_their_actions() {
        for (k, interp, h) in
            [(5, Interp::Linear, 25), (7, Interp::Linear, 13), (4, Interp::Zero, 25), (25, Interp::Zero, 25)]
        {
            let s = Spline::new(k, interp, h).unwrap();
            let knots = Array::from_shape_fn((3, k, 2), |(i, j, u)| ((i * 31 + j * 7 + u * 3) % 13) as f64 / 6.0 - 1.0);
            let actions = s.actions_of(knots.clone());
            assert_eq!(actions.dim(), (3, h, 2));
            assert_eq!(s.knots_of_all(actions.view()), knots, "{k} {interp} {h}");
        }
    }

    #[test]
    fn every_step_changes_nothing() {
        let s = Spline::every_step();
        let a = Array::from_shape_fn((2, 4, 1), |(i, t, _)| (i * 4 + t) as f64 * 0.1);
        assert_eq!(s.len(4), 4);
        assert_eq!(s.actions_of(a.clone()), a);
        assert_eq!(s.knots_of(a.index_axis(Axis(0), 1)), a.index_axis(Axis(0), 1));
    }

    #[test]
    fn out_of_range_knot_counts_are_rejected() {
        for (k, interp, h) in
            [(0, Interp::Zero, 5), (1, Interp::Linear, 5), (6, Interp::Linear, 5), (6, Interp::Zero, 5)]
        {
            assert!(matches!(Spline::new(k, interp, h), Err(Error::InvalidConfig(_))), "{k} {interp} {h}");
        }
    }
}
