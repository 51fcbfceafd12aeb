//! The planner's settings as keyword arguments, named as the CLI's flags are (`--init-std`
//! is `init_std=`): the task's defaults, then the preset, then every setting given, as
//! the CLI resolves them. An unknown name or a bad value is one exception saying which.

use mpc_core::{Method, PlannerConfig, Preset, TaskDefaults};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict};

use crate::errors::{to_py, value_error};

/// Every planner setting a keyword argument takes, in the CLI's order.
pub const PLANNER_SETTINGS: [&str; 18] = [
    "method",
    "preset",
    "horizon",
    "samples",
    "iters",
    "init_std",
    "std_scale",
    "elite_frac",
    "temperature",
    "noise",
    "beta",
    "keep_elites",
    "nominal",
    "knots",
    "interp",
    "gradient_iters",
    "derivatives",
    "derivative_skip",
];

/// The planner's settings that keyword arguments asked for, resolved against a task's defaults.
#[derive(Debug, Clone)]
pub struct Settings {
    /// The resolved configuration, validated.
    pub config: PlannerConfig,
    /// The preset it started from, if any.
    pub preset: Option<Preset>,
}

fn count(name: &str, value: &Bound<'_, PyAny>) -> PyResult<usize> {
    if value.is_instance_of::<PyBool>() {
        return Err(value_error(format!("{name} must be a whole number >= 0, got {value}")));
    }
    value.extract::<usize>().map_err(|_| value_error(format!("{name} must be a whole number >= 0, got {value}")))
}

fn number(name: &str, value: &Bound<'_, PyAny>) -> PyResult<f64> {
    if value.is_instance_of::<PyBool>() {
        return Err(value_error(format!("{name} must be a number, got {value}")));
    }
    value.extract::<f64>().map_err(|_| value_error(format!("{name} must be a number, got {value}")))
}

fn word<T: std::str::FromStr<Err = mpc_core::Error>>(name: &str, value: &Bound<'_, PyAny>) -> PyResult<T> {
    let text: String = value.extract().map_err(|_| value_error(format!("{name} must be a string, got {value}")))?;
    text.parse().map_err(to_py)
}

/// `method` parsed (`cem`, `mppi` or `ps`).
pub fn method(value: &str) -> PyResult<Method> {
    value.parse().map_err(to_py)
}

impl Settings {
    /// The settings `kwargs` name over `defaults`; `extra` are the other keyword arguments
    /// the caller takes (named in the error for an unknown one). `method` is the default
    /// method when `kwargs` names none.
    pub fn resolve(
        defaults: &TaskDefaults,
        method: Method,
        kwargs: Option<&Bound<'_, PyDict>>,
        extra: &[&str],
    ) -> PyResult<Settings> {
        let get = |key: &str| kwargs.and_then(|k| k.get_item(key).ok().flatten());
        if let Some(kwargs) = kwargs {
            for key in kwargs.keys() {
                let key: String = key.extract()?;
                if !PLANNER_SETTINGS.contains(&key.as_str()) && !extra.contains(&key.as_str()) {
                    let mut known: Vec<&str> = PLANNER_SETTINGS.to_vec();
                    known.extend_from_slice(extra);
                    return Err(PyTypeError::new_err(format!(
                        "unknown setting `{key}` (the settings: {})",
                        known.join(", ")
                    )));
                }
            }
        }
        let method = match get("method") {
            Some(v) => word::<Method>("method", &v)?,
            None => method,
        };
        let preset = match get("preset") {
            Some(v) if v.is_none() => None,
            Some(v) => Some(word::<Preset>("preset", &v)?),
            None => None,
        };
        let base = PlannerConfig { method, ..defaults.config.clone() };
        let mut config = preset.map_or(base.clone(), |p| p.apply(base));
        macro_rules! given {
            ($($field:ident: $read:expr),* $(,)?) => {$(
                if let Some(v) = get(stringify!($field)) {
                    config.$field = $read(stringify!($field), &v)?;
                }
            )*};
        }
        given!(horizon: count, samples: count, iters: count, init_std: number, elite_frac: number);
        given!(temperature: number, noise: word, beta: number, keep_elites: number, knots: count);
        given!(interp: word, gradient_iters: count, std_scale: word, derivatives: word);
        given!(derivative_skip: count);
        if let Some(v) = get("nominal") {
            config.nominal =
                v.extract::<bool>().map_err(|_| value_error(format!("nominal must be True or False, got {v}")))?;
        }
        config.validate().map_err(to_py)?;
        Ok(Settings { config, preset })
    }
}
