//! Time-correlated noise (iCEM's "colored" noise): along each sampled sequence the power
//! spectrum falls as 1/f^beta, so a plan drifts smoothly instead of chattering step to
//! step. beta 0 is white, 1 pink, 2 red (Brownian-like). Each draw is still standard
//! normal at every step; only its neighbours in time are no longer independent.

use std::sync::Arc;

use ndarray::ArrayViewMut3;
use ndarray_rand::rand_distr::StandardNormal;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};

use crate::planner::noise::source::NoiseSource;

/// Power-law noise along axis 1 (time) of each `(N, T, nu)` block, by the method of
/// Timmer and Koenig: Gaussian Fourier coefficients scaled by f^(-beta/2), transformed
/// back to time. Seeded ChaCha8, and the scalar FFT, so the same seed gives the same
/// bits on any x86-64 machine and for any thread count.
#[derive(Clone)]
pub struct ColoredNoise {
    rng: ChaCha8Rng,
    beta: f64,
    /// The inverse FFT for the last block length asked for, with its amplitudes and scale.
    plan: Option<Spectrum>,
}

#[derive(Clone)]
struct Spectrum {
    len: usize,
    fft: Arc<dyn Fft<f64>>,
    /// The amplitude of each frequency k = 0..=len/2: max(k, 1)/len to the power -beta/2.
    amplitude: Vec<f64>,
    /// 1 / (the std of one time step), so the output is standard normal at every step.
    scale: f64,
}

impl std::fmt::Debug for ColoredNoise {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ColoredNoise").field("beta", &self.beta).finish_non_exhaustive()
    }
}

impl ColoredNoise {
    /// The source for `seed` with spectrum 1/f^`beta`.
    pub fn new(seed: u64, beta: f64) -> Self {
        ColoredNoise { rng: ChaCha8Rng::seed_from_u64(seed), beta, plan: None }
    }

    fn spectrum(&mut self, len: usize) -> &Spectrum {
        if self.plan.as_ref().is_none_or(|p| p.len != len) {
            let fft = FftPlannerScalar::new().plan_fft_inverse(len);
            // The lowest frequency stands in for f = 0, so the mean level is not infinite.
            let amplitude: Vec<f64> =
                (0..=len / 2).map(|k| (k.max(1) as f64 / len as f64).powf(-self.beta / 2.0)).collect();
            // A step's variance, summed over the (Hermitian) coefficients: k = 0 and the
            // Nyquist term are real with variance 2 a^2; the others count twice, each 2 a^2.
            let variance: f64 = (0..=len / 2)
                .map(|k| {
                    let a2 = amplitude[k] * amplitude[k];
                    if k == 0 || 2 * k == len {
                        2.0 * a2
                    } else {
                        4.0 * a2
                    }
                })
                .sum::<f64>()
                / (len * len) as f64;
            self.plan = Some(Spectrum { len, fft, amplitude, scale: 1.0 / variance.sqrt() });
        }
        self.plan.as_ref().expect("just made")
    }
}

impl NoiseSource for ColoredNoise {
    fn fill(&mut self, mut out: ArrayViewMut3<f64>) {
        let (n, len, nu) = out.dim();
        if len == 0 {
            return;
        }
        let spectrum = self.spectrum(len).clone();
        let mut buffer = vec![Complex::new(0.0, 0.0); len];
        for i in 0..n {
            for u in 0..nu {
                for (k, &a) in spectrum.amplitude.iter().enumerate() {
                    let (re, im): (f64, f64) = (self.rng.sample(StandardNormal), self.rng.sample(StandardNormal));
                    // k = 0 and the Nyquist term must be real: all their variance goes to the real part
                    buffer[k] = if k == 0 || 2 * k == len {
                        Complex::new(a * re * std::f64::consts::SQRT_2, 0.0)
                    } else {
                        Complex::new(a * re, a * im)
                    };
                }
                for k in 1..len.div_ceil(2) {
                    buffer[len - k] = buffer[k].conj(); // Hermitian: the series comes back real
                }
                spectrum.fft.process(&mut buffer);
                let scale = spectrum.scale / len as f64;
                for (t, c) in buffer.iter().enumerate() {
                    out[[i, t, u]] = c.re * scale;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ndarray::Array3;

    fn block(beta: f64, seed: u64, n: usize, len: usize) -> Array3<f64> {
        let mut out = Array3::zeros((n, len, 1));
        ColoredNoise::new(seed, beta).fill(out.view_mut());
        out
    }

    /// Mean over sequences of the lag-1 correlation, and the per-step variance.
    fn stats(x: &Array3<f64>) -> (f64, f64) {
        let (n, len, _) = x.dim();
        let var = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
        let lag1 = (0..n).flat_map(|i| (1..len).map(move |t| (i, t))).map(|(i, t)| x[[i, t, 0]] * x[[i, t - 1, 0]]);
        (lag1.sum::<f64>() / (n * (len - 1)) as f64 / var, var)
    }

    #[test]
    fn every_step_is_standard_normal_and_beta_sets_the_smoothness() {
        let (white_lag, white_var) = stats(&block(0.0, 1, 4000, 25));
        let (red_lag, red_var) = stats(&block(2.0, 1, 4000, 25));
        assert!((white_var - 1.0).abs() < 0.03 && (red_var - 1.0).abs() < 0.05, "{white_var} {red_var}");
        assert!(white_lag.abs() < 0.03, "white noise is uncorrelated in time: {white_lag}");
        assert!(red_lag > 0.8, "beta 2 is smooth: {red_lag}");
        let (pink_lag, _) = stats(&block(1.0, 1, 4000, 25));
        assert!(white_lag < pink_lag && pink_lag < red_lag, "{white_lag} {pink_lag} {red_lag}");
    }

    #[test]
    fn the_same_seed_gives_the_same_bits_and_any_length_works() {
        assert_eq!(block(2.0, 7, 3, 25), block(2.0, 7, 3, 25));
        assert_ne!(block(2.0, 7, 3, 25), block(2.0, 8, 3, 25));
        for len in [1, 2, 3, 4, 5, 16, 40] {
            let x = block(2.5, 3, 2, len);
            assert!(x.iter().all(|v| v.is_finite()), "{len}");
        }
    }
}
