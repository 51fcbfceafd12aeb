//! The task file as TOML spells it: plain serde types, every table closed to unknown
//! keys, every value that can be wrong carrying where it was written. Nothing here is
//! checked against a model; `load.rs` does that.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

/// The whole file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTaskFile {
    pub name: Option<Spanned<String>>,
    pub description: Option<String>,
    pub model: Spanned<String>,
    pub frame_skip: Spanned<i64>,
    pub steps: Spanned<i64>,
    pub start: Option<Spanned<RawStart>>,
    #[serde(default)]
    pub planner: BTreeMap<String, Spanned<toml::Value>>,
    pub cost: Spanned<Vec<Spanned<RawTerm>>>,
    pub progress: Spanned<RawProgress>,
    pub success: Option<Spanned<RawSuccess>>,
    #[serde(default)]
    pub goal: BTreeMap<String, Spanned<RawGoal>>,
    #[serde(default)]
    pub gait: BTreeMap<String, Spanned<RawGait>>,
    #[serde(default)]
    pub push: Vec<Spanned<RawPush>>,
}

/// `[start]`: a keyframe by name, or positions, velocities and the controls held at the
/// start (the model's own where left out; zero controls).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawStart {
    pub keyframe: Option<Spanned<String>>,
    pub qpos: Option<Spanned<Vec<f64>>>,
    pub qvel: Option<Spanned<Vec<f64>>>,
    pub ctrl: Option<Spanned<Vec<f64>>>,
}

/// A quantity read from the engine by name: exactly one of the sources, a `quantity` for
/// a body, site, joint, goal or gait, and optionally the components to keep.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawQuantity {
    pub sensor: Option<Spanned<String>>,
    pub body: Option<Spanned<String>>,
    pub site: Option<Spanned<String>>,
    pub joint: Option<Spanned<String>>,
    pub goal: Option<Spanned<String>>,
    pub gait: Option<Spanned<String>>,
    pub control: Option<Spanned<bool>>,
    pub quantity: Option<Spanned<String>>,
    pub index: Option<Spanned<RawIndex>>,
}

/// `index = 2` or `index = [0, 1]`.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum RawIndex {
    One(i64),
    Many(Vec<i64>),
}

/// A target: a number, an array of numbers, or a quantity table (read as the file's own
/// tables are, so its names keep their lines).
#[derive(Debug)]
pub enum RawTarget {
    Numbers(Vec<f64>),
    Quantity(Box<RawQuantity>),
}

impl<'de> Deserialize<'de> for RawTarget {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = RawTarget;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number, an array of numbers or a quantity table")
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<RawTarget, E> {
                Ok(RawTarget::Numbers(vec![v]))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<RawTarget, E> {
                Ok(RawTarget::Numbers(vec![v as f64]))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<RawTarget, E> {
                Ok(RawTarget::Numbers(vec![v as f64]))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<RawTarget, A::Error> {
                let mut out = Vec::new();
                while let Some(x) = seq.next_element::<f64>()? {
                    out.push(x);
                }
                Ok(RawTarget::Numbers(out))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<RawTarget, A::Error> {
                RawQuantity::deserialize(serde::de::value::MapAccessDeserializer::new(map))
                    .map(|q| RawTarget::Quantity(Box::new(q)))
            }
        }
        deserializer.deserialize_any(Visitor)
    }
}

/// One `[[cost]]` term: `weight * norm(residual - target)`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTerm {
    pub name: Option<String>,
    pub residual: Spanned<RawQuantity>,
    pub target: Option<Spanned<RawTarget>>,
    pub only: Option<Spanned<String>>,
    pub norm: Option<Spanned<String>>,
    pub p: Option<Spanned<f64>>,
    pub weight: Spanned<f64>,
}

/// `[progress]`: the scalar readout every realised step records, and its threshold.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawProgress {
    pub name: Option<String>,
    pub residual: Spanned<RawQuantity>,
    pub target: Option<Spanned<RawTarget>>,
    pub threshold: Spanned<f64>,
}

/// `[success]`: the rule on the progress readout, and any extra checks.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSuccess {
    pub rule: Option<Spanned<String>>,
    pub at: Option<Spanned<Vec<f64>>>,
    #[serde(default)]
    pub floor: Vec<Spanned<RawFloor>>,
    #[serde(default)]
    pub mean: Vec<Spanned<RawMean>>,
}

/// `[[success.floor]]`: a scalar quantity that must stay at or above `min` on every step.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFloor {
    pub residual: Spanned<RawQuantity>,
    pub min: Spanned<f64>,
}

/// `[[success.mean]]`: a scalar quantity's mean over the episode's last `seconds`,
/// within `tolerance` of `target`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMean {
    pub residual: Spanned<RawQuantity>,
    pub seconds: Spanned<f64>,
    pub target: Spanned<f64>,
    pub tolerance: Spanned<f64>,
}

/// `[goal.NAME]`: a goal the task moves through time, and the mocap body that shows it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGoal {
    pub mocap: Option<Spanned<String>>,
    pub waypoints: Spanned<Vec<Spanned<RawWaypoint>>>,
    /// Whether the planner's rollouts see a waypoint before its time (default `true`).
    #[serde(default = "yes")]
    pub preview: bool,
}

fn yes() -> bool {
    true
}

/// One waypoint: from time `at` on, the goal is at `position`, facing `heading` degrees
/// (counter-clockwise from +x, about +z).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawWaypoint {
    pub at: Spanned<f64>,
    pub position: Spanned<Vec<f64>>,
    #[serde(default)]
    pub heading: f64,
}

/// `[gait.NAME]`: a phase clock for the feet (`gait.rs`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGait {
    pub cadence: Spanned<f64>,
    pub duty: Spanned<f64>,
    pub amplitude: Spanned<f64>,
    #[serde(default)]
    pub ground: f64,
    pub phases: Spanned<Vec<f64>>,
}

/// `[[push]]`: a force on a body of the world (never the planner's model) for a while.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPush {
    pub body: Spanned<String>,
    pub at: Spanned<f64>,
    pub duration: Spanned<f64>,
    pub force: Spanned<Vec<f64>>,
}
