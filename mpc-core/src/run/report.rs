//! Every parameter and result of a run ([`Report`]): the JSON object `mpc --json` prints
//! (one line of `mpc sweep --json`), the dict Python's `mpc_py.episode()` returns, and
//! what the CLI's table is drawn from.

use serde::Serialize;

use crate::planner::plan_physics::PlanPhysics;
use crate::planner::preset::Preset;
use crate::planner::settings::ShownSettings;
use crate::run::played::Played;
use crate::run::report_sections::{
    EstimateJson, IdentifyJson, LatencyJson, MetricsJson, PlanPhysicsJson, RealtimeJson,
};
use crate::run::task_choice::ModelSource;
use crate::task::any::AnyTask;
use crate::task::task_trait::Task;

/// What a run asked for beyond the planner's settings: what the report names and cannot
/// read from the episode. [`Asked::new`] is a plain run of the task's own model and physics.
#[derive(Debug, Clone, Default)]
pub struct Asked {
    /// The seed of the planner's noise and the baseline's actions.
    pub seed: u64,
    /// The episode's length, control steps.
    pub steps: usize,
    /// Rollout threads.
    pub threads: usize,
    /// The preset the settings started from.
    pub preset: Option<Preset>,
    /// How the planner was crippled (`horizon`, `samples`), if it was.
    pub break_: Option<&'static str>,
    /// The planner's own model file, when it differs from the world's.
    pub plan_model: Option<String>,
    /// The planner's own physics (none: the world's).
    pub plan_physics: PlanPhysics,
    /// Parameters scaled in the planner's model only, as NAME=FACTOR.
    pub model_error: Vec<String>,
    /// The ensemble's ranges as NAME=LO..HI (empty without one), its members and risk measure.
    pub ensemble: Vec<String>,
    /// The ensemble's members, with one.
    pub members: Option<usize>,
    /// How the members' costs combine, with one.
    pub risk: Option<String>,
}

impl Asked {
    /// A run of `steps` control steps from `seed` on `threads` threads, and nothing else asked.
    pub fn new(seed: u64, steps: usize, threads: usize) -> Asked {
        Asked { seed, steps, threads, ..Asked::default() }
    }
}

/// Every parameter of the run and its results, in the JSON's order.
#[derive(Debug, Serialize)]
pub struct Report {
    /// The task's name (a task file's `name`).
    pub task: String,
    /// The seed of the planner's noise and the baseline's actions.
    pub seed: u64,
    /// The planning method.
    pub method: String,
    #[serde(rename = "break")]
    /// How the planner was crippled (`horizon`, `samples`), if it was.
    pub break_: Option<&'static str>,
    /// The planner's settings and the preset they started from, in the JSON's order
    /// (an opt-in setting only when it is not at its default).
    #[serde(flatten)]
    pub planner: ShownSettings,
    /// The episode's length, control steps.
    pub steps: usize,
    /// Where the world's model came from: `built-in cartpole.xml`, or a path.
    pub model: String,
    /// The MuJoCo release that ran it, e.g. "2.2.2".
    pub mujoco: String,
    /// The planner's own model, when it differs from the world's.
    pub plan_model: Option<String>,
    /// The planner's own timestep and contact options, when it has any (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plan_physics: Option<PlanPhysicsJson>,
    /// Parameters scaled in the planner's model only, as NAME=FACTOR.
    pub model_error: Vec<String>,
    /// The ensemble's ranges as NAME=LO..HI (empty without one), its members and risk measure.
    pub ensemble: Vec<String>,
    /// The ensemble's members, with one.
    pub members: Option<usize>,
    /// How the members' costs combine, with one.
    pub risk: Option<String>,
    /// Always `cpu`: the only device, and bitwise deterministic.
    pub device: &'static str,
    /// The MPC episode's metrics.
    pub mpc: MetricsJson,
    /// The no-plan baseline's, from the same start.
    pub random: MetricsJson,
    /// Whether the MPC episode did the task, as the task defines it (`Task::succeeded`).
    pub success: bool,
    /// The same for the no-plan baseline.
    pub random_success: bool,
    /// `mj_step` calls of the MPC episode: the model's and the world's.
    pub mj_steps: u64,
    /// The planner's model's `mj_step`s and the world's.
    pub sim_mj_steps: u64,
    /// The world's `mj_step`s.
    pub env_mj_steps: u64,
    /// Rollouts that diverged (NaN or inf), scored as infinitely bad.
    pub diverged_rollouts: usize,
    /// Rollout threads. Not a result: any count gives the same bits.
    pub threads: usize,
    /// Wall-clock seconds of the MPC episode (the only field that differs between runs).
    pub wall_s: f64,
    /// The latency model and what it did; null without one.
    pub latency: Option<LatencyJson>,
    /// What identification estimated; null without it.
    pub identify: Option<IdentifyJson>,
    /// What the wall clock saw (real time); null without it.
    pub realtime: Option<RealtimeJson>,
    /// What the planner planned from and how far it was off (planning from sensors);
    /// absent without it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub estimate: Option<EstimateJson>,
    /// What the task's progress readout measures, its success threshold and what success
    /// means, in the task's own words: for the table, not the JSON.
    #[serde(skip)]
    pub progress: ProgressWords,
}

/// A task's progress readout and success rule, as its table names them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ProgressWords {
    /// The task file's `[progress] name`, or the built-in task's own (`torso height, m`).
    pub name: String,
    /// The progress threshold success is judged against.
    pub threshold: f64,
    /// The task file's `description`, or the built-in task's summary.
    pub success: String,
}

impl ProgressWords {
    /// `task`'s words.
    pub fn of(task: &AnyTask) -> ProgressWords {
        let success = match task {
            AnyTask::Builtin(t) => t.name().summary().to_string(),
            AnyTask::File(t) => t.description.clone(),
        };
        ProgressWords { name: task.progress_name(), threshold: task.success_threshold(), success }
    }
}

impl Report {
    /// The report of `played`, a run of `task` over the model from `model` that asked
    /// for `asked`. A latency model's, identification's and sensing's sections are the
    /// caller's to fill in (they name what it asked for); real time's is read from `played`.
    pub fn new(asked: Asked, model: &ModelSource, task: &AnyTask, played: &Played) -> Report {
        let (config, mpc, random) = (&played.config, &played.mpc, &played.random);
        let threshold = task.success_threshold();
        Report {
            task: task.label(),
            seed: asked.seed,
            method: config.method.to_string(),
            break_: asked.break_,
            planner: config.shown(asked.preset),
            steps: asked.steps,
            model: model.to_string(),
            mujoco: crate::engine::loaded_version(),
            plan_model: asked.plan_model,
            plan_physics: PlanPhysicsJson::new(&asked.plan_physics),
            model_error: asked.model_error,
            ensemble: asked.ensemble,
            members: asked.members,
            risk: asked.risk,
            device: "cpu",
            mpc: mpc.metrics(threshold).into(),
            random: random.metrics(threshold).into(),
            success: task.succeeded(&mpc.steps),
            random_success: task.succeeded(&random.steps),
            mj_steps: mpc.sim_mj_steps + mpc.env_mj_steps,
            sim_mj_steps: mpc.sim_mj_steps,
            env_mj_steps: mpc.env_mj_steps,
            diverged_rollouts: mpc.diverged_rollouts,
            threads: asked.threads,
            wall_s: played.wall_s,
            latency: None,
            identify: None,
            realtime: played.realtime.as_ref().map(RealtimeJson::new),
            estimate: None,
            progress: ProgressWords::of(task),
        }
    }

    /// The JSON object, on one line.
    pub fn json(&self) -> String {
        serde_json::to_string(self).expect("a report of plain numbers and strings serialises")
    }
}
