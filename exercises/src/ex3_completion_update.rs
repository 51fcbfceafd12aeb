//! Exercise 3 (ex3_completion_update): the two update rules, yours to write.
//!
//! Sampling-based MPC is one loop: sample N action sequences, roll each through the
//! model, score them. The ONLY thing CEM and MPPI disagree on is how the scores update
//! the sampling distribution. Fill in both functions below (replace the `todo!()`s and
//! delete the `#![allow(...)]` line), then check them with ONE command from the
//! workspace root:
//!
//! ```sh
//! cargo test --release -p exercises --features learner --test ex3_completion_update
//! ```
//!
//! The checks compare your updates with the library's (`mpc_core::cem_update` and
//! `mpc_core::mppi_update`, the answer key) on fixed samples and costs, and confirm that
//! CEM with one elite and MPPI with a temperature near 0 agree. Write them from the
//! descriptions, with `ndarray`, not by calling the library's updates or its helpers
//! (`elite_indices`, `mppi_weights`): honour system, as in the chapter.
//!
//! Shapes: `samples` is `(N, H, nu)` (N sequences of H actions of nu values; nu = 1 for
//! the cartpole), `costs` is `(N,)`, lower is better, and a diverged rollout costs
//! `f64::INFINITY`. Both updates return plans of shape `(H, nu)`.
//!
//! PREDICT before you code: as the temperature goes to 0, which single sample does the
//! MPPI mean approach? (It is the same one CEM keeps when `n_elite == 1`.)
//! Your answer:
#![allow(unused_imports, unused_variables)] // delete this line once both functions are filled in

use mpc_core::planner::CEM_STD_FLOOR;
use ndarray::{Array1, Array2, ArrayView1, ArrayView3, Axis};

/// CEM, a hard cutoff: keep the ELITE, the `n_elite` lowest-cost samples (elites in,
/// everyone else out), and refit the Gaussian to them. Return `(mean, std)`, each
/// `(H, nu)`: the elites' mean, and their spread around it (the population std, dividing
/// by `n_elite` as numpy's `std` does) plus `CEM_STD_FLOOR`, which keeps the search from
/// collapsing to zero width.
pub fn cem_update(samples: ArrayView3<f64>, costs: ArrayView1<f64>, n_elite: usize) -> (Array2<f64>, Array2<f64>) {
    todo!("ex3: CEM's elite refit")
}

/// MPPI, a soft cutoff: keep EVERY sample, weight sample i by
/// `exp(-(cost_i - min_cost) / temperature)` (a softmax over negative cost), and return
/// the weighted average of the samples, `(H, nu)`. Good plans dominate smoothly; nothing
/// is discarded.
pub fn mppi_update(samples: ArrayView3<f64>, costs: ArrayView1<f64>, temperature: f64) -> Array2<f64> {
    todo!("ex3: MPPI's weighted mean")
}
