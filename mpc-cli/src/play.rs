//! One episode as every command plays it: load the model once, then the MPC episode
//! and the no-plan baseline from the same start.

use std::time::Duration;

use mpc_core::planner::ensemble::member_factors;
use mpc_core::run::{play_as, LoadedTask, ModelSource, Played, Playing, TaskChoice};
use mpc_core::{
    AnyTask, Data, EstimatorConfig, Identify, Method, Model, Observer, Parameter, PlanFrom, PlanPhysics, PlannerConfig,
    Sensing, Sim, Task,
};

use crate::episode_args::{EpisodeArgs, EstimateArg, ModelError};

/// The loaded model and task, shared by every episode of a command.
#[derive(Debug)]
pub struct Setup {
    /// Where the world's model came from.
    pub source: ModelSource,
    /// The world's model.
    pub model: Model,
    /// The task, built over the world's model.
    pub task: AnyTask,
    /// The planner's model, when it differs from the world's (`--plan-model`, `--model-error`).
    pub plan_model: Option<Model>,
    /// The ensemble's member models (`--ensemble`); empty without one.
    pub members: Vec<Model>,
    /// The planner's own physics (`--plan-timestep`, `--plan-cone`, `--plan-impratio`, or
    /// the task file's), set in the planner's model and the members; none by default.
    pub physics: PlanPhysics,
}

/// The model parameter `--model-error` and `--ensemble` name, in `model`.
fn parameter(model: &Model, error: ModelError) -> anyhow::Result<Parameter> {
    let body = |name: &str| model.body_index(name).map_err(anyhow::Error::from);
    Ok(match error {
        ModelError::PoleMass => Parameter::BodyMass(body("pole")?),
        ModelError::PoleLength => Parameter::BodyLength(body("pole")?),
        ModelError::CartMass => Parameter::BodyMass(body("cart")?),
        ModelError::Gear => Parameter::Gear,
        ModelError::Damping => Parameter::Damping,
    })
}

impl Setup {
    /// Loads the model of `run` (`--model`, or the task's own) and builds its task; a
    /// task file's, loaded already to read its defaults, is copied, not parsed again.
    pub fn load(run: &EpisodeArgs) -> anyhow::Result<Setup> {
        match &run.loaded {
            Some(loaded) => {
                let model = loaded.model.try_clone()?;
                Ok(Setup::of(loaded.source.clone(), model, loaded.task.clone()))
            }
            None => Setup::load_task(run.model.as_deref(), &run.task_choice()?),
        }
    }

    /// Loads `model` (or the task's own) and builds the task over it.
    pub fn load_task(model: Option<&std::path::Path>, task: &TaskChoice) -> anyhow::Result<Setup> {
        let LoadedTask { source, model, task, .. } = task.load(model)?;
        Ok(Setup::of(source, model, task))
    }

    /// The world's model and its task, the planner planning through the world's model.
    fn of(source: ModelSource, model: Model, task: AnyTask) -> Setup {
        Setup { source, model, task, plan_model: None, members: Vec::new(), physics: PlanPhysics::default() }
    }

    /// Gives the planner its own model when `--plan-model` or `--model-error` ask for one:
    /// the chapter's honest ceiling, a plan dreamed through a model the world does not follow.
    /// With `--ensemble`, the planner's model is that model scaled, member by member.
    /// Planning physics of its own (`--plan-timestep`, ...) are set in that model.
    pub fn with_plan_model(mut self, run: &EpisodeArgs) -> anyhow::Result<Setup> {
        self.physics = run.plan_physics()?;
        self.plan_frame_skip()?; // a timestep that does not divide the control period stops here
        if run.plan_model.is_none() && run.model_error.is_empty() && run.ensemble.is_empty() && self.physics.is_none() {
            return Ok(self);
        }
        if !run.ensemble.is_empty() {
            let factors = run
                .ensemble
                .iter()
                .map(|&(error, lo, hi)| Ok((error, member_factors(lo, hi, run.members)?)))
                .collect::<anyhow::Result<Vec<_>>>()?;
            for j in 0..run.members {
                let mut member = self.believed_model(run)?;
                for (error, values) in &factors {
                    member.scale(parameter(&member, *error)?, values[j])?;
                }
                self.members.push(member);
            }
        }
        self.plan_model = Some(self.believed_model(run)?);
        Ok(self)
    }

    /// The model the planner believes: `--plan-model` (or the world's) with `--model-error` applied.
    fn believed_model(&self, run: &EpisodeArgs) -> anyhow::Result<Model> {
        let source = run.plan_model.as_ref().map_or(self.source.clone(), |path| ModelSource::File(path.clone()));
        let mut plan_model = match &run.plan_model {
            Some(_) => source.load()?,
            None => self.model.try_clone()?, // the world's, copied
        };
        let same_shape =
            (plan_model.nq(), plan_model.nv(), plan_model.nu()) == (self.model.nq(), self.model.nv(), self.model.nu());
        let same_task = match &self.task {
            AnyTask::Builtin(task) => task.name().build(&plan_model).ok() == Some(*task),
            AnyTask::File(_) => true, // a task file's names are resolved on the world's model
        };
        if !same_shape || !same_task {
            return Err(anyhow::anyhow!("the plan model {} does not have the world's joints and actuators", source));
        }
        for &(error, factor) in &run.model_error {
            plan_model.scale(parameter(&plan_model, error)?, factor)?;
        }
        self.physics.apply(&mut plan_model)?;
        Ok(plan_model)
    }

    /// Gives the planner a copy of the world's model with `physics` set in it (none: the
    /// world's own model), for a command that takes no other planning model (`mpc bench`).
    pub fn with_plan_physics(mut self, physics: PlanPhysics) -> anyhow::Result<Setup> {
        self.physics = physics;
        self.plan_frame_skip()?; // a timestep that does not divide the control period stops here
        self.plan_model = self.physics.planner_copy(&self.model)?;
        Ok(self)
    }

    /// The planner's rollouts: through the ensemble's members when there are any, else
    /// through the planner's one model.
    pub fn sim(&self, run: &EpisodeArgs) -> anyhow::Result<Sim<&Model>> {
        if self.members.is_empty() {
            return self.planner_sim(run.threads());
        }
        let sim = Sim::ensemble(self.members.iter().collect(), run.threads(), run.risk);
        self.retimed(sim?)
    }

    /// The planner's rollouts through its one model on `threads` threads.
    pub fn planner_sim(&self, threads: usize) -> anyhow::Result<Sim<&Model>> {
        self.retimed(Sim::new(self.planner_model(), threads)?)
    }

    /// `sim` stepping the planner's own frame skip, when it has a timestep of its own.
    fn retimed<'m>(&self, sim: Sim<&'m Model>) -> anyhow::Result<Sim<&'m Model>> {
        Ok(self.physics.retime(sim, self.model.timestep(), self.task.frame_skip())?)
    }

    /// Physics steps per control step in the planner's model: the task's, or fewer at a
    /// coarser planning timestep.
    pub fn plan_frame_skip(&self) -> anyhow::Result<usize> {
        self.physics.frame_skip(self.model.timestep(), self.task.frame_skip()).map_err(anyhow::Error::from)
    }

    /// The model the planner rolls through.
    pub fn planner_model(&self) -> &Model {
        self.plan_model.as_ref().unwrap_or(&self.model)
    }
}

/// Checks the flags for `method` before any work; `Err` names the bad setting.
pub fn validated_config(run: &EpisodeArgs, method: Method) -> anyhow::Result<PlannerConfig> {
    run.task_choice()?; // an unknown task is named before anything else
    run.task_defaults()?; // and a bad task file
    let config = run.planner_config(method);
    config.validate()?;
    if run.steps() == 0 {
        return Err(anyhow::anyhow!("invalid configuration: steps must be at least 1"));
    }
    if let Some(latency) = run.latency() {
        latency.validate(&config)?;
    }
    if !(run.sensor_noise.is_finite() && run.sensor_noise >= 0.0) {
        return Err(anyhow::anyhow!("invalid configuration: --sensor-noise must be finite and >= 0"));
    }
    if !run.identify.is_empty() && run.plan_physics()?.timestep.is_some() {
        return Err(anyhow::anyhow!("--identify replays the world's steps at the world's timestep: it cannot take a planning timestep of its own"));
    }
    // the flag, not the task's default: a task that compensates against the clock still
    // plays in lock step, where compensating changes nothing
    if run.planner.compensate_latency == Some(true) && run.latency().is_none() && !run.realtime {
        return Err(anyhow::anyhow!("--compensate-latency needs --latency-steps, --latency-from-work or --realtime"));
    }
    Ok(config)
}

/// Plays the MPC episode and the random baseline for `seed`, planning with `config`:
/// what [`validated_config`] gave for `run` and its method.
pub fn play(
    setup: &Setup,
    run: &EpisodeArgs,
    config: &PlannerConfig,
    seed: u64,
    observer: &mut dyn Observer,
) -> anyhow::Result<Played> {
    // Two separate handles: `env` is the real world, `sim` the model the planner rolls through.
    let mut env = Data::new(&setup.model)?;
    let mut sim = setup.sim(run)?;
    let stop = || crate::output::shutting_down();
    let playing = if run.realtime {
        crate::output::stop_gracefully(); // Ctrl-C ends the episode; the threads are joined
        let period = Duration::from_secs_f64(setup.model.timestep() * setup.task.frame_skip() as f64);
        Playing::Realtime { period, stop: &stop }
    } else if let Some(latency) = run.latency() {
        Playing::Latency(latency)
    } else if !run.identify.is_empty() {
        let base = setup.planner_model();
        let identify = Identify {
            parameters: run.identify.iter().map(|&name| parameter(base, name)).collect::<Result<_, _>>()?,
            range: run.identify_range,
            every: run.identify_every,
            window: run.identify_window,
        };
        Playing::Identifying { base, threads: run.threads(), identify }
    } else if let Some(estimate) = run.estimate {
        let plan_from = match estimate {
            EstimateArg::Readings => PlanFrom::Readings,
            _ => PlanFrom::Estimate(EstimatorConfig::default()),
        };
        Playing::Sensing {
            estimation_model: &setup.model,
            sensing: Sensing { plan_from, noise_scale: run.sensor_noise },
        }
    } else {
        Playing::LockStep // the chapter's
    };
    let played = play_as(&mut env, &mut sim, &setup.task, config, run.steps(), seed, playing, observer)?;
    if run.realtime && crate::output::shutting_down() {
        return Err(anyhow::anyhow!("interrupted; outputs left as they were"));
    }
    Ok(played)
}
