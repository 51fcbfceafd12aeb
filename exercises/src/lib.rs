//! The chapter's three exercises (see `exercises/README.md`).
//!
//! - ex1 and ex2 (predict-then-run, predict-then-break) are commands in the README; their
//!   claims are checked by `tests/ex1_predict_planning.rs` and `tests/ex2_predict_break.rs`,
//!   which run exactly the README's commands ([`readme::commands`]) on the real `mpc`.
//! - ex3 (code completion) is the learner's file [`ex3_completion_update`], and the
//!   checks in [`checks`], which run on any [`Updates`]: on [`REFERENCE`] (the library's
//!   updates, the answer key) in CI, and on [`LEARNER`] with `--features learner`.

use std::fmt;

use ndarray::{Array2, ArrayView1, ArrayView3};

pub mod checks;
pub mod ex3_completion_update;
pub mod readme;

/// CEM's update: `(samples (N, H, nu), costs (N,), n_elite) -> (mean, std)`, each `(H, nu)`.
pub type CemUpdate = fn(ArrayView3<'_, f64>, ArrayView1<'_, f64>, usize) -> (Array2<f64>, Array2<f64>);

/// MPPI's update: `(samples (N, H, nu), costs (N,), temperature) -> mean (H, nu)`.
pub type MppiUpdate = fn(ArrayView3<'_, f64>, ArrayView1<'_, f64>, f64) -> Array2<f64>;

/// An implementation of the two update rules, the thing the ex3 checks run on. The
/// signatures are the library's, so the learner's file must match them to compile.
#[derive(Clone, Copy)]
pub struct Updates {
    /// Who wrote them, for the checks' report.
    pub name: &'static str,
    pub cem_update: CemUpdate,
    pub mppi_update: MppiUpdate,
}

impl fmt::Debug for Updates {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Updates").field("name", &self.name).finish_non_exhaustive()
    }
}

/// The answer key: the updates the planner itself runs.
pub const REFERENCE: Updates = Updates {
    name: "the library (mpc_core::cem_update, mpc_core::mppi_update)",
    cem_update: mpc_core::cem_update,
    mppi_update: mpc_core::mppi_update,
};

/// The learner's updates, in `exercises/src/ex3_completion_update.rs`.
pub const LEARNER: Updates = Updates {
    name: "the learner's file (exercises/src/ex3_completion_update.rs)",
    cem_update: ex3_completion_update::cem_update,
    mppi_update: ex3_completion_update::mppi_update,
};
