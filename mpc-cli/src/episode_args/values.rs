//! The values the CLI's own flags take (the planner's settings name theirs in mpc-core:
//! [`mpc_core::PlannerSettings`]): the parameters `--model-error`, `--ensemble` and
//! `--identify` name, `--break`, `--device`, `--estimate`, and the parsers of the flags whose
//! values have a shape of their own (NAME=FACTOR, NAME=LO..HI, LO..HI, a risk measure).

use clap::ValueEnum;

/// A parameter `--model-error` can scale in the planner's model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelError {
    PoleMass,
    PoleLength,
    CartMass,
    Gear,
    Damping,
}

impl ModelError {
    /// The flag's name for it.
    pub fn name(self) -> &'static str {
        match self {
            ModelError::PoleMass => "pole-mass",
            ModelError::PoleLength => "pole-length",
            ModelError::CartMass => "cart-mass",
            ModelError::Gear => "gear",
            ModelError::Damping => "damping",
        }
    }
}

pub(super) fn parse_model_error(s: &str) -> Result<(ModelError, f64), String> {
    let (name, factor) = s.split_once('=').ok_or("expected NAME=FACTOR, e.g. pole-mass=2")?;
    let name = ModelError::from_str(name, false)
        .map_err(|_| format!("unknown parameter `{name}` (pole-mass, pole-length, cart-mass, gear, damping)"))?;
    let factor: f64 = factor.parse().map_err(|e| format!("`{factor}` is not a factor: {e}"))?;
    if !(factor.is_finite() && factor > 0.0) {
        return Err(format!("the factor must be finite and > 0, got {factor}"));
    }
    Ok((name, factor))
}

pub(super) fn parse_ensemble(s: &str) -> Result<(ModelError, f64, f64), String> {
    let (name, range) = s.split_once('=').ok_or("expected NAME=LO..HI, e.g. pole-length=0.5..2")?;
    let name = ModelError::from_str(name, false)
        .map_err(|_| format!("unknown parameter `{name}` (pole-mass, pole-length, cart-mass, gear, damping)"))?;
    let (lo, hi) = parse_range(range)?;
    Ok((name, lo, hi))
}

pub(super) fn parse_range(range: &str) -> Result<(f64, f64), String> {
    let (lo, hi) = range.split_once("..").ok_or_else(|| format!("`{range}` is not a range LO..HI"))?;
    let num = |t: &str| t.parse::<f64>().map_err(|e| format!("`{t}` is not a factor: {e}"));
    let (lo, hi) = (num(lo)?, num(hi)?);
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0) {
        return Err(format!("the range {lo}..{hi} must be finite, > 0 and not inverted"));
    }
    if lo > hi {
        return Err(format!("the range {lo}..{hi} is inverted"));
    }
    Ok((lo, hi))
}

pub(super) fn parse_risk(s: &str) -> Result<mpc_core::Risk, String> {
    s.parse().map_err(|e: mpc_core::Error| e.to_string())
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Break {
    Horizon,
    Samples,
}

impl Break {
    pub fn name(self) -> &'static str {
        match self {
            Break::Horizon => "horizon",
            Break::Samples => "samples",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Device {
    Cpu,
}

/// What the planner plans from under `--estimate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EstimateArg {
    /// The state estimator's estimate from the noisy readings (an extended Kalman filter).
    Filter,
    /// The noisy readings themselves taken as the state (a jointpos and jointvel sensor each coordinate).
    Readings,
}

impl EstimateArg {
    /// The name in the JSON.
    pub fn name(self) -> &'static str {
        match self {
            EstimateArg::Filter => "filter",
            EstimateArg::Readings => "readings",
        }
    }
}
