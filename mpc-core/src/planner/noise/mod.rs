//! Where the planner's randomness comes from: a source of standard-normal draws.
//!
//! - `source.rs`: the [`NoiseSource`] trait; a caller can plug in its own;
//! - `white.rs`: the default, seeded ChaCha, white ([`SeededNoise`]), and
//!   [`RecordedNoise`] / [`Recorder`] to replay another run's draws exactly;
//! - `colored.rs`: [`ColoredNoise`], correlated in time;
//! - `kind.rs`: [`NoiseKind`], which seeded source a run draws from, by name.

pub mod colored;
pub mod kind;
pub mod source;
pub mod white;

pub use colored::ColoredNoise;
pub use kind::NoiseKind;
pub use source::NoiseSource;
pub use white::{RecordedNoise, Recorder, SeededNoise};
