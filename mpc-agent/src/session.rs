//! One agent, what an `Init` makes: the task, the agent's own copy of the world's
//! state (what `SetState` writes and `Step` steps), the planner, and its last two plans.
//! Everything here is synchronous and knows nothing of gRPC: the service in
//! `service.rs` calls it under a lock.

use std::sync::Arc;

use mpc_core::run::{task_names, TaskChoice};
use mpc_core::task::file::quantity::Reading;
use mpc_core::{AnyTask, Data, Model, NoiseSource, PlannerConfig, Sim, State, Task};
use ndarray::{Array2, Array3};

use crate::error::AgentError;
use crate::model_source::ModelSource;

mod change;
pub use change::{Change, Parameter, Pose};

/// The one mode every task has: this planner's tasks have no modes of their own.
pub const MODE: &str = "default";

/// A finished plan: the state it was planned from and its mean, `(H, nu)`.
#[derive(Debug, Clone)]
struct Planned {
    start: State,
    mean: Array2<f64>,
    elites: Array3<f64>,
}

/// An initialised agent.
pub struct Session {
    /// The task as it was loaded: what `SetCostWeights { reset_to_defaults }` goes back to.
    loaded: AnyTask,
    /// The task as the client has set its weights, targets and goals.
    task: AnyTask,
    world: Data<Arc<Model>>,
    sim: Sim<Arc<Model>>,
    config: PlannerConfig,
    seed: u64,
    noise: Box<dyn NoiseSource + Send>,
    plan: Option<Planned>,
    previous: Option<Planned>,
    /// The action last applied by `Step` (the control term of the residuals).
    last_action: Vec<f64>,
}

impl std::fmt::Debug for Session {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Session").field("task", &self.task.label()).field("config", &self.config).finish()
    }
}

/// The task an `Init`'s `task_id` names: a built-in task, a shipped task file, or the
/// path of a task file.
fn load_task(task_id: &str, model: Option<Model>) -> Result<(AnyTask, Model), AgentError> {
    let choice = TaskChoice::named(task_id).ok_or_else(|| {
        AgentError::NotFound(format!(
            "unknown task `{task_id}`: expected one of {}, or the path of a task file",
            task_names().join(", ")
        ))
    })?;
    choice.load_over(model).map_err(|e| AgentError::InvalidArgument(e.to_string()))
}

impl Session {
    /// What `Init` does: loads the task over `model` (the task's own when `None`) and
    /// a planner with the task's defaults, `workers` threads and noise seeded by `seed`;
    /// the world starts where the task starts.
    pub fn init(task_id: &str, model: Option<ModelSource>, workers: usize, seed: u64) -> Result<Session, AgentError> {
        let model = model.map(ModelSource::load).transpose()?;
        let (task, model) = load_task(task_id, model)?;
        let engine = |e: mpc_core::Error| AgentError::InvalidArgument(e.to_string());
        let defaults = task.defaults().map_err(engine)?;
        let mut plan_model = model.try_clone().map_err(engine)?;
        defaults.physics.apply(&mut plan_model).map_err(engine)?;
        let sim = Sim::new(Arc::new(plan_model), workers.max(1)).map_err(engine)?;
        let sim = defaults.physics.retime(sim, model.timestep(), task.frame_skip()).map_err(engine)?;
        let config = defaults.config;
        config.validate_for(model.nu(), model.nq()).map_err(engine)?;
        let mut world = Data::new(Arc::new(model)).map_err(engine)?;
        task.reset(&mut world).map_err(engine)?;
        let noise = config.noise.seeded(seed, config.beta);
        let last_action = vec![0.0; world.model().nu()];
        Ok(Session {
            loaded: task.clone(),
            task,
            world,
            sim,
            config,
            seed,
            noise,
            plan: None,
            previous: None,
            last_action,
        })
    }

    /// The task's name, as `mpc tasks` lists it.
    pub fn label(&self) -> String {
        self.task.label()
    }

    /// The world's model.
    pub fn model(&self) -> &Model {
        self.world.model()
    }

    /// The planner's settings (the task's defaults).
    pub fn config(&self) -> &PlannerConfig {
        &self.config
    }

    /// The agent's copy of the world.
    pub fn world(&self) -> &Data<Arc<Model>> {
        &self.world
    }

    /// Mutable access for `SetState`: see `state.rs`.
    pub(crate) fn world_mut(&mut self) -> &mut Data<Arc<Model>> {
        &mut self.world
    }

    /// Control period, s: the world's timestep times the task's frame skip.
    pub fn period(&self) -> f64 {
        self.world.model().timestep() * self.task.frame_skip() as f64
    }

    /// What `PlannerStep` does: plans once from the state set, warm-started from the
    /// last plan moved on to this state's time.
    pub fn planner_step(&mut self) -> Result<(), AgentError> {
        let start = self.world.snapshot();
        let (h, nu) = (self.config.horizon, self.world.model().nu());
        let warm = match &self.plan {
            Some(last) => {
                let ticks = ((start.time - last.start.time) / self.period()).round().max(0.0) as usize;
                mpc_core::WarmStart::aged(&last.mean, &last.elites, ticks.min(h))
            }
            None => mpc_core::WarmStart::zeros(h, nu),
        };
        let planned =
            mpc_core::plan(&mut self.sim, &self.task, &start, &warm, &self.config, self.noise.as_mut(), &mut ())
                .map_err(|e| AgentError::Internal(e.to_string()))?;
        let planned = Planned { start, mean: planned.mean, elites: planned.elites };
        self.previous = self.plan.replace(planned);
        Ok(())
    }

    /// The plan's action for time `t` (each row is held for one control period from
    /// the plan's start, the last row after its end), clipped to the actuators' ranges;
    /// zeros, clipped, before any plan.
    fn action_of(&self, planned: Option<&Planned>, t: f64) -> Vec<f64> {
        let ranges = self.world.model().ctrl_ranges();
        match planned {
            None => ranges.iter().map(|&(lo, hi)| 0.0f64.clamp(lo, hi)).collect(),
            Some(p) => {
                let k = ((t - p.start.time) / self.period() + 1e-9).floor().max(0.0) as usize;
                let k = k.min(p.mean.nrows().saturating_sub(1));
                mpc_core::task::step::clipped(p.mean.row(k), ranges)
            }
        }
    }

    /// What `GetAction` does: the plan's action at `time` (the state's time when
    /// `None`), or, for `averaging` above zero, its mean over one physics step after
    /// another from `time` until `time + averaging`.
    pub fn action(&self, time: Option<f64>, averaging: f64) -> Vec<f64> {
        let t = time.unwrap_or_else(|| self.world.time());
        if averaging.is_nan() || averaging <= 0.0 {
            return self.action_of(self.plan.as_ref(), t);
        }
        let dt = self.world.model().timestep();
        let mut sum = vec![0.0; self.world.model().nu()];
        let mut count = 0usize;
        while count == 0 || t + count as f64 * dt < t + averaging {
            let a = self.action_of(self.plan.as_ref(), t + count as f64 * dt);
            sum.iter_mut().zip(&a).for_each(|(s, a)| *s += a);
            count += 1;
        }
        sum.iter().map(|s| s / count as f64).collect()
    }

    /// What `Step` does: one physics step of the agent's world under the plan's action
    /// for its time (or the plan before the last `PlannerStep`'s).
    pub fn step(&mut self, use_previous_policy: bool) -> Result<(), AgentError> {
        let planned = if use_previous_policy { self.previous.as_ref() } else { self.plan.as_ref() };
        let action = self.action_of(planned, self.world.time());
        self.task.before_step(&mut self.world);
        mpc_core::step_model(&mut self.world, &action, 1).map_err(|e| AgentError::Internal(e.to_string()))?;
        self.last_action = action;
        Ok(())
    }

    /// What `Reset` does: the world back to the task's start, no plan, the noise from
    /// its seed again.
    pub fn reset(&mut self) -> Result<(), AgentError> {
        self.task.reset(&mut self.world).map_err(|e| AgentError::Internal(e.to_string()))?;
        self.plan = None;
        self.previous = None;
        self.noise = self.config.noise.seeded(self.seed, self.config.beta);
        self.last_action.iter_mut().for_each(|a| *a = 0.0);
        Ok(())
    }

    /// The best trajectory: the last plan rolled from the state it was planned from
    /// through the world's model. `FAILED_PRECONDITION` before any plan.
    pub fn best_trajectory(&self) -> Result<Trajectory, AgentError> {
        let planned = self
            .plan
            .as_ref()
            .ok_or_else(|| AgentError::FailedPrecondition("no plan yet: call PlannerStep first".into()))?;
        let internal = |e: mpc_core::Error| AgentError::Internal(e.to_string());
        let mut data = Data::new(self.world.model()).map_err(internal)?;
        data.restore(&planned.start).map_err(internal)?;
        let (mut states, mut actions, mut times) = (Vec::new(), Vec::new(), Vec::new());
        let push = |data: &Data<&Model>, states: &mut Vec<f64>, times: &mut Vec<f64>| {
            states.extend_from_slice(data.qpos());
            states.extend_from_slice(data.qvel());
            states.extend_from_slice(data.act());
            times.push(data.time());
        };
        push(&data, &mut states, &mut times);
        let ranges = self.world.model().ctrl_ranges();
        for row in planned.mean.rows() {
            let action = mpc_core::task::step::clipped(row, ranges);
            mpc_core::step_task(&mut data, &self.task, &action).map_err(internal)?;
            actions.extend_from_slice(&action);
            push(&data, &mut states, &mut times);
        }
        Ok(Trajectory { states, actions, times, steps: planned.mean.nrows() })
    }

    /// The task's cost terms at the world's state, in the task file's order; none for a
    /// built-in task, whose cost is one number written in Rust.
    pub fn cost_terms(&self) -> Vec<CostTerm> {
        let AnyTask::File(file) = &self.task else { return Vec::new() };
        let mut residuals = mpc_core::cost::Residuals::default();
        file.residuals(&self.world, &self.last_action, &mut residuals);
        let mut at = 0;
        let mut out = Vec::new();
        for (term, r) in file.terms.iter().zip(&residuals.terms) {
            let values = residuals.values[at..at + r.len].to_vec();
            at += r.len;
            let value = r.norm.of(&values);
            out.push(CostTerm { name: term.name.clone(), residual: values, weight: r.weight, value });
        }
        out
    }

    /// The task's numeric parameters: each task-file cost term whose target is one
    /// number, by the term's name (the walker's "torso height below 1.2 m": 1.2).
    pub fn parameters(&self) -> Vec<(String, f64)> {
        let AnyTask::File(file) = &self.task else { return Vec::new() };
        file.terms
            .iter()
            .filter(|t| t.target.reading == Reading::Constant && t.target.constant.len() == 1)
            .map(|t| (t.name.clone(), t.target.constant[0]))
            .collect()
    }
}

/// A plan rolled out: `steps` actions of `nu` and `steps + 1` states (`qpos, qvel,
/// act`) and their times, one row after another.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// The states, the plan's start first.
    pub states: Vec<f64>,
    /// The actions, clipped to the actuators' ranges.
    pub actions: Vec<f64>,
    /// Each state's time, s.
    pub times: Vec<f64>,
    /// Control steps.
    pub steps: usize,
}

/// One cost term at a state.
#[derive(Debug, Clone, PartialEq)]
pub struct CostTerm {
    /// Its name in the task file.
    pub name: String,
    /// Its residual, `residual - target` kept to the term's side.
    pub residual: Vec<f64>,
    /// Its weight.
    pub weight: f64,
    /// Its norm of the residual, unweighted.
    pub value: f64,
}
