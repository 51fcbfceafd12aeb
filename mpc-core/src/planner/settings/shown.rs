//! The planner's settings as a run's report shows them (the CLI's `--json`, Python's
//! dicts): under their JSON names (snake_case), in the report's order, the preset among
//! them ([`PlannerConfig::shown`] lists them).
//!
//! [`PlannerConfig::shown`]: crate::planner::config::PlannerConfig::shown A setting added after the chapter's (`opt_in` below) appears only when it is not
//! at its default, so that every earlier run's JSON keeps its bytes.

use serde::ser::{Serialize, SerializeMap, Serializer};

/// A setting's value.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(untagged)]
pub enum Shown {
    /// A whole number.
    Count(usize),
    /// A number.
    Number(f64),
    /// On or off.
    Flag(bool),
    /// One of a setting's names (`ctrl-range`).
    Name(&'static str),
    /// No preset.
    Nothing,
}

impl std::fmt::Display for Shown {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Shown::Count(n) => write!(f, "{n}"),
            Shown::Number(x) => write!(f, "{x}"),
            Shown::Flag(b) => write!(f, "{b}"),
            Shown::Name(s) => f.write_str(s),
            Shown::Nothing => f.write_str("none"),
        }
    }
}

/// One setting of a report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShownSetting {
    /// Its JSON name: `init_std`.
    pub key: &'static str,
    /// Its value.
    pub value: Shown,
    /// Whether the JSON leaves it out: an opt-in setting at its default.
    pub hidden: bool,
}

/// A run's settings, serialised as the JSON's keys in order (`#[serde(flatten)]` it).
#[derive(Debug, Clone, PartialEq)]
pub struct ShownSettings(pub Vec<ShownSetting>);

impl ShownSettings {
    /// The value of the setting named `key` (its JSON name).
    pub fn get(&self, key: &str) -> Option<Shown> {
        self.0.iter().find(|s| s.key == key).map(|s| s.value)
    }
}

impl Serialize for ShownSettings {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let shown: Vec<&ShownSetting> = self.0.iter().filter(|e| !e.hidden).collect();
        let mut map = s.serialize_map(Some(shown.len()))?;
        for e in shown {
            map.serialize_entry(e.key, &e.value)?;
        }
        map.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::config::{Derivatives, PlannerConfig};

    #[test]
    fn an_opt_in_setting_is_shown_only_off_its_default() {
        let json = |c: &PlannerConfig| serde_json_like(&c.shown(None));
        let chapter = json(&PlannerConfig::default());
        assert!(!chapter.contains("derivatives") && !chapter.contains("std_scale"), "{chapter}");
        assert!(chapter.starts_with("horizon=25 samples=64 iters=2 init_std=1 elite_frac=0.1"), "{chapter}");
        let c = PlannerConfig { derivatives: Derivatives::Mujoco, derivative_skip: 3, ..Default::default() };
        let shown = json(&c);
        assert!(shown.contains("derivatives=mujoco derivative_skip=3 compensate_latency=false"), "{shown}");
    }

    /// The shown settings as `key=value` words, in order.
    fn serde_json_like(s: &ShownSettings) -> String {
        s.0.iter().filter(|e| !e.hidden).map(|e| format!("{}={}", e.key, e.value)).collect::<Vec<_>>().join(" ")
    }
}
