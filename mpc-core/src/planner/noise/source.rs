//! The trait every source of the planner's randomness implements.
//!
//! The planner asks for one `(N, H, nu)` block per iteration (`(N, K, nu)` for a plan of
//! K knots) and fills nothing else from it, so a source fully determines a run.

use ndarray::ArrayViewMut3;

/// A source of the planner's standard-normal draws.
pub trait NoiseSource {
    /// Fills `out` `(N, H, nu)` with this iteration's draws, in row-major order.
    fn fill(&mut self, out: ArrayViewMut3<f64>);
}

impl<S: NoiseSource + ?Sized> NoiseSource for &mut S {
    fn fill(&mut self, out: ArrayViewMut3<f64>) {
        (**self).fill(out)
    }
}

impl<S: NoiseSource + ?Sized> NoiseSource for Box<S> {
    fn fill(&mut self, out: ArrayViewMut3<f64>) {
        (**self).fill(out)
    }
}
