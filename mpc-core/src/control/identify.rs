//! Learning the model while acting, with zero neural networks: the world's realised
//! transitions (state, action, next state) say which model parameters fit it. Every
//! `every` control steps the planner re-estimates scale factors of its model by
//! minimising the prediction error of the last `window` transitions through the engine
//! (golden-section searches over each factor's logarithm in turn, a few rounds), then
//! plans through the estimate. The same seed gives the same bits on any thread count.

use std::ops::Deref;
use std::sync::Arc;

use crate::control::controller::Controller;
use crate::control::episode::{plan_step, run_schedule, Episode, Recorder, Schedule};
use crate::engine::data::{Data, State};
use crate::engine::model::{Model, Parameter};
use crate::error::{Error, Result};
use crate::planner::config::PlannerConfig;
use crate::planner::noise::source::NoiseSource;
use crate::planner::observer::Observer;
use crate::planner::sim::Sim;
use crate::planner::warm::WarmStart;
use crate::task::record::StepRecord;
use crate::task::step::step_task;
use crate::task::task_trait::Task;

/// What to identify and how often.
#[derive(Debug, Clone, PartialEq)]
pub struct Identify {
    /// The parameters whose scale factors are estimated (relative to the planner's model).
    pub parameters: Vec<Parameter>,
    /// The range searched for each, `lo..=hi`, factors > 0.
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
        if self.parameters.is_empty() {
            return Err(Error::InvalidConfig("identification needs a parameter".into()));
        }
        if self.every == 0 || self.window == 0 {
            return Err(Error::InvalidConfig("identification needs every >= 1 and window >= 1".into()));
        }
        Ok(())
    }
}

/// What an identifying episode estimated.
#[derive(Debug, Clone, PartialEq)]
pub struct Identified {
    /// `(step, factors)`: the factors in force from that step on, one per parameter; the
    /// first, at step 0, all 1 (the belief).
    pub estimates: Vec<(usize, Vec<f64>)>,
    /// Model `mj_step`s the identification itself took (its prediction errors).
    pub mj_steps: u64,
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
    scaled_all(base, &[parameter], &[factor])
}

/// `base` with each of `parameters` scaled by its factor, as its own copy.
pub fn scaled_all(base: &Model, parameters: &[Parameter], factors: &[f64]) -> Result<Model> {
    let mut model = base.try_clone()?;
    for (&parameter, &factor) in parameters.iter().zip(factors) {
        model.scale(parameter, factor)?;
    }
    Ok(model)
}

/// Nelder-Mead iterations of one estimate of several parameters at once.
pub const SIMPLEX_ITERS: u64 = 300;

/// The prediction error of `base` scaled by `exp(x)`, `x` clamped into the log range
/// (with a quadratic penalty for leaving it): what Nelder-Mead minimises.
struct LogFactorFit<'a, T> {
    base: &'a Model,
    task: &'a T,
    parameters: &'a [Parameter],
    log_range: (f64, f64),
    transitions: &'a [Transition],
    evaluations: &'a std::sync::atomic::AtomicUsize,
}

impl<T: Task> argmin::core::CostFunction for LogFactorFit<'_, T> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        self.evaluations.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let (lo, hi) = self.log_range;
        let inside: Vec<f64> = x.iter().map(|v| v.clamp(lo, hi)).collect();
        let penalty: f64 = x.iter().zip(&inside).map(|(v, c)| 1e6 * (v - c) * (v - c)).sum();
        let factors: Vec<f64> = inside.iter().map(|v| v.exp()).collect();
        let model = scaled_all(self.base, self.parameters, &factors)?;
        Ok(prediction_error(&model, self.task, self.transitions)? + penalty)
    }
}

/// Each factor in `range` (one per parameter) that together best predict
/// `transitions`, searched from `start`: [`estimate_factor`] for one parameter; for
/// several, Nelder-Mead over their logarithms (argmin), at most [`SIMPLEX_ITERS`]
/// iterations. Also returns how many prediction errors it evaluated.
pub fn estimate_factors<T: Task>(
    base: &Model,
    task: &T,
    parameters: &[Parameter],
    range: (f64, f64),
    start: &[f64],
    transitions: &[Transition],
) -> Result<(Vec<f64>, usize)> {
    if let [parameter] = parameters {
        return Ok((vec![estimate_factor(base, task, *parameter, range, transitions)?], EVALUATIONS));
    }
    let log_range = (range.0.ln(), range.1.ln());
    let x0: Vec<f64> = start.iter().map(|f| f.ln().clamp(log_range.0, log_range.1)).collect();
    // the first vertex at the start, one more per parameter, that factor x 1.5
    let simplex: Vec<Vec<f64>> = std::iter::once(x0.clone())
        .chain((0..x0.len()).map(|i| {
            let mut v = x0.clone();
            v[i] += 1.5f64.ln();
            v
        }))
        .collect();
    let evaluations = std::sync::atomic::AtomicUsize::new(0);
    let fit = LogFactorFit { base, task, parameters, log_range, transitions, evaluations: &evaluations };
    let failed = |e: argmin::core::Error| Error::Task(format!("identification failed: {e}"));
    let solver = argmin::solver::neldermead::NelderMead::new(simplex).with_sd_tolerance(1e-14).map_err(failed)?;
    let result = argmin::core::Executor::new(fit, solver)
        .configure(|state| state.max_iters(SIMPLEX_ITERS))
        .run()
        .map_err(failed)?;
    let best = argmin::core::State::get_best_param(&result.state).cloned().unwrap_or(x0);
    let factors = best.iter().map(|v| v.clamp(log_range.0, log_range.1).exp()).collect();
    Ok((factors, evaluations.into_inner()))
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

/// An MPC episode whose planner identifies `identify.parameters` as it goes: it starts
/// from `base` (its belief), re-estimates every `identify.every` steps from the world's
/// newest transitions, and plans through `base` scaled by the estimate. Returns the
/// episode and what it estimated.
#[allow(clippy::too_many_arguments)]
pub fn run_mpc_identifying<W, T, N>(
    env: &mut Data<W>,
    base: &Model,
    threads: usize,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    noise: N,
    identify: Identify,
    observer: &mut dyn Observer,
) -> Result<(Episode, Identified)>
where
    W: Deref<Target = Model>,
    T: Task + Sync,
    N: NoiseSource,
{
    identify.validate()?;
    let nu = base.nu();
    config.validate_for(nu, base.nq())?;
    let k = identify.parameters.len();
    let mut identifying = Identifying {
        sim: Sim::new(Arc::new(base.try_clone()?), threads)?,
        base,
        threads,
        task,
        config,
        identify,
        carried: Some((WarmStart::zeros(config.horizon, nu), noise)),
        estimates: vec![(0, vec![1.0; k])],
        transitions: Vec::new(),
        before: None,
        earlier_sims_mj_steps: 0,
        identify_mj_steps: 0,
    };
    let recorder = run_schedule(env, task, steps, &mut identifying, observer)?;
    let sim_mj_steps = identifying.earlier_sims_mj_steps + identifying.sim.mj_steps();
    let episode = recorder.finish(env, sim_mj_steps);
    Ok((episode, Identified { estimates: identifying.estimates, mj_steps: identifying.identify_mj_steps }))
}

/// The lock step through a model it re-estimates every `identify.every` steps from the
/// world's newest transitions; the warm start and the noise carry over from estimate to
/// estimate.
struct Identifying<'a, T, N> {
    sim: Sim<Arc<Model>>,
    base: &'a Model,
    threads: usize,
    task: &'a T,
    config: &'a PlannerConfig,
    identify: Identify,
    carried: Option<(WarmStart, N)>,
    estimates: Vec<(usize, Vec<f64>)>,
    transitions: Vec<Transition>,
    /// The state the last plan started from, for its transition.
    before: Option<State>,
    /// The planner's `mj_step`s through the models it replaced.
    earlier_sims_mj_steps: u64,
    identify_mj_steps: u64,
}

impl<W, T, N> Schedule<W> for Identifying<'_, T, N>
where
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
        let (identify, task) = (&self.identify, self.task);
        if step > 0 && step % identify.every == 0 {
            let newest = &self.transitions[self.transitions.len().saturating_sub(identify.window)..];
            let last = &self.estimates.last().expect("the belief is the first").1;
            let (factors, evaluations) =
                estimate_factors(self.base, task, &identify.parameters, identify.range, last, newest)?;
            self.identify_mj_steps += (evaluations * newest.len() * task.frame_skip()) as u64;
            self.earlier_sims_mj_steps += self.sim.mj_steps();
            self.sim = Sim::new(Arc::new(scaled_all(self.base, &identify.parameters, &factors)?), self.threads)?;
            self.estimates.push((step, factors));
        }
        let start = env.snapshot();
        let (warm, noise) = self.carried.take().expect("the warm start and noise carry over");
        let mut controller = Controller::resume(&mut self.sim, task, self.config.clone(), noise, warm)?;
        let action = plan_step(&mut controller, &start, step, recorder, observer);
        self.carried = Some(controller.into_parts());
        self.before = Some(start);
        action
    }

    fn after(&mut self, _: usize, _: &mut Data<W>, record: &StepRecord) -> Result<()> {
        let before = self.before.take().expect("a plan before every step");
        let after = (record.qpos.clone(), record.qvel.clone());
        self.transitions.push(Transition { before, action: record.action.clone(), after });
        Ok(())
    }
}
