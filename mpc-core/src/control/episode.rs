//! The receding-horizon loop, the no-plan baseline, and the numbers they are judged by;
//! and the one loop every episode runner is (`run_schedule`), with the `Recorder` it
//! keeps: a runner differs from another only in its `Schedule`, where each step's
//! action comes from (a plan made now, one made L steps ago, the agent's thread, a model
//! it re-identifies, an estimate of the state); the loop and the record of what the world
//! did are these.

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

/// Where each control step's action comes from: the one thing an episode runner adds
/// to the loop every runner shares ([`run_schedule`]). A plan now (the chapter's, and
/// identification's through the model it re-estimates), the newest finished plan at its
/// age (latency, real time), a plan from an estimate of the state (sensing), or none (the
/// baseline's random actions).
pub(crate) trait Schedule<W: Deref<Target = Model>> {
    /// Once the world is in the task's start state, before the first step.
    fn begin(&mut self, _env: &mut Data<W>) -> Result<()> {
        Ok(())
    }

    /// Whether the episode ends before its next step (real time, asked to stop).
    fn stop(&mut self) -> bool {
        false
    }

    /// The action the world takes at `step`, `env` as it is now; a plan made here shows
    /// itself to `observer` and counts its diverged rollouts in `recorder`.
    fn action(
        &mut self,
        step: usize,
        env: &mut Data<W>,
        recorder: &mut Recorder,
        observer: &mut dyn Observer,
    ) -> Result<Vec<f64>>;

    /// After the world took `step`, realised as `record` (identification keeps the
    /// transition, sensing reads the sensors).
    fn after(&mut self, _step: usize, _env: &mut Data<W>, _record: &StepRecord) -> Result<()> {
        Ok(())
    }
}

/// The one loop of every episode: the world put into the task's start state, then step
/// by step the action `schedule` gives, the world advanced with it ([`advance_world`]),
/// the step shown to `observer` and kept. The caller finishes the record with its
/// planner's `mj_step`s ([`Recorder::finish`]).
pub(crate) fn run_schedule<W, T, S>(
    env: &mut Data<W>,
    task: &T,
    steps: usize,
    schedule: &mut S,
    observer: &mut dyn Observer,
) -> Result<Recorder>
where
    W: Deref<Target = Model>,
    T: Task,
    S: Schedule<W> + ?Sized,
{
    let mut recorder = Recorder::start(env, task, steps)?;
    schedule.begin(env)?;
    for step in 0..steps {
        if schedule.stop() {
            break;
        }
        let action = schedule.action(step, env, &mut recorder, observer)?;
        let record = advance_world(env, task, &action, step)?;
        observer.on_step(step, &record);
        schedule.after(step, env, &record)?;
        recorder.steps.push(record);
    }
    Ok(recorder)
}

/// The chapter's schedule: every step's action from a plan made now, by `controller`,
/// from the world's state as measured (or from `belief`, an estimate of it, where the
/// runner sets one before each step).
pub(crate) struct LockStep<'a, M: Deref<Target = Model>, T, N> {
    pub(crate) controller: Controller<'a, M, T, N>,
    /// The state the next plan starts from instead of the world's, if any.
    pub(crate) belief: Option<State>,
}

impl<M, W, T, N> Schedule<W> for LockStep<'_, M, T, N>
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
        let start = self.belief.take().unwrap_or_else(|| env.snapshot());
        plan_step(&mut self.controller, &start, step, recorder, observer)
    }
}

/// One plan of the lock step: `controller` plans from `start`, shows the plan to
/// `observer` as `step`'s, and counts its diverged rollouts; its first action is returned.
pub(crate) fn plan_step<M, T, N>(
    controller: &mut Controller<'_, M, T, N>,
    start: &State,
    step: usize,
    recorder: &mut Recorder,
    observer: &mut dyn Observer,
) -> Result<Vec<f64>>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
    N: NoiseSource,
{
    let action = controller.act(start, observer)?;
    let planned = controller.last_plan().expect("act just planned");
    observer.on_plan(step, start, planned);
    recorder.diverged(planned.diverged);
    Ok(action)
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
    let sim_start = sim.mj_steps();
    let mut lock_step = LockStep { controller: Controller::new(sim, task, config.clone(), noise)?, belief: None };
    let recorder = run_schedule(env, task, steps, &mut lock_step, observer)?;
    let sim_mj_steps = lock_step.controller.mj_steps() - sim_start;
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
    let recorder = run_schedule(env, task, steps, &mut RandomActions(baseline_rng(seed)), &mut ())?;
    Ok(recorder.finish(env, 0))
}
/// The baseline's schedule: each action uniform over its actuator's range.
struct RandomActions(ChaCha8Rng);

impl<W: Deref<Target = Model>> Schedule<W> for RandomActions {
    fn action(&mut self, _: usize, env: &mut Data<W>, _: &mut Recorder, _: &mut dyn Observer) -> Result<Vec<f64>> {
        let ranges = env.model().ctrl_ranges().iter();
        let action = ranges.map(|&(lo, hi)| {
            let (lo, hi) = if lo.is_finite() && hi.is_finite() { (lo, hi) } else { (-1.0, 1.0) };
            self.0.random_range(lo..=hi)
        });
        Ok(action.collect())
    }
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

    /// Counts the rollouts of a plan that diverged.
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::builtin::cartpole::Cartpole;
    use crate::task::builtin::TaskName;

    /// A schedule that pushes the cart one way, writes down what the loop asked of it,
    /// and stops after `until` steps.
    struct Scripted {
        calls: Vec<String>,
        until: usize,
    }

    impl<W: Deref<Target = Model>> Schedule<W> for Scripted {
        fn begin(&mut self, env: &mut Data<W>) -> Result<()> {
            self.calls.push(format!("begin at t={}", env.time()));
            Ok(())
        }
        fn stop(&mut self) -> bool {
            self.calls.iter().filter(|c| c.starts_with("after")).count() == self.until
        }
        fn action(
            &mut self,
            step: usize,
            _: &mut Data<W>,
            recorder: &mut Recorder,
            _: &mut dyn Observer,
        ) -> Result<Vec<f64>> {
            recorder.diverged(step); // as a plan with `step` diverged rollouts would: 0 + 1 + 2
            self.calls.push(format!("action {step}"));
            Ok(vec![1.0])
        }
        fn after(&mut self, step: usize, env: &mut Data<W>, record: &StepRecord) -> Result<()> {
            assert_eq!(record.qpos, env.qpos(), "after sees the world as the step left it");
            self.calls.push(format!("after {step}"));
            Ok(())
        }
    }

    #[derive(Default)]
    struct Steps(Vec<usize>);
    impl Observer for Steps {
        fn on_step(&mut self, step: usize, _: &StepRecord) {
            self.0.push(step);
        }
    }

    #[test]
    fn the_loop_resets_then_asks_the_schedule_each_step_and_keeps_what_the_world_did() {
        let model = TaskName::Cartpole.model().unwrap();
        let task = Cartpole::new(&model).unwrap();
        let mut env = Data::new(&model).unwrap();
        crate::task::step::step_task(&mut env, &task, &[0.5]).unwrap(); // away from the start
        let mut scripted = Scripted { calls: Vec::new(), until: 3 };
        let mut seen = Steps::default();
        let recorder = run_schedule(&mut env, &task, 10, &mut scripted, &mut seen).unwrap();
        let episode = recorder.finish(&env, 7);
        let order = ["begin at t=0", "action 0", "after 0", "action 1", "after 1", "action 2", "after 2"];
        assert_eq!(scripted.calls, order, "reset first, then action and after a step, until it stops");
        assert_eq!(seen.0, [0, 1, 2]);
        assert_eq!(episode.steps.len(), 3);
        assert!(episode.steps.iter().all(|s| s.action == [1.0]));
        assert_eq!((episode.diverged_rollouts, episode.sim_mj_steps), (3, 7));
        assert_eq!(episode.env_mj_steps, 3 * task.frame_skip() as u64, "the world's steps since the reset");
    }
}
