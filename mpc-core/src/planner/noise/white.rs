//! The default source: seeded ChaCha, white; and a recorder and a replayer of any
//! source's draws, to replay another run exactly.

use ndarray::{Array3, ArrayViewMut3};
use ndarray_rand::rand_distr::StandardNormal;
use ndarray_rand::RandomExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::planner::noise::source::NoiseSource;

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
