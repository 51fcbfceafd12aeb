//! The planner's settings each built-in task runs with unless told otherwise: the
//! chapter's for the cartpole; for the others, what they need (and why, beside each);
//! for a task file, its `[planner]` table over the chapter's.

use crate::engine::options::Cone;
use crate::error::{Error, Result};
use crate::planner::config::PlannerConfig;
use crate::planner::plan_physics::PlanPhysics;
use crate::task::any::AnyTask;
use crate::task::builtin::TaskName;
use crate::task::file::file_task::FileTask;

/// What a task runs with unless told otherwise.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskDefaults {
    /// Control steps per episode.
    pub steps: usize,
    /// The planner's settings (the method is the caller's).
    pub config: PlannerConfig,
    /// The planner's own physics (none for the built-in tasks: they plan at the world's).
    pub physics: PlanPhysics,
}

impl TaskDefaults {
    /// `steps` control steps with `config`, planning through the world's physics.
    pub fn new(steps: usize, config: PlannerConfig) -> TaskDefaults {
        TaskDefaults { steps, config, physics: PlanPhysics::default() }
    }
}

impl TaskName {
    /// Its defaults: the chapter's for the cartpole; for the others, what they need.
    pub fn defaults(self) -> TaskDefaults {
        let chapter = PlannerConfig::default();
        match self {
            TaskName::Cartpole => TaskDefaults::new(120, chapter),
            // 4 s ahead (100 steps of 40 ms), 16 samples of one refinement, then two
            // iLQR steps on the result, over 20 s: sampling alone cannot hold the top
            // (docs/tasks.md). No knots: the gradient's plan is per step,
            // and a spline would re-fit it every control step. Predictive sampling holds
            // every seed; CEM and MPPI average the gradient's plan away.
            TaskName::Acrobot => TaskDefaults::new(
                500,
                PlannerConfig { horizon: 100, samples: 16, iters: 1, init_std: 0.3, gradient_iters: 2, ..chapter },
            ),
            // hydrax's 1 s ahead (50 steps of 20 ms) on 4 knots; 128 samples, and a
            // narrower start (0.3 of gear 20) than the chapter's 1.0, which loses the
            // balance on about half the seeds (docs/experiments.md).
            TaskName::DoubleCartpole => {
                TaskDefaults::new(250, PlannerConfig { horizon: 50, knots: 4, samples: 128, init_std: 0.3, ..chapter })
            }
            // MJPC's 0.5 s horizon: the chapter's 25 steps of 20 ms.
            TaskName::Particle => TaskDefaults::new(250, chapter),
            // hydrax's 0.6 s ahead (30 steps of 20 ms) on 5 knots, over 10 s; one
            // refinement, as predictive sampling plans it; 256 samples, not hydrax's 128,
            // which let the torso dip under the fall line on one seed of ten (docs/experiments.md).
            TaskName::Walker => TaskDefaults::new(
                500,
                PlannerConfig { horizon: 30, knots: 5, samples: 256, iters: 1, init_std: 0.3, ..chapter },
            ),
        }
    }
}

/// The `[planner]` keys a task file may set: the CLI's flag names.
pub const TASK_FILE_PLANNER_KEYS: [&str; 20] = [
    "method",
    "horizon",
    "samples",
    "iters",
    "init-std",
    "std-scale",
    "elite-frac",
    "temperature",
    "noise",
    "beta",
    "keep-elites",
    "nominal",
    "knots",
    "interp",
    "gradient-iters",
    "derivatives",
    "derivative-skip",
    "plan-timestep",
    "plan-cone",
    "plan-impratio",
];

impl FileTask {
    /// Its defaults: its own episode length, and the chapter's planner changed by its
    /// `[planner]` table; a bad key or value is an error naming the file, line and key.
    pub fn defaults(&self) -> Result<TaskDefaults> {
        let (mut config, mut physics) = (PlannerConfig::default(), PlanPhysics::default());
        for (key, value, line) in &self.planner {
            let fail = |message: String| Error::TaskFile {
                file: self.path.clone(),
                line: *line,
                key: format!("planner.{key}"),
                message,
            };
            let count = || {
                value
                    .as_integer()
                    .and_then(|i| usize::try_from(i).ok())
                    .ok_or_else(|| fail(format!("a whole number >= 0, got {}", shown(value))))
            };
            let number = || {
                value
                    .as_float()
                    .or_else(|| value.as_integer().map(|i| i as f64))
                    .ok_or_else(|| fail(format!("a number, got {}", shown(value))))
            };
            let positive =
                |x: f64| if x.is_finite() && x > 0.0 { Ok(x) } else { Err(fail(format!("a number > 0, got {x}"))) };
            let word = || value.as_str().ok_or_else(|| fail(format!("a string, got {}", shown(value))));
            match key.as_str() {
                "method" => config.method = word()?.parse().map_err(|e: Error| fail(e.to_string()))?,
                "horizon" => config.horizon = count()?,
                "samples" => config.samples = count()?,
                "iters" => config.iters = count()?,
                "init-std" => config.init_std = number()?,
                "std-scale" => config.std_scale = word()?.parse().map_err(|e: Error| fail(e.to_string()))?,
                "elite-frac" => config.elite_frac = number()?,
                "temperature" => config.temperature = number()?,
                "noise" => config.noise = word()?.parse().map_err(|e: Error| fail(e.to_string()))?,
                "beta" => config.beta = number()?,
                "keep-elites" => config.keep_elites = number()?,
                "nominal" => {
                    config.nominal =
                        value.as_bool().ok_or_else(|| fail(format!("true or false, got {}", shown(value))))?
                }
                "knots" => config.knots = count()?,
                "interp" => config.interp = word()?.parse().map_err(|e: Error| fail(e.to_string()))?,
                "gradient-iters" => config.gradient_iters = count()?,
                "derivatives" => config.derivatives = word()?.parse().map_err(|e: Error| fail(e.to_string()))?,
                "derivative-skip" => config.derivative_skip = count()?,
                "plan-timestep" => physics.timestep = Some(positive(number()?)?),
                "plan-cone" => physics.cone = Some(word()?.parse::<Cone>().map_err(|e| fail(e.to_string()))?),
                "plan-impratio" => physics.impratio = Some(positive(number()?)?),
                _ => {
                    return Err(fail(format!(
                        "not a planner setting (the settings: {})",
                        TASK_FILE_PLANNER_KEYS.join(", ")
                    )))
                }
            }
        }
        config.validate().map_err(|e| Error::TaskFile {
            file: self.path.clone(),
            line: self.planner.first().map_or(0, |p| p.2),
            key: "planner".into(),
            message: e.to_string(),
        })?;
        physics.frame_skip(self.model.timestep(), self.frame_skip).map_err(|e| Error::TaskFile {
            file: self.path.clone(),
            line: self.planner.iter().find(|p| p.0 == "plan-timestep").map_or(0, |p| p.2),
            key: "planner.plan-timestep".into(),
            message: e.to_string(),
        })?;
        Ok(TaskDefaults { steps: self.steps, config, physics })
    }
}

impl AnyTask {
    /// Its defaults: a built-in task's ([`TaskName::defaults`]) or a task file's.
    pub fn defaults(&self) -> Result<TaskDefaults> {
        match self {
            AnyTask::Builtin(task) => Ok(task.name().defaults()),
            AnyTask::File(task) => task.defaults(),
        }
    }
}

/// A TOML value as an error message quotes it.
fn shown(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => format!("\"{s}\""),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Float(x) => x.to_string(),
        toml::Value::Boolean(b) => b.to_string(),
        other => format!("a {}", other.type_str()),
    }
}
