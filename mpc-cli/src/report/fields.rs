//! Every parameter and result of a run ([`Report`]): the JSON object as it is printed,
//! and what the table is drawn from.

use mpc_core::{AnyTask, ShownSettings, Task};
use serde::Serialize;

use super::sections::{EstimateJson, IdentifyJson, LatencyJson, MetricsJson, PlanPhysicsJson, RealtimeJson};
use crate::episode_args::EpisodeArgs;
use crate::play::Played;
use crate::task_choice::ModelSource;

/// Every parameter of the run and its results.
#[derive(Debug, Serialize)]
pub struct Report {
    pub task: String,
    pub seed: u64,
    pub method: String,
    #[serde(rename = "break")]
    pub break_: Option<&'static str>,
    /// The planner's settings and the preset they started from, in the JSON's order
    /// (an opt-in setting only when it is not at its default).
    #[serde(flatten)]
    pub planner: ShownSettings,
    pub steps: usize,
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
    pub members: Option<usize>,
    pub risk: Option<String>,
    pub device: &'static str,
    pub mpc: MetricsJson,
    pub random: MetricsJson,
    /// Whether the MPC episode did the task, as the task defines it (`Task::succeeded`).
    pub success: bool,
    /// The same for the no-plan baseline.
    pub random_success: bool,
    /// `mj_step` calls of the MPC episode: the model's and the world's.
    pub mj_steps: u64,
    pub sim_mj_steps: u64,
    pub env_mj_steps: u64,
    pub diverged_rollouts: usize,
    /// Rollout threads. Not a result: any count gives the same bits.
    pub threads: usize,
    /// Wall-clock seconds of the MPC episode (the only field that differs between runs).
    pub wall_s: f64,
    /// The latency model and what it did (`--latency-steps`, `--latency-from-work`); null without one.
    pub latency: Option<LatencyJson>,
    /// What `--identify` estimated; null without it.
    pub identify: Option<IdentifyJson>,
    /// What the wall clock saw (`--realtime`); null without it.
    pub realtime: Option<RealtimeJson>,
    /// What the planner planned from and how far it was off (`--estimate`); absent without it.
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
    pub fn new(run: &EpisodeArgs, seed: u64, model: &ModelSource, played: &Played, task: &AnyTask) -> Report {
        let (config, mpc, random) = (&played.config, &played.mpc, &played.random);
        let threshold = task.success_threshold();
        Report {
            task: task.label(),
            seed,
            method: config.method.to_string(),
            break_: run.break_.map(|b| b.name()),
            planner: config.shown(run.preset),
            steps: run.steps(),
            model: model.to_string(),
            mujoco: mpc_core::engine::loaded_version(),
            plan_model: run.plan_model.as_ref().map(|p| p.display().to_string()),
            plan_physics: run.plan_physics().ok().and_then(|p| PlanPhysicsJson::new(&p)),
            model_error: run.model_error.iter().map(|(e, f)| format!("{}={f}", e.name())).collect(),
            ensemble: run.ensemble.iter().map(|(e, lo, hi)| format!("{}={lo}..{hi}", e.name())).collect(),
            members: (!run.ensemble.is_empty()).then_some(run.members),
            risk: (!run.ensemble.is_empty()).then(|| run.risk.to_string()),
            device: "cpu",
            mpc: mpc.metrics(threshold).into(),
            random: random.metrics(threshold).into(),
            success: task.succeeded(&mpc.steps),
            random_success: task.succeeded(&random.steps),
            mj_steps: mpc.sim_mj_steps + mpc.env_mj_steps,
            sim_mj_steps: mpc.sim_mj_steps,
            env_mj_steps: mpc.env_mj_steps,
            diverged_rollouts: mpc.diverged_rollouts,
            threads: run.threads(),
            wall_s: played.wall_s,
            latency: played.latency.as_ref().map(|stats| LatencyJson::new(run, stats)),
            realtime: played.realtime.as_ref().map(RealtimeJson::new),
            progress: ProgressWords::of(task),
            estimate: played.sensed.as_ref().zip(run.estimate).map(|(stats, from)| EstimateJson {
                plan_from: from.name(),
                sensor_noise: run.sensor_noise,
                rms_qpos: stats.rms_qpos,
                rms_qvel: stats.rms_qvel,
            }),
            identify: played.identified.as_ref().map(|id| {
                let (estimates, work) = (&id.estimates, &id.mj_steps);
                let belief: Vec<f64> = (run.identify.iter())
                    .map(|&name| run.model_error.iter().filter(|(e, _)| *e == name).map(|(_, f)| f).product())
                    .collect();
                let of_truth = (estimates.iter())
                    .map(|(step, f)| (*step, f.iter().zip(&belief).map(|(f, b)| f * b).collect()))
                    .collect();
                IdentifyJson {
                    parameters: run.identify.iter().map(|e| e.name()).collect(),
                    estimates: estimates.clone(),
                    estimates_of_truth: of_truth,
                    mj_steps: *work,
                }
            }),
        }
    }

    pub fn json(&self) -> String {
        serde_json::to_string(self).expect("a report of plain numbers and strings serialises")
    }
}
