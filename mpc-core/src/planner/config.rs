//! The planner's settings: the chapter's defaults, and validation before any work.

use std::str::FromStr;

use crate::error::{Error, Result};
use crate::named::parse_named;
use crate::planner::noise::kind::NoiseKind;
use crate::planner::spline::{Interp, Spline};

/// How the scores update the sampling distribution: the one place CEM and MPPI differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, strum::IntoStaticStr, strum::VariantArray, strum::Display)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[strum(serialize_all = "kebab-case")]
pub enum Method {
    /// Cross-entropy method: refit a Gaussian to the elite fraction.
    #[default]
    Cem,
    /// Model-predictive path integral: softmax-weighted mean of every sample.
    Mppi,
    /// Predictive sampling (MJPC's default): the un-noised mean is one candidate; the best wins.
    Ps,
}

impl Method {
    /// The lower-case name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

impl FromStr for Method {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        parse_named(s, "method")
    }
}

/// What [`PlannerConfig::init_std`] is measured in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, strum::IntoStaticStr, strum::VariantArray, strum::Display)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[strum(serialize_all = "kebab-case")]
pub enum StdScale {
    /// In each actuator's own units, the same for all (the chapter's).
    #[default]
    Uniform,
    /// As a share of each actuator's half `ctrlrange`, as MJPC scales its sampling noise:
    /// a robot whose motors span +-18 to +-300 N m samples each in proportion. An
    /// actuator without a range keeps `init_std` as it is.
    CtrlRange,
}

impl StdScale {
    /// The name used on the command line, in task files and in JSON.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

impl FromStr for StdScale {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        parse_named(s, "std scale")
    }
}

/// How the gradient step ([`PlannerConfig::gradient_iters`]) differentiates the model
/// and the cost.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, strum::IntoStaticStr, strum::VariantArray, strum::Display)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[strum(serialize_all = "kebab-case")]
pub enum Derivatives {
    /// Finite differences through the task's whole control step, a restore a column,
    /// and of the cost's number itself (1 + 2 nz + nz (nz - 1) / 2 evaluations): the
    /// gradient step every row measured before 2026-12-20 used.
    #[default]
    TaskStep,
    /// MuJoCo's own (`mjd_transitionFD` on every physics step, chained), and the cost by
    /// Gauss-Newton on its residuals where the task gives them (a task file does); about
    /// 12 times less work a horizon step on the Go1.
    Mujoco,
}

impl Derivatives {
    /// The name used on the command line, in task files and in JSON.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

impl FromStr for Derivatives {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        parse_named(s, "derivatives")
    }
}

/// The largest number of actions (N x H x nu) one iteration may sample: 2^24 f64s is
/// 128 MiB per array (the planner holds a few). Past it, the configuration is rejected
/// before anything is allocated.
pub const MAX_SAMPLED_ACTIONS: usize = 1 << 24;

/// The largest spectrum exponent colored noise takes (beta 2 is red; 5 is already a
/// near-constant offset per sequence).
pub const MAX_BETA: f64 = 5.0;

/// Settings of [`crate::plan`]. `Default` gives the chapter's configuration; the
/// settings after `temperature` are opt-in and off by default (see [`crate::Preset`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerConfig {
    /// How the scores update the sampling distribution.
    pub method: Method,
    /// Look-ahead H, in control steps.
    pub horizon: usize,
    /// Sequences N sampled per iteration.
    pub samples: usize,
    /// Refinement iterations per control step.
    pub iters: usize,
    /// Sampling std at the start of every plan call.
    pub init_std: f64,
    /// CEM: share of the samples kept as elites; n_elite = max(1, floor(elite_frac x N)).
    pub elite_frac: f64,
    /// MPPI: softmax temperature; lower is greedier.
    pub temperature: f64,
    /// Where [`crate::run_mpc`]'s draws come from: white (the chapter's), or colored.
    pub noise: NoiseKind,
    /// Colored noise: the spectrum falls as 1/f^beta, beta in [0, 5]; 0 is white, 2 red.
    pub beta: f64,
    /// Share of the elites (the `n_elite` best) carried into the next iteration and,
    /// shifted one step, into the next control step, in [0, 1]; 0 keeps none.
    pub keep_elites: f64,
    /// Always evaluate the warm-started mean itself as one candidate (PS always does).
    pub nominal: bool,
    /// Knots per sequence over the horizon; 0 is one value per step, the chapter's.
    pub knots: usize,
    /// How the actions between knots are filled in.
    pub interp: Interp,
    /// iLQR iterations on the sampled plan after the sampling ones ([`crate::planner::ilqr`]);
    /// 0 samples only, the chapter's.
    pub gradient_iters: usize,
    /// When plans take time ([`crate::control::latency`], [`crate::control::realtime`]): plan from the
    /// state the world will be in when the plan is first used, predicted through the
    /// model with the actions the world applies meanwhile, instead of from the measured
    /// state. No effect in a lock-step run.
    pub compensate_latency: bool,
    /// What `init_std` is measured in: the actuators' own units, or a share of each
    /// one's half range.
    pub std_scale: StdScale,
    /// How the gradient step differentiates: through the task's step, or MuJoCo's own.
    pub derivatives: Derivatives,
    /// The gradient step linearises the dynamics at every `derivative_skip + 1`-th
    /// horizon step and at the last, and draws straight lines between them (MJPC's
    /// `derivative_skip`); the cost is still fitted at every step. 0, every step, the
    /// default.
    pub derivative_skip: usize,
    /// The gradient step's line search tries this many step lengths at once, each its
    /// own rollout on the planner's threads, and keeps the longest that lowers the cost:
    /// the same plan for any batch, in fewer rounds and up to `batch - 1` more rollouts
    /// a round. 1, one after the other, the default.
    pub line_search_batch: usize,
    /// Every fifth sample (MJPC's 20%: samples 4, 9, 14, ...) is drawn at this std
    /// instead of `init_std`, in the same units and in every iteration, as MJPC's
    /// sampler mixes a second exploration width into its draws: narrow draws to hold a
    /// pose, a few wide ones to recover. 0, every sample at `init_std`, the default.
    pub wide_std: f64,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        PlannerConfig {
            method: Method::Cem,
            horizon: 25,
            samples: 64,
            iters: 2,
            init_std: 1.0,
            elite_frac: 0.1,
            temperature: 0.25,
            noise: NoiseKind::White,
            beta: 2.0,
            keep_elites: 0.0,
            nominal: false,
            knots: 0,
            interp: Interp::Linear,
            gradient_iters: 0,
            compensate_latency: false,
            std_scale: StdScale::Uniform,
            derivatives: Derivatives::TaskStep,
            derivative_skip: 0,
            line_search_batch: 1,
            wide_std: 0.0,
        }
    }
}

impl PlannerConfig {
    /// Checks every setting; the first one out of range is named in the error.
    pub fn validate(&self) -> Result<()> {
        let bad = |msg: String| Err(Error::InvalidConfig(msg));
        if self.horizon == 0 {
            return bad("horizon must be at least 1".into());
        }
        if self.samples == 0 {
            return bad("samples must be at least 1".into());
        }
        if self.iters == 0 {
            return bad("iters must be at least 1".into());
        }
        if !(self.init_std.is_finite() && self.init_std >= 0.0) {
            return bad(format!("init_std must be finite and >= 0, got {}", self.init_std));
        }
        if !(self.wide_std.is_finite() && self.wide_std >= 0.0) {
            return bad(format!("wide_std must be finite and >= 0, got {}", self.wide_std));
        }
        if !(self.elite_frac > 0.0 && self.elite_frac <= 1.0) {
            return bad(format!("elite_frac must be in (0, 1], got {}", self.elite_frac));
        }
        if !(self.temperature.is_finite() && self.temperature > 0.0) {
            return bad(format!("temperature must be finite and > 0, got {}", self.temperature));
        }
        if !(0.0..=MAX_BETA).contains(&self.beta) {
            return bad(format!("beta must be in [0, {MAX_BETA}], got {}", self.beta));
        }
        if !(0.0..=1.0).contains(&self.keep_elites) {
            return bad(format!("keep_elites must be in [0, 1], got {}", self.keep_elites));
        }
        if self.line_search_batch == 0 {
            return bad("line_search_batch must be at least 1".into());
        }
        self.spline()?;
        match self.samples.checked_mul(self.horizon) {
            Some(actions) if actions <= MAX_SAMPLED_ACTIONS => Ok(()),
            _ => bad(format!(
                "samples x horizon = {} x {} is too large (at most {MAX_SAMPLED_ACTIONS} actions per iteration)",
                self.samples, self.horizon
            )),
        }
    }

    /// [`PlannerConfig::validate`], and the arrays for a model with `nu` actuators and
    /// `nq` coordinates fit: N x H x max(nu, nq) at most [`MAX_SAMPLED_ACTIONS`].
    pub fn validate_for(&self, nu: usize, nq: usize) -> Result<()> {
        self.validate()?;
        let (n, h, width) = (self.samples, self.horizon, nu.max(nq));
        match n.checked_mul(h).and_then(|a| a.checked_mul(width)) {
            Some(size) if size <= MAX_SAMPLED_ACTIONS => Ok(()),
            _ => Err(Error::InvalidConfig(format!(
                "samples x horizon x max(nu, nq) = {n} x {h} x {width} is too large (at most {MAX_SAMPLED_ACTIONS})"
            ))),
        }
    }

    /// Number of elites CEM keeps: max(1, floor(elite_frac x N)).
    pub fn n_elite(&self) -> usize {
        ((self.elite_frac * self.samples as f64).floor() as usize).clamp(1, self.samples)
    }

    /// Whether the un-noised mean is always one of the candidates (sample 0).
    pub fn uses_nominal(&self) -> bool {
        self.nominal || self.method == Method::Ps
    }

    /// Number of elites carried over: ceil(keep_elites x n_elite), so any share keeps at
    /// least one, and at most what leaves one sample (besides the nominal) freshly drawn.
    pub fn n_kept(&self) -> usize {
        let wanted = (self.keep_elites * self.n_elite() as f64).ceil() as usize;
        wanted.min(self.samples.saturating_sub(1 + usize::from(self.uses_nominal())))
    }

    /// The map from a sequence's knots to its actions; one knot per step when `knots` is 0.
    pub fn spline(&self) -> Result<Spline> {
        match self.knots {
            0 => Ok(Spline::every_step()),
            k => Spline::new(k, self.interp, self.horizon),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_chapters_and_valid() {
        let c = PlannerConfig::default();
        assert_eq!((c.horizon, c.samples, c.iters), (25, 64, 2));
        assert_eq!(c.n_elite(), 6);
        c.validate().unwrap();
    }

    #[test]
    fn out_of_range_settings_are_rejected() {
        let base = PlannerConfig::default();
        let cases = [
            PlannerConfig { horizon: 0, ..base.clone() },
            PlannerConfig { samples: 0, ..base.clone() },
            PlannerConfig { iters: 0, ..base.clone() },
            PlannerConfig { init_std: f64::NAN, ..base.clone() },
            PlannerConfig { init_std: -1.0, ..base.clone() },
            PlannerConfig { elite_frac: 0.0, ..base.clone() },
            PlannerConfig { elite_frac: 1.5, ..base.clone() },
            PlannerConfig { temperature: 0.0, ..base.clone() },
            PlannerConfig { samples: usize::MAX, ..base.clone() },
            PlannerConfig { beta: -0.5, ..base.clone() },
            PlannerConfig { beta: f64::NAN, ..base.clone() },
            PlannerConfig { keep_elites: 1.5, ..base.clone() },
            PlannerConfig { keep_elites: f64::NAN, ..base.clone() },
            PlannerConfig { knots: 26, ..base.clone() },
            PlannerConfig { knots: 1, interp: Interp::Linear, ..base.clone() },
        ];
        for c in cases {
            assert!(matches!(c.validate(), Err(Error::InvalidConfig(_))), "{c:?}");
        }
    }

    #[test]
    fn kept_elites_leave_one_fresh_sample() {
        let c = PlannerConfig { samples: 64, keep_elites: 0.3, ..Default::default() };
        assert_eq!(c.n_kept(), 2); // ceil(0.3 x 6)
        assert_eq!(PlannerConfig { keep_elites: 0.01, ..c.clone() }.n_kept(), 1);
        assert_eq!(PlannerConfig { keep_elites: 0.0, ..c.clone() }.n_kept(), 0);
        let small = PlannerConfig { samples: 2, keep_elites: 1.0, nominal: true, ..c.clone() };
        assert_eq!(small.n_kept(), 0, "nominal + kept would leave no fresh sample");
        assert_eq!(PlannerConfig { nominal: false, ..small }.n_kept(), 1);
    }

    #[test]
    fn n_elite_is_at_least_one() {
        let c = PlannerConfig { samples: 3, elite_frac: 0.1, ..Default::default() };
        assert_eq!(c.n_elite(), 1);
    }
}
