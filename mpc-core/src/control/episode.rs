//! The receding-horizon loop, the no-plan baseline, and the numbers they are judged by;
//! and the `Recorder` every episode runner keeps them with: a runner differs from
//! another only in where each step's action comes from (a plan made now, one made L steps
//! ago, the agent's thread, a model it re-identifies), the record of what the world did
//! is this one.

use std::ops::Deref;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::control::controller::Controller;
use crate::engine::data::{Data, State};
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::planner::config::PlannerConfig;
use crate::planner::noise::source::NoiseSource;
use crate::planner::observer::Observer;
use crate::planner::sim::Sim;
use crate::task::record::{Metrics, StepRecord};
use crate::task::step::step_task;
use crate::task::task_trait::Task;

/// Steps of room reserved up front: a longer episode grows its record as it goes, so a
/// huge `steps` costs time, not an allocation failure at the start.
const PREALLOCATED_STEPS: usize = 1 << 12;

/// A realised episode.
#[derive(Debug, Clone, PartialEq)]
pub struct Episode {
    /// One record per control step.
    pub steps: Vec<StepRecord>,
    /// `mj_step` calls on the model (`sim`).
    pub sim_mj_steps: u64,
    /// `mj_step` calls on the world (`env`).
    pub env_mj_steps: u64,
    /// Rollouts that diverged (NaN/inf) and were scored as infinitely bad.
    pub diverged_rollouts: usize,
}

impl Episode {
    /// Costs of the realised steps.
    pub fn costs(&self) -> Vec<f64> {
        self.steps.iter().map(|s| s.cost).collect()
    }
    /// Progress readouts of the realised steps.
    pub fn progress(&self) -> Vec<f64> {
        self.steps.iter().map(|s| s.progress).collect()
    }
    /// Summary numbers against a success threshold on the progress readout.
    pub fn metrics(&self, threshold: f64) -> Metrics {
        Metrics::of(&self.costs(), &self.progress(), threshold)
    }
}

/// The baseline's generator: same seed, its own stream, so the baseline does not depend
/// on how many draws the planner consumed.
pub fn baseline_rng(seed: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(1);
    rng
}

// region: control
/// Advances the world one control step with `action` and records the realised step
/// (`step` only names it in an error): your own loop around a [`Controller`] uses this
/// to score what happened.
pub fn advance_world<M, T>(env: &mut Data<M>, task: &T, action: &[f64], step: usize) -> Result<StepRecord>
where
    M: Deref<Target = Model>,
    T: Task,
{
    task.disturb(env);
    step_task(env, task, action)?;
    if env.diverged() {
        return Err(Error::WorldDiverged { step, message: "NaN, inf or a huge value in the world's state".into() });
    }
    let applied = env.ctrl().to_vec();
    Ok(StepRecord {
        cost: task.state_cost(env, &applied),
        progress: task.progress(env),
        action: applied,
        qpos: env.qpos().to_vec(),
        qvel: env.qvel().to_vec(),
    })
}

/// One tick of the receding-horizon loop: plan from the true state of `env`, show the
/// plan to `observer`, apply its first action to `env`, score the realised step and show
/// that too. Returns the state planned from, the step, and how many rollouts diverged.
pub(crate) fn control_step<M, W, T, N>(
    controller: &mut Controller<'_, M, T, N>,
    env: &mut Data<W>,
    task: &T,
    step: usize,
    observer: &mut dyn Observer,
) -> Result<(State, StepRecord, usize)>
where
    M: Deref<Target = Model> + Send,
    W: Deref<Target = Model>,
    T: Task + Sync,
    N: NoiseSource,
{
    let start = env.snapshot();
    let (record, diverged) = control_step_from(controller, env, task, step, &start, observer)?;
    Ok((start, record, diverged))
}

/// [`control_step`] planning from `belief` instead of the true state (an estimate of it,
/// say). Returns the step and how many rollouts diverged.
pub(crate) fn control_step_from<M, W, T, N>(
    controller: &mut Controller<'_, M, T, N>,
    env: &mut Data<W>,
    task: &T,
    step: usize,
    belief: &State,
    observer: &mut dyn Observer,
) -> Result<(StepRecord, usize)>
where
    M: Deref<Target = Model> + Send,
    W: Deref<Target = Model>,
    T: Task + Sync,
    N: NoiseSource,
{
    let action = controller.act(belief, observer)?;
    let planned = controller.last_plan().expect("act just planned");
    observer.on_plan(step, belief, planned);
    let diverged = planned.diverged;
    let record = advance_world(env, task, &action, step)?;
    observer.on_step(step, &record);
    Ok((record, diverged))
}

/// One receding-horizon episode: plan from the TRUE state of `env`, execute the plan's
/// first action on `env`, score the realised step with the same `state_cost`, shift the
/// plan one tick, repeat. The planner only touches `sim`; `env` only advances here.
/// The noise is `config.noise` for `seed` ([`crate::SeededNoise`], white, by default);
/// [`run_mpc_with`] takes any source.
pub fn run_mpc<M, T>(
    env: &mut Data<M>,
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    seed: u64,
    observer: &mut dyn Observer,
) -> Result<Episode>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
{
    run_mpc_with(env, sim, task, config, steps, config.noise.seeded(seed, config.beta), observer)
}

/// [`run_mpc`] with the planner's draws from `noise`.
pub fn run_mpc_with<M, T, N>(
    env: &mut Data<M>,
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    noise: N,
    observer: &mut dyn Observer,
) -> Result<Episode>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
    N: NoiseSource,
{
    let mut recorder = Recorder::start(env, task, steps)?;
    let sim_start = sim.mj_steps();
    let mut controller = Controller::new(sim, task, config.clone(), noise)?;
    for step in 0..steps {
        let (_, record, diverged) = control_step(&mut controller, env, task, step, observer)?;
        recorder.keep(record, diverged);
    }
    let sim_mj_steps = controller.mj_steps() - sim_start;
    Ok(recorder.finish(env, sim_mj_steps))
}

/// The no-plan baseline: uniform-random actions from the same start, for the same number
/// of steps, from its own seeded generator. Each action is uniform over its actuator's
/// `ctrlrange`, or [-1, 1] where the actuator is unlimited.
pub fn run_random<M, T>(env: &mut Data<M>, task: &T, steps: usize, seed: u64) -> Result<Episode>
where
    M: Deref<Target = Model>,
    T: Task,
{
    let mut rng = baseline_rng(seed);
    let mut recorder = Recorder::start(env, task, steps)?;
    let nu = env.model().nu();
    let mut action = vec![0.0; nu];
    for step in 0..steps {
        for (a, &(lo, hi)) in action.iter_mut().zip(env.model().ctrl_ranges()) {
            let (lo, hi) = if lo.is_finite() && hi.is_finite() { (lo, hi) } else { (-1.0, 1.0) };
            *a = rng.random_range(lo..=hi);
        }
        recorder.advance(env, task, &action, step, &mut ())?;
    }
    Ok(recorder.finish(env, 0))
}
// endregion: control

/// The record of one episode of the world, from its start: the realised steps, the
/// world's `mj_step`s since then, and the planner's rollouts that diverged.
#[derive(Debug)]
pub(crate) struct Recorder {
    steps: Vec<StepRecord>,
    env_start: u64,
    diverged_rollouts: usize,
}

impl Recorder {
    /// Puts `env` into the task's start state and starts counting, with room for `steps`.
    pub(crate) fn start<W, T>(env: &mut Data<W>, task: &T, steps: usize) -> Result<Recorder>
    where
        W: Deref<Target = Model>,
        T: Task,
    {
        task.reset(env)?;
        let env_start = env.mj_steps();
        Ok(Recorder { steps: Vec::with_capacity(steps.min(PREALLOCATED_STEPS)), env_start, diverged_rollouts: 0 })
    }

    /// Advances the world one control step with `action` ([`advance_world`]), shows the
    /// step to `observer` and keeps it.
    pub(crate) fn advance<W, T>(
        &mut self,
        env: &mut Data<W>,
        task: &T,
        action: &[f64],
        step: usize,
        observer: &mut dyn Observer,
    ) -> Result<()>
    where
        W: Deref<Target = Model>,
        T: Task,
    {
        let record = advance_world(env, task, action, step)?;
        observer.on_step(step, &record);
        self.steps.push(record);
        Ok(())
    }

    /// Keeps a step the world already took, and the rollouts of its plan that diverged.
    pub(crate) fn keep(&mut self, record: StepRecord, diverged_rollouts: usize) {
        self.steps.push(record);
        self.diverged_rollouts += diverged_rollouts;
    }

    /// Counts rollouts that diverged in a plan whose step is kept apart from it.
    pub(crate) fn diverged(&mut self, rollouts: usize) {
        self.diverged_rollouts += rollouts;
    }

    /// The episode: the steps kept, the world's `mj_step`s since the start, and the
    /// planner's `sim_mj_steps`.
    pub(crate) fn finish<W: Deref<Target = Model>>(self, env: &Data<W>, sim_mj_steps: u64) -> Episode {
        Episode {
            steps: self.steps,
            sim_mj_steps,
            env_mj_steps: env.mj_steps() - self.env_start,
            diverged_rollouts: self.diverged_rollouts,
        }
    }
}
