//! The planner's settings as keyword arguments, named as the CLI's flags are (`--init-std`
//! is `init_std=`): the task's defaults, then the preset, then every setting given, as
//! the CLI resolves them. An unknown name or a bad value is one exception saying which.

use mpc_core::{Method, PlannerConfig, PlannerSettings, Preset, ReadSettings as _, TaskDefaults};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};

use crate::errors::{to_py, value_error};

/// Every planner setting a keyword argument takes, in the CLI's order: the method, the
/// preset, then [`PlannerSettings`]' own, snake_case (`init_std`).
pub fn planner_settings() -> Vec<String> {
    let settings = PlannerSettings::names().iter().filter(|n| **n != "method").map(|n| n.replace('-', "_"));
    ["method".to_string(), "preset".to_string()].into_iter().chain(settings).collect()
}

/// The planner's settings that keyword arguments asked for, resolved against a task's defaults.
#[derive(Debug, Clone)]
pub struct Settings {
    /// The resolved configuration, validated.
    pub config: PlannerConfig,
    /// The preset it started from, if any.
    pub preset: Option<Preset>,
}

/// A keyword argument's value as a task file would write it.
fn as_toml(key: &str, value: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    let wrong = || value_error(format!("{key}: a number, True or False, or a string, got {value}"));
    if value.is_instance_of::<PyBool>() {
        Ok(toml::Value::Boolean(value.extract()?))
    } else if value.is_instance_of::<PyInt>() {
        value
            .extract::<i64>()
            .map(toml::Value::Integer)
            .map_err(|_| value_error(format!("{key}: too large, got {value}")))
    } else if value.is_instance_of::<PyFloat>() {
        Ok(toml::Value::Float(value.extract()?))
    } else if value.is_instance_of::<PyString>() {
        Ok(toml::Value::String(value.extract()?))
    } else {
        Err(wrong())
    }
}

impl Settings {
    /// The settings `kwargs` name over `defaults` ([`TaskDefaults::planner`], as the CLI
    /// resolves its flags); `extra` are the other keyword arguments the caller takes
    /// (named in the error for an unknown one). `method` is the default method when
    /// `kwargs` names none.
    pub fn resolve(
        defaults: &TaskDefaults,
        method: Method,
        kwargs: Option<&Bound<'_, PyDict>>,
        extra: &[&str],
    ) -> PyResult<Settings> {
        let known = planner_settings();
        let (mut entries, mut preset) = (Vec::new(), None);
        for (key, value) in kwargs.into_iter().flat_map(|k| k.iter()) {
            let key: String = key.extract()?;
            if extra.contains(&key.as_str()) {
                continue;
            }
            if !known.contains(&key) {
                let mut all = known.clone();
                all.extend(extra.iter().map(|e| e.to_string()));
                return Err(PyTypeError::new_err(format!(
                    "unknown setting `{key}` (the settings: {})",
                    all.join(", ")
                )));
            }
            if key == "preset" {
                preset = match value.is_none() {
                    true => None,
                    false => Some(value.extract::<String>()?.parse::<Preset>().map_err(to_py)?),
                };
                continue;
            }
            let entry = (key.replace('_', "-"), as_toml(&key, &value)?);
            // each alone first, so that the message names the one that is wrong
            PlannerSettings::read_all([entry.clone()]).map_err(|m| value_error(format!("{key}: {m}")))?;
            entries.push(entry);
        }
        let mut given = PlannerSettings::read_all(entries).map_err(value_error)?;
        given.method.get_or_insert(method);
        let config = defaults.planner(preset, &given);
        config.validate().map_err(to_py)?;
        Ok(Settings { config, preset })
    }
}

/// `method` parsed (`cem`, `mppi` or `ps`).
pub fn method(value: &str) -> PyResult<Method> {
    value.parse().map_err(to_py)
}
