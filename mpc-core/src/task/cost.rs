//! A cost written as a short table, the way MJPC writes one: each term is a residual
//! (a vector that is zero when the term is satisfied), a norm and a weight, and the
//! cost of a step is `sum_i weight_i * norm_i(residual_i)`.
//!
//! ```
//! use mpc_core::cost::{CostTable, Norm, Term};
//! const COST: CostTable<2> = CostTable([
//!     Term { name: "position", weight: 5.0, norm: Norm::Quadratic },
//!     Term { name: "control", weight: 0.1, norm: Norm::Quadratic },
//! ]);
//! let cost = COST.cost([&[0.1, 0.0], &[1.0, -1.0]]); // 5 x 0.01 + 0.1 x 2
//! assert!((cost - 0.25).abs() < 1e-12);
//! ```
//!
//! The chapter's cartpole keeps its own `state_cost`, written out term by term as the
//! chapter prints it; the other built-in tasks use a table, and a task file writes one
//! as `[[cost]]` entries.

use std::fmt;

/// How a residual vector becomes one non-negative number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Norm {
    /// `r . r`: the sum of squares.
    Quadratic,
    /// `sqrt(r . r + p^2) - p`: quadratic within about `p` of zero, linear beyond it,
    /// so a far-off residual does not drown every other term.
    SmoothAbs(f64),
    /// `sqrt(r . r)`: the Euclidean length, linear everywhere (MJPC's L2).
    L2,
}

impl Norm {
    /// The norm of `residual`.
    pub fn of(self, residual: &[f64]) -> f64 {
        let squares: f64 = residual.iter().map(|r| r * r).sum();
        match self {
            Norm::Quadratic => squares,
            Norm::SmoothAbs(p) => (squares + p * p).sqrt() - p,
            Norm::L2 => squares.sqrt(),
        }
    }
}

/// One row of a cost table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Term {
    /// What the residual measures (shown by `mpc tasks` and in docs/tasks.md).
    pub name: &'static str,
    /// The term's weight.
    pub weight: f64,
    /// How its residual is measured.
    pub norm: Norm,
}

/// A cost of `K` terms; [`CostTable::cost`] takes their residuals in the same order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CostTable<const K: usize>(pub [Term; K]);

impl<const K: usize> CostTable<K> {
    /// `sum_i weight_i * norm_i(residuals[i])`.
    pub fn cost(&self, residuals: [&[f64]; K]) -> f64 {
        self.0.iter().zip(residuals).map(|(term, r)| term.weight * term.norm.of(r)).sum()
    }

    /// The terms, in order.
    pub fn terms(&self) -> &[Term] {
        &self.0
    }
}

impl<const K: usize> fmt::Display for CostTable<K> {
    /// `5 quadratic(position) + 0.1 quadratic(control)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, term) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(" + ")?;
            }
            match term.norm {
                Norm::Quadratic => write!(f, "{} |{}|^2", term.weight, term.name)?,
                Norm::SmoothAbs(p) => write!(f, "{} smooth_abs({}, {p})", term.weight, term.name)?,
                Norm::L2 => write!(f, "{} |{}|", term.weight, term.name)?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smooth_abs_is_quadratic_near_zero_and_linear_far_out() {
        let n = Norm::SmoothAbs(0.1);
        assert_eq!(n.of(&[0.0, 0.0]), 0.0);
        // near zero: about r^2 / (2 p)
        assert!((n.of(&[0.001]) - 0.001f64.powi(2) / 0.2).abs() < 1e-9);
        // far out: about |r| - p
        assert!((n.of(&[3.0, 4.0]) - 4.9).abs() < 1e-3);
        assert_eq!(Norm::Quadratic.of(&[3.0, 4.0]), 25.0);
    }
}
