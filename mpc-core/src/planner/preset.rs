//! Named bundles of planner settings: the chapter's, and the few-rollout ones measured
//! by `mpc budget` (see docs/fewer-rollouts.md).

use std::str::FromStr;

use crate::error::{Error, Result};
use crate::named::parse_named;
use crate::planner::config::{Method, PlannerConfig};
use crate::planner::noise::kind::NoiseKind;
use crate::planner::spline::Interp;

/// A named configuration; [`Preset::config`] gives it for a method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, strum::IntoStaticStr, strum::VariantArray, strum::Display)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[strum(serialize_all = "kebab-case")]
pub enum Preset {
    /// The chapter's defaults: N 64, H 25, iters 2, white noise, no memory.
    Chapter,
    /// Smooth plans: 5 linear knots over the horizon, N 4, iters 1.
    Spline,
    /// iCEM-style (Pinneri et al., CoRL 2020): colored noise (beta 1.25), the best elite
    /// kept and shifted into the next step; N 3, iters 1. (With one elite, CEM's refit
    /// mean is that elite, so `nominal` would only evaluate it twice.)
    Icem,
}

impl Preset {
    /// The lower-case name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The preset's settings for `method`.
    pub fn config(self, method: Method) -> PlannerConfig {
        self.apply(PlannerConfig { method, ..PlannerConfig::default() })
    }

    /// The preset's changes over `base` (a task's own defaults, say): the chapter's
    /// preset leaves it as it is; the others change only what they name.
    pub fn apply(self, base: PlannerConfig) -> PlannerConfig {
        let chapter = base;
        match self {
            Preset::Chapter => chapter,
            Preset::Spline => PlannerConfig { samples: 4, iters: 1, knots: 5, interp: Interp::Linear, ..chapter },
            Preset::Icem => PlannerConfig {
                samples: 3,
                iters: 1,
                noise: NoiseKind::Colored,
                beta: 1.25,
                keep_elites: 0.3,
                ..chapter
            },
        }
    }
}

impl FromStr for Preset {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        parse_named(s, "preset")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_and_the_chapters_is_the_default() {
        assert_eq!(Preset::Chapter.config(Method::Cem), PlannerConfig::default());
        for &preset in <Preset as strum::VariantArray>::VARIANTS {
            for method in [Method::Cem, Method::Mppi, Method::Ps] {
                let c = preset.config(method);
                c.validate().unwrap();
                assert_eq!(c.method, method);
            }
            assert_eq!(preset.name().parse::<Preset>().unwrap(), preset);
        }
    }
}
