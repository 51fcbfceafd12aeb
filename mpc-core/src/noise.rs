//! Where the planner's randomness comes from: a source of standard-normal draws.
//!
//! The planner asks for one `(N, H, nu)` block per iteration (`(N, K, nu)` for a plan of
//! K knots) and fills nothing else from it, so a source fully determines a run. The
//! default is seeded ChaCha, white; [`ColoredNoise`] is correlated in time; a caller can
//! plug in its own, e.g. [`RecordedNoise`] to replay another run's draws exactly.

use std::fmt;
use std::str::FromStr;

use ndarray::{Array3, ArrayViewMut3};
use ndarray_rand::rand_distr::StandardNormal;
use ndarray_rand::RandomExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

pub use crate::colored::ColoredNoise;
use crate::error::{Error, Result};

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

/// Which seeded source [`crate::run_mpc`] draws from (`PlannerConfig::noise`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NoiseKind {
    /// Independent standard normals, [`SeededNoise`]: the chapter's.
    #[default]
    White,
    /// Power spectrum 1/f^beta along each sequence, [`ColoredNoise`].
    Colored,
}

impl NoiseKind {
    /// The lower-case name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            NoiseKind::White => "white",
            NoiseKind::Colored => "colored",
        }
    }

    /// The source of this kind for `seed` (`beta` is the colored spectrum's exponent).
    pub fn seeded(self, seed: u64, beta: f64) -> Box<dyn NoiseSource + Send> {
        match self {
            NoiseKind::White => Box::new(SeededNoise::new(seed)),
            NoiseKind::Colored => Box::new(ColoredNoise::new(seed, beta)),
        }
    }
}

impl fmt::Display for NoiseKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for NoiseKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "white" => Ok(NoiseKind::White),
            "colored" => Ok(NoiseKind::Colored),
            _ => Err(Error::InvalidConfig(format!("unknown noise `{s}` (expected white or colored)"))),
        }
    }
}

/// The default: standard normals from ChaCha8 seeded with the run's seed.
#[derive(Debug, Clone)]
pub struct SeededNoise(ChaCha8Rng);

impl SeededNoise {
    /// The source for `seed`.
    pub fn new(seed: u64) -> Self {
        SeededNoise(ChaCha8Rng::seed_from_u64(seed))
    }
}

impl NoiseSource for SeededNoise {
    fn fill(&mut self, mut out: ArrayViewMut3<f64>) {
        let draws = Array3::random_using(out.raw_dim(), StandardNormal, &mut self.0);
        out.assign(&draws);
    }
}

/// Replays recorded draws, in order; see [`Recorder`] to record them.
#[derive(Debug, Clone, Default)]
pub struct RecordedNoise {
    draws: Vec<f64>,
    next: usize,
}

impl RecordedNoise {
    /// A source that hands out `draws` in order.
    pub fn new(draws: Vec<f64>) -> Self {
        RecordedNoise { draws, next: 0 }
    }

    /// Draws not handed out yet.
    pub fn remaining(&self) -> usize {
        self.draws.len() - self.next
    }
}

impl NoiseSource for RecordedNoise {
    /// # Panics
    /// When the recording runs out: a replay that needs more draws than were recorded
    /// is a different run, not this one.
    fn fill(&mut self, mut out: ArrayViewMut3<f64>) {
        let n = out.len();
        assert!(self.remaining() >= n, "the recorded noise ran out ({} left, {n} asked)", self.remaining());
        out.iter_mut().zip(&self.draws[self.next..]).for_each(|(x, &d)| *x = d);
        self.next += n;
    }
}

/// Wraps a source and keeps a copy of everything it hands out.
#[derive(Debug, Clone)]
pub struct Recorder<S> {
    inner: S,
    /// Every draw so far, in order.
    pub draws: Vec<f64>,
}

impl<S: NoiseSource> Recorder<S> {
    /// Records what `inner` produces.
    pub fn new(inner: S) -> Self {
        Recorder { inner, draws: Vec::new() }
    }
}

impl<S: NoiseSource> NoiseSource for Recorder<S> {
    fn fill(&mut self, mut out: ArrayViewMut3<f64>) {
        self.inner.fill(out.view_mut());
        self.draws.extend(out.iter());
    }
}
