//! An episode where the planner never sees the world's state: the world gives its
//! sensors' readings, noise added (seeded, each value's sensor `noise` times a scale),
//! and the planner plans from what they say. That is either the [`Estimator`]'s estimate,
//! or, to compare, the readings themselves taken as the state. The second needs a
//! `jointpos` and a `jointvel` sensor on every coordinate. Both start from the known start
//! state. With the same seed it gives the same bits on any thread count: the readings'
//! noise is its own stream, and the filter runs on one thread.

use std::ops::Deref;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::control::controller::Controller;
use crate::control::episode::{run_schedule, Episode, LockStep, Recorder, Schedule};
use crate::control::estimator::{noisy_readings, Estimator, EstimatorConfig};
use crate::engine::data::{Data, State};
use crate::engine::model::Model;
use crate::engine::readouts::StateCoordinate;
use crate::error::{Error, Result};
use crate::planner::config::PlannerConfig;
use crate::planner::noise::source::NoiseSource;
use crate::planner::observer::Observer;
use crate::planner::sim::Sim;
use crate::task::record::StepRecord;
use crate::task::task_trait::Task;

/// What the planner plans from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlanFrom {
    /// The filter's estimate from the readings.
    Estimate(EstimatorConfig),
    /// The readings taken as the state, coordinate by coordinate.
    Readings,
}

/// The world's sensors and what the planner makes of them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensing {
    /// What the planner plans from.
    pub plan_from: PlanFrom,
    /// The readings' noise, times each sensor's `noise` (0: exact readings).
    pub noise_scale: f64,
}

/// How far the states the planner planned from were from the world's.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SensingStats {
    /// Root mean square of the position error (tangent space), over every step and coordinate.
    pub rms_qpos: f64,
    /// Root mean square of the velocity error.
    pub rms_qvel: f64,
}

/// The readings' noise stream for `seed`: stream 2 of its ChaCha8 (1 is the random baseline's).
fn readings_rng(seed: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(2);
    rng
}

/// The readings as a state: each `jointpos` reading into its `qpos`, each `jointvel`
/// into its `qvel`, over `like` (for the time and the solver's warm start).
fn state_of_readings(model: &Model, readings: &[f64], like: &State) -> State {
    let mut state = like.clone();
    for s in model.sensors() {
        match s.reads {
            StateCoordinate::Qpos(i) => state.qpos[i] = readings[s.sensor.adr],
            StateCoordinate::Qvel(i) => state.qvel[i] = readings[s.sensor.adr],
            StateCoordinate::None => {}
        }
    }
    state
}

/// `Err` unless every coordinate of the state has its sensor.
fn check_readings_cover_the_state(model: &Model) -> Result<()> {
    let sensors = model.sensors();
    let qpos = (0..model.nq()).all(|i| sensors.iter().any(|s| s.reads == StateCoordinate::Qpos(i)));
    let qvel = (0..model.nv()).all(|i| sensors.iter().any(|s| s.reads == StateCoordinate::Qvel(i)));
    if qpos && qvel && model.nq() == model.nv() {
        Ok(())
    } else {
        Err(Error::Estimation(
            "readings taken as the state need a jointpos and a jointvel sensor on every joint".into(),
        ))
    }
}

/// [`crate::run_mpc`] with the planner planning from the world's sensors (see the module);
/// the filter runs over `estimation_model` (the world's model, or one of its own with
/// the same sensors).
#[allow(clippy::too_many_arguments)]
pub fn run_mpc_sensing<M, W, T>(
    env: &mut Data<W>,
    estimation_model: &Model,
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    seed: u64,
    sensing: Sensing,
    observer: &mut dyn Observer,
) -> Result<(Episode, SensingStats)>
where
    M: Deref<Target = Model> + Send,
    W: Deref<Target = Model>,
    T: Task + Sync,
{
    let sim_start = sim.mj_steps();
    let noise = config.noise.seeded(seed, config.beta);
    let lock_step = LockStep { controller: Controller::new(sim, task, config.clone(), noise)?, belief: None };
    let (nv, frame_skip) = (env.model().nv(), task.frame_skip());
    let mut sensed = Sensed {
        lock_step,
        estimation_model,
        frame_skip,
        sensing,
        estimator: None,
        rng: readings_rng(seed),
        belief: None,
        squares: (0.0, 0.0),
        gap: vec![0.0; nv],
    };
    let recorder = run_schedule(env, task, steps, &mut sensed, observer)?;
    let sim_mj_steps = sensed.lock_step.controller.mj_steps() - sim_start;
    let count = steps.max(1) as f64 * nv.max(1) as f64;
    let (squares_q, squares_v) = sensed.squares;
    let stats = SensingStats { rms_qpos: (squares_q / count).sqrt(), rms_qvel: (squares_v / count).sqrt() };
    Ok((recorder.finish(env, sim_mj_steps), stats))
}

/// The lock-step schedule planning from what the sensors say: the filter's estimate, or
/// the readings taken as the state; and how far that was from the world's state.
struct Sensed<'a, 'm, M: Deref<Target = Model>, T, N> {
    lock_step: LockStep<'a, M, T, N>,
    estimation_model: &'m Model,
    frame_skip: usize,
    sensing: Sensing,
    estimator: Option<Estimator<&'m Model>>,
    rng: ChaCha8Rng,
    /// What the next plan starts from (the known start, at first).
    belief: Option<State>,
    /// The sums of squared position and velocity errors so far.
    squares: (f64, f64),
    gap: Vec<f64>,
}

impl<M, W, T, N> Schedule<W> for Sensed<'_, '_, M, T, N>
where
    M: Deref<Target = Model> + Send,
    W: Deref<Target = Model>,
    T: Task + Sync,
    N: NoiseSource,
{
    fn begin(&mut self, env: &mut Data<W>) -> Result<()> {
        let start = env.snapshot();
        self.estimator = match self.sensing.plan_from {
            PlanFrom::Estimate(filter) => Some(Estimator::new(self.estimation_model, &start, self.frame_skip, filter)?),
            PlanFrom::Readings => {
                check_readings_cover_the_state(env.model())?;
                None
            }
        };
        self.belief = Some(start);
        Ok(())
    }

    fn action(
        &mut self,
        step: usize,
        env: &mut Data<W>,
        recorder: &mut Recorder,
        observer: &mut dyn Observer,
    ) -> Result<Vec<f64>> {
        let belief = self.belief.take().expect("a belief for every step");
        let truth = env.snapshot();
        env.model().differentiate_pos(&mut self.gap, 1.0, &truth.qpos, &belief.qpos)?;
        self.squares.0 += self.gap.iter().map(|g| g * g).sum::<f64>();
        self.squares.1 += belief.qvel.iter().zip(&truth.qvel).map(|(b, t)| (b - t) * (b - t)).sum::<f64>();
        self.lock_step.belief = Some(belief);
        self.lock_step.action(step, env, recorder, observer)
    }

    fn after(&mut self, _: usize, env: &mut Data<W>, record: &StepRecord) -> Result<()> {
        let readings = noisy_readings(env, self.sensing.noise_scale, &mut self.rng)?;
        self.belief = Some(match &mut self.estimator {
            Some(filter) => filter.update(&record.action, &readings)?.clone(),
            // the world's time and solver warm start, every coordinate from its reading
            None => state_of_readings(env.model(), &readings, &env.snapshot()),
        });
        Ok(())
    }
}
