//! Learning the model while acting, with zero neural networks: the world's realised
//! transitions (state, action, next state) say which model parameter fits it. Every
//! `every` control steps the planner re-estimates one scale factor of its model by
//! minimising the prediction error of the last `window` transitions through the engine
//! (a golden-section search over the factor's logarithm), then plans through the
//! estimate. The same seed gives the same bits on any thread count.

use std::ops::Deref;
use std::sync::Arc;

use crate::config::PlannerConfig;
use crate::episode::{advance_world, Episode, PREALLOCATED_STEPS};
use crate::error::{Error, Result};
use crate::mujoco::{Data, Model, Parameter, State};
use crate::noise::NoiseSource;
use crate::observer::Observer;
use crate::planner::plan;
use crate::sim::Sim;
use crate::task::{step_task, Task};
use crate::warm::WarmStart;

/// What to identify and how often.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Identify {
    /// The parameter whose scale factor is estimated (relative to the planner's model).
    pub parameter: Parameter,
    /// The range searched, `lo..=hi`, factors > 0.
    pub range: (f64, f64),
    /// Re-estimate every this many control steps.
    pub every: usize,
    /// From at most this many of the newest transitions.
    pub window: usize,
}

impl Identify {
    /// `Err` unless the range is finite, positive and not inverted, and `every` and `window` are >= 1.
    pub fn validate(&self) -> Result<()> {
        let (lo, hi) = self.range;
        if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo <= hi) {
            return Err(Error::InvalidConfig(format!("the range {lo}..{hi} must be finite, > 0 and not inverted")));
        }
        if self.every == 0 || self.window == 0 {
            return Err(Error::InvalidConfig("identification needs every >= 1 and window >= 1".into()));
        }
        Ok(())
    }
}

/// One realised transition of the world.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// The full state before the step.
    pub before: State,
    /// The action applied (clipped).
    pub action: Vec<f64>,
    /// Positions and velocities after the step.
    pub after: (Vec<f64>, Vec<f64>),
}

/// Sum of squared differences between `model`'s prediction of each transition and what
/// the world did (positions and velocities after the step).
pub fn prediction_error<T: Task>(model: &Model, task: &T, transitions: &[Transition]) -> Result<f64> {
    let mut data = Data::new(model)?;
    let mut total = 0.0;
    for t in transitions {
        data.restore(&t.before)?;
        step_task(&mut data, task, &t.action)?;
        let sq = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>();
        total += sq(data.qpos(), &t.after.0) + sq(data.qvel(), &t.after.1);
    }
    Ok(if total.is_finite() { total } else { f64::INFINITY })
}

/// `base` with `parameter` scaled by `factor`, as its own copy.
pub fn scaled(base: &Model, parameter: Parameter, factor: f64) -> Result<Model> {
    let mut model = base.try_clone()?;
    model.scale(parameter, factor)?;
    Ok(model)
}

/// Prediction-error evaluations of one estimate: two to open the bracket, one per narrowing.
pub const EVALUATIONS: usize = 2 + NARROWINGS;
const NARROWINGS: usize = 40;

/// The factor in `range` whose scaled `base` best predicts `transitions`: golden-section
/// search over log(factor), 40 narrowings (the bracket shrinks by 0.618 each).
pub fn estimate_factor<T: Task>(
    base: &Model,
    task: &T,
    parameter: Parameter,
    range: (f64, f64),
    transitions: &[Transition],
) -> Result<f64> {
    const INV_PHI: f64 = 0.618_033_988_749_894_9;
    let error = |log_f: f64| prediction_error(&scaled(base, parameter, log_f.exp())?, task, transitions);
    let (mut a, mut b) = (range.0.ln(), range.1.ln());
    let (mut c, mut d) = (b - INV_PHI * (b - a), a + INV_PHI * (b - a));
    let (mut fc, mut fd) = (error(c)?, error(d)?);
    for _ in 0..NARROWINGS {
        if fc <= fd {
            (b, d, fd) = (d, c, fc);
            c = b - INV_PHI * (b - a);
            fc = error(c)?;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + INV_PHI * (b - a);
            fd = error(d)?;
        }
    }
    Ok(((a + b) / 2.0).exp())
}

/// An MPC episode whose planner identifies `identify.parameter` as it goes: it starts
/// from `base` (its belief), re-estimates every `identify.every` steps from the world's
/// newest transitions, and plans through `base` scaled by the estimate. Returns the
/// episode, the estimates `(step, factor)` (the first, at step 0, is 1: the belief), and
/// the `mj_step`s the identification itself took.
#[allow(clippy::too_many_arguments)]
pub fn run_mpc_identifying<W, T, N>(
    env: &mut Data<W>,
    base: &Model,
    threads: usize,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    mut noise: N,
    identify: Identify,
    observer: &mut dyn Observer,
) -> Result<(Episode, Vec<(usize, f64)>, u64)>
where
    W: Deref<Target = Model>,
    T: Task + Sync,
    N: NoiseSource,
{
    identify.validate()?;
    let nu = base.nu();
    config.validate_for(nu, base.nq())?;
    task.reset(env)?;
    let env_start = env.mj_steps();
    let mut sim = Sim::new(Arc::new(base.try_clone()?), threads)?;
    let (mut sim_mj_steps, mut diverged_rollouts) = (0, 0);
    let mut warm = WarmStart::zeros(config.horizon, nu);
    let mut estimates = vec![(0, 1.0)];
    let mut transitions: Vec<Transition> = Vec::new();
    let mut identify_mj_steps = 0;
    let mut records = Vec::with_capacity(steps.min(PREALLOCATED_STEPS));
    for step in 0..steps {
        if step > 0 && step % identify.every == 0 {
            let newest = &transitions[transitions.len().saturating_sub(identify.window)..];
            let factor = estimate_factor(base, task, identify.parameter, identify.range, newest)?;
            estimates.push((step, factor));
            identify_mj_steps += (EVALUATIONS * newest.len() * task.frame_skip()) as u64;
            sim_mj_steps += sim.mj_steps();
            sim = Sim::new(Arc::new(scaled(base, identify.parameter, factor)?), threads)?;
        }
        let start = env.snapshot();
        let planned = plan(&mut sim, task, &start, &warm, config, &mut noise, observer)?;
        observer.on_plan(step, &start, &planned);
        diverged_rollouts += planned.diverged;
        warm.mean.assign(&planned.mean);
        warm.elites = planned.elites;
        let action: Vec<f64> =
            warm.mean.row(0).iter().zip(base.ctrl_ranges()).map(|(a, &(lo, hi))| a.clamp(lo, hi)).collect();
        warm.shift();
        let record = advance_world(env, task, &action, step)?;
        observer.on_step(step, &record);
        transitions.push(Transition {
            before: start,
            action: record.action.clone(),
            after: (record.qpos.clone(), record.qvel.clone()),
        });
        records.push(record);
    }
    sim_mj_steps += sim.mj_steps();
    let episode = Episode { steps: records, sim_mj_steps, env_mj_steps: env.mj_steps() - env_start, diverged_rollouts };
    Ok((episode, estimates, identify_mj_steps))
}
