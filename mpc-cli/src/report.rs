//! What a run prints: the chapter's table, or one JSON object; and the trajectory CSV.

use std::fmt::Write;

use mpc_core::{BuiltinTask, LatencyStats, Metrics, RealtimeStats, Task, TaskName};
use serde::Serialize;

use crate::args::RunArgs;
use crate::play::{ModelSource, Played};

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

/// Every parameter of the run and its results.
#[derive(Debug, Serialize)]
pub struct Report {
    pub task: &'static str,
    pub seed: u64,
    pub method: String,
    #[serde(rename = "break")]
    pub break_: Option<&'static str>,
    pub horizon: usize,
    pub samples: usize,
    pub iters: usize,
    pub init_std: f64,
    pub elite_frac: f64,
    pub temperature: f64,
    /// The preset the settings started from, if any (`--preset`).
    pub preset: Option<&'static str>,
    pub noise: &'static str,
    pub beta: f64,
    pub keep_elites: f64,
    pub nominal: bool,
    pub knots: usize,
    pub interp: &'static str,
    pub steps: usize,
    pub model: String,
    /// The MuJoCo release that ran it, e.g. "2.2.2".
    pub mujoco: String,
    /// The planner's own model, when it differs from the world's.
    pub plan_model: Option<String>,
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
    fn new(stats: &RealtimeStats) -> RealtimeJson {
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
    fn new(run: &RunArgs, stats: &LatencyStats) -> LatencyJson {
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

impl Report {
    pub fn new(run: &RunArgs, seed: u64, model: &ModelSource, played: &Played, task: &BuiltinTask) -> Report {
        let (config, mpc, random) = (&played.config, &played.mpc, &played.random);
        let threshold = task.success_threshold();
        Report {
            task: task.name().name(),
            seed,
            method: config.method.to_string(),
            break_: run.break_.map(|b| b.name()),
            horizon: config.horizon,
            samples: config.samples,
            iters: config.iters,
            init_std: config.init_std,
            elite_frac: config.elite_frac,
            temperature: config.temperature,
            preset: run.preset.map(|p| mpc_core::Preset::from(p).name()),
            noise: config.noise.name(),
            beta: config.beta,
            keep_elites: config.keep_elites,
            nominal: config.nominal,
            knots: config.knots,
            interp: config.interp.name(),
            steps: run.steps,
            model: model.to_string(),
            mujoco: mpc_core::mujoco::loaded_version(),
            plan_model: run.plan_model.as_ref().map(|p| p.display().to_string()),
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

    /// The opt-in settings that are on, for the table's header line; empty for the chapter's.
    fn options(&self) -> String {
        let mut s = String::new();
        if self.task != TaskName::Cartpole.name() {
            let _ = write!(s, " task={}", self.task);
        }
        if let Some(l) = &self.latency {
            match (l.fixed_steps, l.us_per_mj_step) {
                (Some(steps), _) => _ = write!(s, " latency={steps}"),
                (None, Some(us)) => _ = write!(s, " latency=work({us}us/mj_step)->{}", l.max_steps),
                (None, None) => {}
            }
        }
        if self.realtime.is_some() {
            s += " realtime";
        }
        if let Some(id) = &self.identify {
            let last = id.estimates.last().map(|e| e.1.clone()).unwrap_or_default();
            let last: Vec<String> = last.iter().map(|f| format!("{f:.4}")).collect();
            let _ = write!(s, " identify={}(last {})", id.parameters.join(","), last.join(","));
        }
        if !self.ensemble.is_empty() {
            let (k, risk) = (self.members.unwrap_or(0), self.risk.as_deref().unwrap_or("mean"));
            let _ = write!(s, " ensemble={}(K={k},risk={risk})", self.ensemble.join(","));
        }
        if let Some(preset) = self.preset {
            let _ = write!(s, " preset={preset}");
        }
        if self.noise != "white" {
            let _ = write!(s, " noise={}(beta={})", self.noise, self.beta);
        }
        if self.keep_elites > 0.0 {
            let _ = write!(s, " keep_elites={}", self.keep_elites);
        }
        if self.nominal {
            s += " nominal";
        }
        if self.knots > 0 {
            let _ = write!(s, " knots={}({})", self.knots, self.interp);
        }
        s
    }

    pub fn json(&self) -> String {
        serde_json::to_string(self).expect("a report of plain numbers and strings serialises")
    }

    /// The chapter's table, then the first upright step, the wall time and the work done.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let brk = self.break_.map(|b| format!("  --break {b}")).unwrap_or_default();
        let _ = writeln!(
            s,
            "# ch3.9 mpc  seed={} method={} H={} N={} iters={} init_std={} elite_frac={} temperature={} steps={}{}{brk}",
            self.seed,
            self.method,
            self.horizon,
            self.samples,
            self.iters,
            self.init_std,
            self.elite_frac,
            self.temperature,
            self.steps,
            self.options()
        );
        let _ = writeln!(s, "\n{:24}{:>9}{:>14}", "", "mean cost", "upright frac");
        let _ =
            writeln!(s, "{:24}{:9.3}{:14.2}", self.method.to_uppercase(), self.mpc.mean_cost, self.mpc.upright_frac);
        let _ = writeln!(s, "{:24}{:9.3}{:14.2}", "random (no plan)", self.random.mean_cost, self.random.upright_frac);
        let first = self.mpc.first_upright_step.map_or("never".to_string(), |t| t.to_string());
        if self.task == TaskName::Cartpole.name() {
            let _ = writeln!(s, "\nupright (cos >= 0.9) first at step: {first}");
        } else {
            let summary = self.task.parse::<TaskName>().map(TaskName::summary).unwrap_or_default();
            let yes = |b: bool| if b { "yes" } else { "no" };
            let _ = writeln!(
                s,
                "\n(for the {}, \"upright frac\" is the settle window's share at its threshold)",
                self.task
            );
            let _ = writeln!(s, "progress at threshold first at step: {first}");
            let _ = writeln!(s, "success: MPC {}, random {}  ({summary})", yes(self.success), yes(self.random_success));
        }
        let _ = writeln!(
            s,
            "MPC episode wall-clock: {:.3} s   mj_step calls: {} (model {} + world {})   {:.3} us per mj_step",
            self.wall_s,
            self.mj_steps,
            self.sim_mj_steps,
            self.env_mj_steps,
            1e6 * self.wall_s / self.mj_steps.max(1) as f64
        );
        if let Some(rt) = &self.realtime {
            let age = |a: Option<usize>| a.map_or("-".into(), |a| a.to_string());
            let _ = writeln!(
                s,
                "real time: {} plans ({:.1}/s), plan age p50 {} p99 {} control steps, {} ticks without a new plan, {} late",
                rt.plans,
                rt.plans_per_s,
                age(rt.plan_age_p50),
                age(rt.plan_age_p99),
                rt.ticks_without_new_plan,
                rt.late_ticks
            );
        }
        let plan_model = self.plan_model.as_ref().map(|p| format!("   plan model: {p}")).unwrap_or_default();
        let _ = writeln!(s, "model: {}{plan_model}   MuJoCo {}", self.model, self.mujoco);
        if self.diverged_rollouts > 0 {
            let _ = writeln!(s, "diverged rollouts (scored as infinitely bad): {}", self.diverged_rollouts);
        }
        s
    }
}
