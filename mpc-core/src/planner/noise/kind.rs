//! Which seeded source a run draws from, by name: the chapter's white noise, or colored.

use std::str::FromStr;

use crate::error::{Error, Result};
use crate::named::parse_named;
use crate::planner::noise::colored::ColoredNoise;
use crate::planner::noise::source::NoiseSource;
use crate::planner::noise::white::SeededNoise;

/// Which seeded source [`crate::run_mpc`] draws from (`PlannerConfig::noise`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, strum::IntoStaticStr, strum::VariantArray, strum::Display)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[strum(serialize_all = "kebab-case")]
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
        self.into()
    }

    /// The source of this kind for `seed` (`beta` is the colored spectrum's exponent).
    pub fn seeded(self, seed: u64, beta: f64) -> Box<dyn NoiseSource + Send> {
        match self {
            NoiseKind::White => Box::new(SeededNoise::new(seed)),
            NoiseKind::Colored => Box::new(ColoredNoise::new(seed, beta)),
        }
    }
}

impl FromStr for NoiseKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        parse_named(s, "noise")
    }
}
