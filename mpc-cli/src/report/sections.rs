//! The report's parts that are objects of their own: the metrics of an episode, and the
//! sections only some runs have (real time, identification, latency).

use mpc_core::{LatencyStats, Metrics, PlanPhysics, RealtimeStats};
use serde::Serialize;

use crate::episode_args::EpisodeArgs;

#[derive(Debug, Serialize)]
pub struct MetricsJson {
    pub mean_cost: f64,
    pub upright_frac: f64,
    pub first_upright_step: Option<usize>,
}

impl From<Metrics> for MetricsJson {
    fn from(m: Metrics) -> Self {
        MetricsJson { mean_cost: m.mean_cost, upright_frac: m.upright_frac, first_upright_step: m.first_upright_step }
    }
}

/// A real-time episode against the wall clock.
#[derive(Debug, Serialize)]
pub struct RealtimeJson {
    pub plans: usize,
    pub plans_per_s: f64,
    /// Age of the plan each tick's action came from, control steps: median and 99th percentile.
    pub plan_age_p50: Option<usize>,
    pub plan_age_p99: Option<usize>,
    /// Ticks at which no plan newer than the last tick's was ready (the first ticks included).
    pub ticks_without_new_plan: usize,
    /// Ticks that started more than a control period late.
    pub late_ticks: usize,
}

impl RealtimeJson {
    pub(super) fn new(stats: &RealtimeStats) -> RealtimeJson {
        let mut ages = stats.plan_age.clone();
        ages.sort_unstable();
        let at = |q: f64| ages.get(((q * (ages.len().max(1) - 1) as f64).round()) as usize).copied();
        RealtimeJson {
            plans: stats.plans,
            plans_per_s: stats.plans as f64 / stats.wall_s.max(1e-9),
            plan_age_p50: at(0.5),
            plan_age_p99: at(0.99),
            ticks_without_new_plan: stats.ticks_without_new_plan,
            late_ticks: stats.late_ticks,
        }
    }
}

/// The identification over the episode.
#[derive(Debug, Serialize)]
pub struct IdentifyJson {
    pub parameters: Vec<&'static str>,
    /// `(step, factors)`: the factors on the planner's belief from that step on (1 at step 0).
    pub estimates: Vec<(usize, Vec<f64>)>,
    /// The same as factors on the world's own model, for beliefs `--model-error` made:
    /// the estimate times the belief's factor (1 is the truth; 1 x the estimate for a
    /// parameter the belief did not scale).
    pub estimates_of_truth: Vec<(usize, Vec<f64>)>,
    /// Model `mj_step`s the identification took (prediction errors), on top of `sim_mj_steps`.
    pub mj_steps: u64,
}

/// What the latency model did over the MPC episode.
#[derive(Debug, Serialize)]
pub struct LatencyJson {
    /// `--latency-steps`, when given.
    pub fixed_steps: Option<usize>,
    /// `--latency-from-work`, when given: microseconds per model mj_step.
    pub us_per_mj_step: Option<f64>,
    /// The largest latency of any plan, control steps.
    pub max_steps: usize,
    /// Plans started.
    pub plans: usize,
    /// Steps at the start with no finished plan yet (zero action).
    pub steps_without_plan: usize,
    /// Age of the plan each action came from, control steps: median and largest.
    pub plan_age_p50: Option<usize>,
    pub plan_age_max: Option<usize>,
}

impl LatencyJson {
    pub(super) fn new(run: &EpisodeArgs, stats: &LatencyStats) -> LatencyJson {
        let mut ages = stats.plan_age.clone();
        ages.sort_unstable();
        LatencyJson {
            fixed_steps: run.latency_steps,
            us_per_mj_step: run.latency_from_work,
            max_steps: stats.latency_steps.iter().copied().max().unwrap_or(0),
            plans: stats.plans,
            steps_without_plan: stats.steps_without_plan,
            plan_age_p50: ages.get(ages.len() / 2).copied(),
            plan_age_max: ages.last().copied(),
        }
    }
}

/// The planner's own physics (`--plan-timestep`, `--plan-cone`, `--plan-impratio`); left
/// out of the JSON when it plans through the world's.
#[derive(Debug, Serialize)]
pub struct PlanPhysicsJson {
    pub timestep: Option<f64>,
    pub cone: Option<&'static str>,
    pub impratio: Option<f64>,
}

impl PlanPhysicsJson {
    pub fn new(physics: &PlanPhysics) -> Option<PlanPhysicsJson> {
        (!physics.is_none()).then(|| PlanPhysicsJson {
            timestep: physics.timestep,
            cone: physics.cone.map(|c| c.name()),
            impratio: physics.impratio,
        })
    }

    /// As the table's model line shows it.
    pub fn line(&self) -> String {
        let mut parts = Vec::new();
        if let Some(t) = self.timestep {
            parts.push(format!("timestep {t} s"));
        }
        if let Some(c) = self.cone {
            parts.push(format!("{c} cone"));
        }
        if let Some(r) = self.impratio {
            parts.push(format!("impratio {r}"));
        }
        format!("   plan physics: {}", parts.join(", "))
    }
}

/// An episode planned from the world's sensors (`--estimate`).
#[derive(Debug, Serialize)]
pub struct EstimateJson {
    /// `filter` or `readings`.
    pub plan_from: &'static str,
    /// The readings' noise, times each sensor's `noise`.
    pub sensor_noise: f64,
    /// Root mean square error of the states planned from, positions (tangent space) and velocities.
    pub rms_qpos: f64,
    pub rms_qvel: f64,
}
