//! The report's parts that are objects of their own: the metrics of an episode, and the
//! sections only some runs have (real time, identification, latency, planning physics,
//! planning from sensors).

use serde::Serialize;

use crate::control::latency::{Latency, LatencyStats};
use crate::control::realtime::RealtimeStats;
use crate::planner::plan_physics::PlanPhysics;
use crate::task::record::Metrics;

/// An episode's metrics ([`Metrics`]), as the JSON names them.
#[derive(Debug, Serialize)]
pub struct MetricsJson {
    /// The mean cost per control step.
    pub mean_cost: f64,
    /// The share of the last quarter at or above the task's threshold.
    pub upright_frac: f64,
    /// The first step at or above it, if any.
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
    /// Plans finished.
    pub plans: usize,
    /// Plans finished per wall-clock second.
    pub plans_per_s: f64,
    /// Age of the plan each tick's action came from, control steps: median and 99th percentile.
    pub plan_age_p50: Option<usize>,
    /// The 99th percentile.
    pub plan_age_p99: Option<usize>,
    /// Ticks at which no plan newer than the last tick's was ready (the first ticks included).
    pub ticks_without_new_plan: usize,
    /// Ticks that started more than a control period late.
    pub late_ticks: usize,
    /// Age of the measured state each tick's plan started from, control steps: the plan's
    /// age plus the lead a compensating plan predicted; median and 99th percentile.
    pub state_age_p50: Option<usize>,
    /// The 99th percentile.
    pub state_age_p99: Option<usize>,
    /// Each plan's work, milliseconds from taking its state to handing the plan over:
    /// median and 99th percentile. Over the control period, plans come late.
    pub plan_ms_p50: Option<f64>,
    /// The 99th percentile.
    pub plan_ms_p99: Option<f64>,
}

impl RealtimeJson {
    /// What `stats` saw, its plan ages as quantiles.
    pub fn new(stats: &RealtimeStats) -> RealtimeJson {
        let (plan_age_p50, plan_age_p99) = quantiles(stats.plan_age.clone());
        let (state_age_p50, state_age_p99) = quantiles(stats.state_age.clone());
        let (plan_ms_p50, plan_ms_p99) = quantiles(stats.plan_time.iter().map(|t| t.as_secs_f64() * 1e3).collect());
        RealtimeJson {
            plans: stats.plans,
            plans_per_s: stats.plans as f64 / stats.wall_s.max(1e-9),
            plan_age_p50,
            plan_age_p99,
            ticks_without_new_plan: stats.ticks_without_new_plan,
            late_ticks: stats.late_ticks,
            state_age_p50,
            state_age_p99,
            plan_ms_p50,
            plan_ms_p99,
        }
    }
}

/// The median and the 99th percentile of `values` (the nearest rank), none if empty.
fn quantiles<T: Copy + PartialOrd>(mut values: Vec<T>) -> (Option<T>, Option<T>) {
    values.sort_unstable_by(|a, b| a.partial_cmp(b).expect("no NaN: counts and durations"));
    let at = |q: f64| values.get(((q * (values.len().max(1) - 1) as f64).round()) as usize).copied();
    (at(0.5), at(0.99))
}

/// The identification over the episode.
#[derive(Debug, Serialize)]
pub struct IdentifyJson {
    /// The parameters identified, by name.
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
    /// The same, the largest.
    pub plan_age_max: Option<usize>,
}

impl LatencyJson {
    /// What the latency model `latency` did (`stats`).
    pub fn new(latency: Latency, stats: &LatencyStats) -> LatencyJson {
        let mut ages = stats.plan_age.clone();
        ages.sort_unstable();
        let (fixed_steps, us_per_mj_step) = match latency {
            Latency::Steps(l) => (Some(l), None),
            Latency::FromWork { us_per_mj_step } => (None, Some(us_per_mj_step)),
        };
        LatencyJson {
            fixed_steps,
            us_per_mj_step,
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
    /// The planner's timestep, seconds.
    pub timestep: Option<f64>,
    /// Its friction cone (`pyramidal`, `elliptic`).
    pub cone: Option<&'static str>,
    /// Its `impratio`.
    pub impratio: Option<f64>,
}

impl PlanPhysicsJson {
    /// `physics`, or none where the planner keeps the world's.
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
    /// The same, velocities.
    pub rms_qvel: f64,
}
