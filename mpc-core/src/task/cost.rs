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

impl Norm {
    /// The norm's gradient `g` and its Hessian `h` (row-major, `r.len()` squared) at
    /// `residual`, each added in times `weight`. The Hessian is positive semi-definite
    /// for every norm, so a Gauss-Newton fit built on it is convex; `L2`'s, which has no
    /// curvature at zero, is taken as none there.
    pub fn add_derivatives(self, residual: &[f64], weight: f64, g: &mut [f64], h: &mut [f64]) {
        let n = residual.len();
        let squares: f64 = residual.iter().map(|r| r * r).sum();
        // the norm as f(|r|^2) or f(|r|): its gradient is `scale r`, its Hessian
        // `scale I - outer r r^T`
        let (scale, outer) = match self {
            Norm::Quadratic => (2.0, 0.0),
            Norm::SmoothAbs(p) => {
                let q = (squares + p * p).sqrt();
                (1.0 / q, 1.0 / (q * q * q))
            }
            Norm::L2 if squares > 0.0 => {
                let l = squares.sqrt();
                (1.0 / l, 1.0 / (l * l * l))
            }
            Norm::L2 => (0.0, 0.0),
        };
        for i in 0..n {
            g[i] += weight * scale * residual[i];
            for j in 0..n {
                let identity = if i == j { scale } else { 0.0 };
                h[i * n + j] += weight * (identity - outer * residual[i] * residual[j]);
            }
        }
    }
}

/// One term of a cost written as residuals ([`crate::Task::residuals`]): `weight *
/// norm(r)` over the next `len` values of the residual vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResidualTerm {
    /// How many residual values the term reads.
    pub len: usize,
    /// Its weight.
    pub weight: f64,
    /// Its norm.
    pub norm: Norm,
}

/// What of the state a task's residuals read ([`crate::Task::residuals_read`]), least
/// first: the gradient step differences the residuals only in what moves them, and
/// recomputes only what they read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum ResidualsRead {
    /// Poses only (bodies' and sites' positions and axes, joint positions) besides the
    /// action, goals and constants: what `mj_kinematics` computes from the positions.
    Poses,
    /// Anything of the positions (a subtree's centre of mass too), never a velocity, an
    /// activation or a sensor.
    Positions,
    /// Positions and velocities of bodies, subtrees and joints (what `mj_comVel`
    /// computes and the state holds), never an activation or a sensor.
    Velocities,
    /// Anything at all: activations and sensors too. The default.
    #[default]
    Everything,
}

/// A cost as residuals: every term's values, one term after another, and the terms.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Residuals {
    /// The terms' residuals, `terms[0].len` values first.
    pub values: Vec<f64>,
    /// The terms, in order.
    pub terms: Vec<ResidualTerm>,
}

impl Residuals {
    /// `sum_i weight_i * norm_i(residual_i)`: the cost they make.
    pub fn cost(&self) -> f64 {
        let mut at = 0;
        let mut total = 0.0;
        for term in &self.terms {
            total += term.weight * term.norm.of(&self.values[at..at + term.len]);
            at += term.len;
        }
        total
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

    /// The analytic gradient and Hessian are the norm's own, checked against central
    /// differences of [`Norm::of`] at a point where every norm curves.
    #[test]
    fn each_norms_derivatives_are_its_differences() {
        let r = [0.3, -0.2, 0.05];
        for norm in [Norm::Quadratic, Norm::SmoothAbs(0.1), Norm::L2] {
            let (mut g, mut h) = ([0.0; 3], [0.0; 9]);
            norm.add_derivatives(&r, 2.0, &mut g, &mut h);
            let e = 1e-5;
            let at = |d: [f64; 3]| 2.0 * norm.of(&[r[0] + d[0], r[1] + d[1], r[2] + d[2]]);
            for i in 0..3 {
                let mut d = [0.0; 3];
                d[i] = e;
                let up = at(d);
                d[i] = -e;
                let down = at(d);
                assert!((g[i] - (up - down) / (2.0 * e)).abs() < 1e-6, "{norm:?} g[{i}]");
                for j in 0..3 {
                    let moved = |si: f64, sj: f64| {
                        let mut d = [0.0; 3];
                        d[i] += si * e;
                        d[j] += sj * e;
                        at(d)
                    };
                    let second =
                        (moved(1.0, 1.0) - moved(1.0, -1.0) - moved(-1.0, 1.0) + moved(-1.0, -1.0)) / (4.0 * e * e);
                    assert!((h[i * 3 + j] - second).abs() < 1e-3 * (1.0 + second.abs()), "{norm:?} h[{i}{j}]");
                }
            }
        }
        let (mut g, mut h) = ([0.0; 2], [0.0; 4]);
        Norm::L2.add_derivatives(&[0.0, 0.0], 1.0, &mut g, &mut h);
        assert_eq!((g, h), ([0.0; 2], [0.0; 4]), "L2 at zero: no slope, no curvature");
    }
}
