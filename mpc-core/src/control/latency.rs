//! Planning that takes time, made reproducible. A robot does not wait while the planner
//! thinks: a plan started from the state measured at control step `k` is finished, and
//! usable, only at step `k + L`. Until then the world runs on the newest finished plan,
//! read at the time it is now (a plan made at `k0` and read at `k` gives its action
//! `k - k0`), and the planner starts its next plan as soon as the last is done, from
//! the newest state. `L` is a number of control steps, fixed or derived from the plan's
//! own model work at a stated cost per `mj_step`, never from a clock: the same seed
//! gives the same bits on any machine and thread count. With `L = 0` this is exactly
//! [`crate::run_mpc`].
//!
//! A plan made from the state at `k` is used from `k + L`, after `L` actions it did not
//! choose. With [`PlannerConfig::compensate_latency`] the planner looks ahead instead:
//! it rolls the measured state forward through its model with the actions the world
//! will apply until `k + L` ([`predict`]), plans from there, and the plan's first action
//! is the one for step `k + L`.

use std::ops::Deref;

use crate::control::episode::{run_schedule, Episode, Recorder, Schedule};
use crate::control::timed_plan::{warm_start_from, TimedPlan};
use crate::engine::data::Data;
use crate::engine::data::State;
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::planner::config::PlannerConfig;
use crate::planner::noise::source::NoiseSource;
use crate::planner::observer::Observer;
use crate::planner::plan::plan;
use crate::planner::sim::Sim;
use crate::task::retimed::Retimed;
use crate::task::step::step_task;
use crate::task::task_trait::Task;

/// How long a plan takes, in control steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Latency {
    /// Every plan takes this many control steps (0: the lock-step chapter loop).
    Steps(usize),
    /// A plan takes its own model work (`mj_step`s) at this many microseconds each,
    /// rounded up to whole control steps (at least one).
    FromWork {
        /// Microseconds per model `mj_step`.
        us_per_mj_step: f64,
    },
}

impl Latency {
    /// `Err` unless the latency is usable with `config`: a finite positive cost per step,
    /// and for a fixed `L` a horizon that covers the plan's whole use (`2 L <= H`: a plan
    /// is read from action `L` to action `2 L - 1`).
    pub fn validate(&self, config: &PlannerConfig) -> Result<()> {
        match *self {
            Latency::Steps(l) => covered(l, config.horizon),
            Latency::FromWork { us_per_mj_step } if us_per_mj_step.is_finite() && us_per_mj_step > 0.0 => Ok(()),
            Latency::FromWork { us_per_mj_step } => Err(Error::InvalidConfig(format!(
                "the cost per mj_step must be finite and > 0 us, got {us_per_mj_step}"
            ))),
        }
    }

    /// The control steps a plan of `work` model `mj_step`s takes, at `period_s` seconds a step.
    pub fn steps(&self, work: u64, period_s: f64) -> usize {
        match *self {
            Latency::Steps(l) => l,
            Latency::FromWork { us_per_mj_step } => {
                ((work as f64 * us_per_mj_step * 1e-6 / period_s).ceil() as usize).max(1)
            }
        }
    }
}

fn covered(latency: usize, horizon: usize) -> Result<()> {
    if 2 * latency > horizon {
        return Err(Error::InvalidConfig(format!(
            "a latency of {latency} control steps needs a horizon of at least {} (a plan is used from its action {latency} to {}), got {horizon}",
            2 * latency,
            2 * latency - 1
        )));
    }
    Ok(())
}

/// What the latency did over an episode.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LatencyStats {
    /// Plans started.
    pub plans: usize,
    /// Each plan's latency, control steps, in order.
    pub latency_steps: Vec<usize>,
    /// Control steps at the start that ran with no finished plan (zero action).
    pub steps_without_plan: usize,
    /// The age of the plan each step's action came from, control steps (none for the
    /// steps without a plan).
    pub plan_age: Vec<usize>,
}

/// Where the world will be after `actions`, one control step each from `state`, as
/// `data` (the planner's model) predicts it: the delay compensation's look-ahead.
pub fn predict<M, T>(data: &mut Data<M>, task: &T, state: &State, actions: &[Vec<f64>]) -> Result<State>
where
    M: Deref<Target = Model>,
    T: Task,
{
    data.restore(state)?;
    for action in actions {
        step_task(data, task, action)?;
    }
    Ok(data.snapshot())
}

/// [`crate::run_mpc_with`] with each plan taking `latency`: the planner plans back to
/// back from the newest measured state, the world takes each step's action from the
/// newest finished plan at that plan's age.
#[allow(clippy::too_many_arguments)]
pub fn run_mpc_with_latency<M, T, N>(
    env: &mut Data<M>,
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    noise: N,
    latency: Latency,
    observer: &mut dyn Observer,
) -> Result<(Episode, LatencyStats)>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
    N: NoiseSource,
{
    let nu = sim.model().nu();
    config.validate_for(nu, sim.model().nq())?;
    latency.validate(config)?;
    let sim_start = sim.mj_steps();
    let mut delayed = Delayed {
        period_s: env.model().timestep() * task.frame_skip() as f64, // the world's control period
        planning: sim.planning_task(task), // the world's actions meanwhile, as the planner steps them
        ranges: sim.model().ctrl_ranges().to_vec(),
        nu,
        sim,
        task,
        config,
        noise,
        latency,
        stats: LatencyStats::default(),
        newest: None,
        in_flight: None,
    };
    let recorder = run_schedule(env, task, steps, &mut delayed, observer)?;
    let sim_mj_steps = delayed.sim.mj_steps() - sim_start;
    Ok((recorder.finish(env, sim_mj_steps), delayed.stats))
}

/// The schedule of plans that take time: each step's action from the newest finished
/// plan, a new plan started from the newest state as soon as the last is done.
struct Delayed<'a, M: Deref<Target = Model>, T, N> {
    sim: &'a mut Sim<M>,
    task: &'a T,
    planning: Retimed<'a, T>,
    config: &'a PlannerConfig,
    noise: N,
    latency: Latency,
    period_s: f64,
    ranges: Vec<(f64, f64)>,
    nu: usize,
    stats: LatencyStats,
    newest: Option<TimedPlan>,
    /// A plan started and the step it is ready at.
    in_flight: Option<(usize, TimedPlan)>,
}

impl<M, W, T, N> Schedule<W> for Delayed<'_, M, T, N>
where
    M: Deref<Target = Model> + Send,
    W: Deref<Target = Model>,
    T: Task + Sync,
    N: NoiseSource,
{
    fn action(
        &mut self,
        step: usize,
        env: &mut Data<W>,
        recorder: &mut Recorder,
        observer: &mut dyn Observer,
    ) -> Result<Vec<f64>> {
        let (config, nu) = (self.config, self.nu);
        if self.in_flight.as_ref().is_some_and(|(ready, plan)| *ready <= step && plan.tick <= step) {
            self.newest = self.in_flight.take().map(|(_, plan)| plan);
        }
        if self.in_flight.is_none() {
            let measured = env.snapshot();
            // with compensation, plan for the step the plan will be ready at: the last
            // plan's latency ahead (a fixed L is known), with the actions used until then
            let ahead = if config.compensate_latency {
                self.stats.latency_steps.last().map_or(expected(self.latency), |&l| l)
            } else {
                0
            };
            let start = if ahead == 0 {
                measured
            } else {
                let meanwhile: Vec<Vec<f64>> =
                    (step..step + ahead).map(|k| action_of(self.newest.as_ref(), k, &self.ranges, nu)).collect();
                predict(self.sim.data_mut(), &self.planning, &measured, &meanwhile)?
            };
            let started = step + ahead;
            let warm = warm_start_from(self.newest.as_ref(), started, config.horizon, nu);
            let work_before = self.sim.mj_steps();
            let planned = plan(self.sim, self.task, &start, &warm, config, &mut self.noise, observer)?;
            observer.on_plan(started, &start, &planned); // the step its first action is for
            recorder.diverged(planned.diverged);
            let l = self.latency.steps(self.sim.mj_steps() - work_before, self.period_s);
            covered(l, config.horizon)?;
            self.stats.plans += 1;
            self.stats.latency_steps.push(l);
            let finished = TimedPlan { tick: started, mean: planned.mean, elites: planned.elites };
            if l == 0 {
                // only a fixed L of 0, which looks no step ahead: usable now
                self.newest = Some(finished);
            } else {
                self.in_flight = Some((step + l, finished));
            }
        }
        match &self.newest {
            Some(p) => self.stats.plan_age.push(step - p.tick),
            None => self.stats.steps_without_plan += 1,
        }
        Ok(action_of(self.newest.as_ref(), step, &self.ranges, nu))
    }
}

/// The action for `step`: the newest finished plan's at its age (zeros before the first;
/// [`covered`] keeps every step within its plan's horizon).
fn action_of(newest: Option<&TimedPlan>, step: usize, ranges: &[(f64, f64)], nu: usize) -> Vec<f64> {
    newest.and_then(|p| p.action(step, ranges)).unwrap_or_else(|| vec![0.0; nu])
}

/// The latency a compensated plan is first predicted for, before any plan has been
/// timed: a fixed L, or one control step.
fn expected(latency: Latency) -> usize {
    match latency {
        Latency::Steps(l) => l,
        Latency::FromWork { .. } => 1,
    }
}
