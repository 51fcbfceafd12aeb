//! The episode flags every command that plays an episode takes (`mpc`, `sweep`, `budget`,
//! `serve`): the task, the planner's settings, the models, latency, ensembles and
//! identification, and how a task's own defaults and a preset yield to the flags given.

use std::path::PathBuf;
use std::sync::Arc;

use mpc_core::{Method, PlanPhysics, PlannerConfig, PlannerSettings, Preset, TaskDefaults, TaskName};

use mpc_core::run::{LoadedTask, TaskChoice};

#[cfg(test)]
mod tests;
mod values;
use values::{parse_ensemble, parse_model_error, parse_range, parse_risk};
pub use values::{Break, Device, EstimateArg, ModelError};

/// The flags every episode takes, whichever command plays it.
#[derive(Debug, Clone, clap::Args)]
pub struct EpisodeArgs {
    /// The task (`mpc tasks` lists them); its own defaults (steps, horizon, samples, ...) apply unless flags say otherwise.
    #[arg(long, default_value = "cartpole")]
    pub task: String,
    /// A task file (TOML) to play instead of a named task: its model, start, cost, success rule and planner defaults, over the names in its MJCF (docs/task-files.md).
    #[arg(long, value_name = "FILE.toml", conflicts_with = "task")]
    pub task_file: Option<PathBuf>,
    /// The planner's settings (`--horizon`, `--samples`, ...): each one given wins over the task's own and the preset's.
    #[command(flatten)]
    pub planner: PlannerSettings,
    /// Episode length, control steps [default: the task's; the cartpole's is 120, at 50 Hz].
    #[arg(long)]
    pub steps: Option<usize>,
    /// Cripple the planner: `horizon` sets H = 3, `samples` sets N = 3.
    #[arg(long = "break", value_enum)]
    pub break_: Option<Break>,
    /// MJCF model file [default: the task's own, built into the binary (`mpc tasks` lists them)].
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// The model the planner rolls through, when it differs from the world's `--model`.
    #[arg(long, value_name = "PATH")]
    pub plan_model: Option<PathBuf>,
    /// Scale a parameter of the planner's copy of the model only (repeatable):
    /// pole-mass, pole-length, cart-mass, gear or damping, e.g. `pole-mass=2`.
    #[arg(long, value_name = "NAME=FACTOR", value_parser = parse_model_error)]
    pub model_error: Vec<(ModelError, f64)>,
    /// The planner's own physics (`--plan-timestep`, `--plan-cone`, `--plan-impratio`).
    #[command(flatten)]
    pub physics: PlanPhysics,
    /// Where the physics runs. Only the CPU is bitwise deterministic, and the only one here.
    #[arg(long, value_enum, default_value_t = Device::Cpu)]
    pub device: Device,
    /// Rollout threads [default: the machine's available parallelism]. Any count gives the same bits.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub threads: Option<u32>,
    /// Start from a named bundle of planner settings (`icem`: N 3, iters 1, colored noise beta 1.25, the best elite kept); flags given explicitly override it.
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// Plan over an ensemble: a parameter of the planner's model and the range of factors
    /// its members span (repeatable; members take the j-th value of every range), e.g. `pole-length=0.5..2`.
    #[arg(long, value_name = "NAME=LO..HI", value_parser = parse_ensemble)]
    pub ensemble: Vec<(ModelError, f64, f64)>,
    /// Ensemble members K, spread evenly over each `--ensemble` range.
    #[arg(long, default_value_t = 5, requires = "ensemble")]
    pub members: usize,
    /// How the members' costs of a candidate combine: mean, worst, or cvar:ALPHA (the mean of the worst ALPHA share).
    #[arg(long, default_value = "mean", value_parser = parse_risk, requires = "ensemble")]
    pub risk: mpc_core::Risk,
    /// Identify these parameters of the planner's model (comma-separated) from the world's transitions while acting, and plan through the estimate.
    #[arg(long, value_enum, value_name = "NAME,...", value_delimiter = ',', conflicts_with_all = ["ensemble", "latency_steps", "latency_from_work", "plan_timestep"])]
    pub identify: Vec<ModelError>,
    /// The factors searched, relative to the planner's model.
    #[arg(long, value_name = "LO..HI", default_value = "0.1..10", value_parser = parse_range, requires = "identify")]
    pub identify_range: (f64, f64),
    /// Re-estimate every this many control steps.
    #[arg(long, default_value_t = 10, requires = "identify")]
    pub identify_every: usize,
    /// From at most this many of the newest transitions.
    #[arg(long, default_value_t = 25, requires = "identify")]
    pub identify_window: usize,
    /// Plan from the world's sensors, not its state: each control step the world's MJCF sensors are read with seeded noise (each sensor's `noise` times --sensor-noise), and the planner plans from the state estimator's estimate (filter) or the readings taken as the state (readings).
    #[arg(long, value_enum, conflicts_with_all = ["latency_steps", "latency_from_work", "identify", "realtime"])]
    pub estimate: Option<EstimateArg>,
    /// The readings' noise under --estimate, times each sensor's `noise` attribute (0: exact readings).
    #[arg(long, default_value_t = 1.0, requires = "estimate")]
    pub sensor_noise: f64,
    /// Step the world at its control rate against the wall clock while the planner re-plans on its own thread from the newest state (not bitwise repeatable).
    #[arg(long, conflicts_with_all = ["latency_steps", "latency_from_work", "identify"])]
    pub realtime: bool,
    /// Each plan takes this many control steps: it is used from step k + L on, the world
    /// running meanwhile on the newest finished plan (0: the chapter's lock-step loop).
    #[arg(long, value_name = "L", conflicts_with = "latency_from_work")]
    pub latency_steps: Option<usize>,
    /// Each plan takes its own model work at this many microseconds per mj_step, in whole control steps.
    #[arg(long, value_name = "US_PER_STEP", allow_negative_numbers = true)]
    pub latency_from_work: Option<f64>,
    /// The task's defaults, resolved once when the flags are read ([`EpisodeArgs::resolve_defaults`]).
    #[arg(skip)]
    pub defaults: Option<Result<TaskDefaults, String>>,
    /// A task file's model and task, loaded once to read its defaults and kept for the
    /// episodes ([`crate::play::Setup::load`] copies the model instead of parsing it again).
    #[arg(skip)]
    pub loaded: Option<Arc<LoadedTask>>,
}

impl EpisodeArgs {
    /// The latency model `--latency-steps` or `--latency-from-work` asks for, if any.
    pub fn latency(&self) -> Option<mpc_core::Latency> {
        match (self.latency_steps, self.latency_from_work) {
            (Some(l), _) => Some(mpc_core::Latency::Steps(l)),
            (None, Some(us)) => Some(mpc_core::Latency::FromWork { us_per_mj_step: us }),
            (None, None) => None,
        }
    }

    /// The rollout thread count: `--threads`, or the machine's available parallelism.
    pub fn threads(&self) -> usize {
        self.threads.map_or_else(mpc_core::run::default_threads, |n| n as usize)
    }

    /// Resolves the task's defaults once (a task file is loaded here, and kept), after
    /// the flags are read.
    pub fn resolve_defaults(&mut self) {
        self.loaded = None;
        let defaults = self.task_choice().and_then(|task| match task.builtin() {
            Some(name) => Ok(name.defaults()),
            None => {
                let loaded = task.load(self.model.as_deref())?;
                let defaults = loaded.task.defaults();
                self.loaded = Some(Arc::new(loaded));
                Ok(defaults?)
            }
        });
        // kept as its message: the flags are cloned for every cell of a sweep
        self.defaults = Some(defaults.map_err(|e| e.to_string()));
    }

    /// The episode's length: `--steps`, else the task's own (the cartpole's when the
    /// task's defaults cannot be read: that error is the run's, reported first).
    pub fn steps(&self) -> usize {
        self.steps.unwrap_or_else(|| self.task_defaults().map_or(TaskName::default().defaults().steps, |d| d.steps))
    }

    /// These flags with `--task NAME` instead (one task of `mpc sweep --tasks`): the named
    /// task's own defaults apply where the flags given do not say otherwise.
    pub fn for_task(&self, name: &str) -> EpisodeArgs {
        let mut run = EpisodeArgs { task: name.to_string(), task_file: None, ..self.clone() };
        run.resolve_defaults();
        run
    }

    /// The task `--task` or `--task-file` names; an unknown name is an error that lists the known ones.
    pub fn task_choice(&self) -> mpc_core::Result<TaskChoice> {
        TaskChoice::of(&self.task, self.task_file.as_deref())
    }

    /// The task's own defaults: the episode length and the planner's settings; a task
    /// file that cannot be read or whose `[planner]` is wrong is the error.
    pub fn task_defaults(&self) -> anyhow::Result<TaskDefaults> {
        match &self.defaults {
            Some(resolved) => resolved.clone().map_err(anyhow::Error::msg),
            None => Ok(self.task_choice()?.defaults(self.model.as_deref())?),
        }
    }

    /// The planner's own physics: the task's (a task file's `plan-*` keys), changed by
    /// `--plan-timestep`, `--plan-cone` and `--plan-impratio`.
    pub fn plan_physics(&self) -> anyhow::Result<PlanPhysics> {
        Ok(self.physics.or(self.task_defaults()?.physics))
    }

    /// The method `--method` names, else the task's own (a task file's `[planner] method`;
    /// CEM, the chapter's, for every built-in task).
    pub fn method(&self, given: Option<Method>) -> anyhow::Result<Method> {
        Ok(match given {
            Some(method) => method,
            None => self.task_defaults()?.config.method,
        })
    }

    /// The planner configuration these flags ask for with `method`, `--preset` and `--break` applied.
    pub fn planner_config(&self, method: Method) -> PlannerConfig {
        self.planner_config_with(method, self.preset)
    }

    /// [`EpisodeArgs::planner_config`] starting from `preset` instead of `--preset`: the
    /// task's defaults, changed by the preset, then every flag given
    /// ([`TaskDefaults::planner`]), then `--break`.
    pub fn planner_config_with(&self, method: Method, preset: Option<Preset>) -> PlannerConfig {
        let defaults = self.task_defaults().unwrap_or_else(|_| TaskName::default().defaults());
        let mut config = defaults.planner(preset, &PlannerSettings { method: Some(method), ..self.planner.clone() });
        match self.break_ {
            Some(Break::Horizon) => config.horizon = 3,
            Some(Break::Samples) => config.samples = 3,
            None => {}
        }
        config
    }
}
