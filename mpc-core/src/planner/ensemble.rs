//! Planning over what the model does not know: each candidate sequence is scored
//! through K member models whose parameters span the uncertainty, and the K costs are
//! combined by a risk measure. The members live in [`crate::Sim`] (built once, rolled
//! out over the same worker threads), so [`crate::plan`] and its methods do not change.

use std::fmt;
use std::str::FromStr;

use crate::error::{Error, Result};

/// How the K member costs of one candidate become its one cost.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Risk {
    /// The mean over the members: good on average.
    #[default]
    Mean,
    /// The worst member: good in every member.
    Worst,
    /// The mean of the worst `alpha` share of members (at least one), `alpha` in (0, 1]:
    /// between the two (`cvar:1` is the mean).
    Cvar(f64),
}

impl Risk {
    /// `Err` unless `alpha` is in (0, 1].
    pub fn validate(&self) -> Result<()> {
        match *self {
            Risk::Cvar(alpha) if !(alpha > 0.0 && alpha <= 1.0) => {
                Err(Error::InvalidConfig(format!("the CVaR level must be in (0, 1], got {alpha}")))
            }
            _ => Ok(()),
        }
    }

    /// The combined cost of one candidate's member costs (sorted in place). One member's
    /// cost is returned as it is, so an ensemble of one plans exactly as a single model.
    pub fn combine(&self, costs: &mut [f64]) -> f64 {
        if costs.len() == 1 {
            return costs[0];
        }
        costs.sort_by(|a, b| b.total_cmp(a)); // worst first
        let worst = match *self {
            Risk::Mean => costs.len(),
            Risk::Worst => 1,
            Risk::Cvar(alpha) => ((alpha * costs.len() as f64).ceil() as usize).clamp(1, costs.len()),
        };
        costs[..worst].iter().sum::<f64>() / worst as f64
    }
}

impl fmt::Display for Risk {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Risk::Mean => f.write_str("mean"),
            Risk::Worst => f.write_str("worst"),
            Risk::Cvar(alpha) => write!(f, "cvar:{alpha}"),
        }
    }
}

impl FromStr for Risk {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let risk = match s {
            "mean" => Risk::Mean,
            "worst" => Risk::Worst,
            _ => match s.strip_prefix("cvar:").map(str::parse::<f64>) {
                Some(Ok(alpha)) => Risk::Cvar(alpha),
                _ => {
                    return Err(Error::InvalidConfig(format!(
                        "unknown risk measure `{s}` (expected mean, worst or cvar:ALPHA)"
                    )))
                }
            },
        };
        risk.validate()?;
        Ok(risk)
    }
}

/// `k` factors spread evenly from `lo` to `hi` (both included; one member sits at `lo`).
pub fn member_factors(lo: f64, hi: f64, k: usize) -> Result<Vec<f64>> {
    if k == 0 {
        return Err(Error::InvalidConfig("an ensemble needs at least one member".into()));
    }
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo <= hi) {
        return Err(Error::InvalidConfig(format!("the range {lo}..{hi} must be finite, > 0 and not inverted")));
    }
    Ok((0..k).map(|j| if k == 1 { lo } else { lo + (hi - lo) * j as f64 / (k - 1) as f64 }).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn risk_measures_combine_as_named() {
        let costs = [1.0, 4.0, 2.0, 3.0];
        assert_eq!(Risk::Mean.combine(&mut costs.clone()), 2.5);
        assert_eq!(Risk::Worst.combine(&mut costs.clone()), 4.0);
        assert_eq!(Risk::Cvar(0.5).combine(&mut costs.clone()), 3.5);
        assert_eq!(Risk::Cvar(1.0).combine(&mut costs.clone()), 2.5);
        assert_eq!(Risk::Cvar(0.01).combine(&mut costs.clone()), 4.0);
        assert_eq!(Risk::Worst.combine(&mut [0.1 + 0.2]), 0.1 + 0.2);
        assert_eq!(Risk::Mean.combine(&mut [1.0, f64::INFINITY]), f64::INFINITY);
        assert_eq!("cvar:0.25".parse::<Risk>().unwrap(), Risk::Cvar(0.25));
        for bad in ["cvar:0", "cvar:1.5", "cvar:x", "max", "cvar:NaN"] {
            assert!(bad.parse::<Risk>().is_err(), "{bad}");
        }
        assert_eq!(member_factors(0.5, 2.0, 4).unwrap(), vec![0.5, 1.0, 1.5, 2.0]);
        assert!(member_factors(2.0, 0.5, 3).is_err() && member_factors(0.5, 2.0, 0).is_err());
        assert!(member_factors(0.0, 2.0, 3).is_err());
    }
}
