//! One episode as both front ends play it: the MPC episode, timed, then the no-plan
//! baseline from the same start and seed ([`play`] for the chapter's lock step,
//! [`play_as`] for any [`Playing`]); what the schedules other than lock step saw rides
//! along in [`Played`].

use std::ops::Deref;
use std::time::{Duration, Instant};

use crate::control::episode::{run_mpc, run_random, Episode};
use crate::control::identify::{run_mpc_identifying, Identified, Identify};
use crate::control::latency::{run_mpc_with_latency, Latency, LatencyStats};
use crate::control::realtime::{run_mpc_realtime, RealtimeStats};
use crate::control::sensing::{run_mpc_sensing, Sensing, SensingStats};
use crate::engine::data::Data;
use crate::engine::model::Model;
use crate::error::Result;
use crate::planner::config::PlannerConfig;
use crate::planner::observer::Observer;
use crate::planner::sim::Sim;
use crate::task::task_trait::Task;

/// A played episode and its baseline.
#[derive(Debug)]
pub struct Played {
    /// The planner's configuration it ran with.
    pub config: PlannerConfig,
    /// The MPC episode.
    pub mpc: Episode,
    /// The no-plan baseline, from the same start and seed.
    pub random: Episode,
    /// Wall-clock seconds of the MPC episode alone.
    pub wall_s: f64,
    /// What the latency model did, when one was asked for.
    pub latency: Option<LatencyStats>,
    /// What identification estimated.
    pub identified: Option<Identified>,
    /// What the clock saw (real time).
    pub realtime: Option<RealtimeStats>,
    /// How far the planner's states were from the world's (planning from sensors).
    pub sensed: Option<SensingStats>,
}

/// How an episode is played: the chapter's lock step, or one of the other schedules of
/// the one episode loop (`control::episode`).
pub enum Playing<'a> {
    /// Plan, act, step, re-plan: the chapter's loop (`mpc`).
    LockStep,
    /// Each plan lands `latency` control steps after the state it planned from
    /// (`--latency-steps`, `--latency-from-work`).
    Latency(Latency),
    /// The world runs on the wall clock, one step a `period`, while the planner plans
    /// beside it until `stop` says so (`--realtime`); not bit for bit.
    Realtime {
        /// One control step of the world's time.
        period: Duration,
        /// Asked every step: `true` ends the episode early (Ctrl-C).
        stop: &'a (dyn Fn() -> bool + Sync),
    },
    /// The planner's model is re-estimated from the world's transitions (`--identify`),
    /// planning through `base` scaled on `threads` threads rather than the `sim` given.
    Identifying {
        /// The model whose parameters are scaled.
        base: &'a Model,
        /// The rollout threads of the rebuilt models.
        threads: usize,
        /// What is estimated, how often and from how many transitions.
        identify: Identify,
    },
    /// The planner plans from the world's sensors, read through `estimation_model`
    /// (`--estimate`).
    Sensing {
        /// The model the readings are decoded (or filtered) with.
        estimation_model: &'a Model,
        /// What the planner plans from, and the readings' noise.
        sensing: Sensing,
    },
}

impl std::fmt::Debug for Playing<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Playing::LockStep => f.write_str("LockStep"),
            Playing::Latency(latency) => f.debug_tuple("Latency").field(latency).finish(),
            Playing::Realtime { period, .. } => {
                f.debug_struct("Realtime").field("period", period).finish_non_exhaustive()
            }
            Playing::Identifying { threads, identify, .. } => f
                .debug_struct("Identifying")
                .field("threads", threads)
                .field("identify", identify)
                .finish_non_exhaustive(),
            Playing::Sensing { sensing, .. } => {
                f.debug_struct("Sensing").field("sensing", sensing).finish_non_exhaustive()
            }
        }
    }
}

/// Plays the chapter's lock-step episode of `steps` control steps on the world `env`,
/// planning through `sim` (`mpc --seed SEED`), then the random baseline from the same
/// start: the same seed gives the same bits on any thread count.
pub fn play<M, T>(
    env: &mut Data<M>,
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    seed: u64,
    observer: &mut dyn Observer,
) -> Result<Played>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
{
    play_as(env, sim, task, config, steps, seed, Playing::LockStep, observer)
}

/// [`play`], the MPC episode played as `playing` says, then the same baseline; what the
/// schedule saw is in the [`Played`]. Only [`Playing::Realtime`] is not bit for bit.
#[allow(clippy::too_many_arguments)] // the lock step's six, and how it is played
pub fn play_as<M, T>(
    env: &mut Data<M>,
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    seed: u64,
    playing: Playing<'_>,
    observer: &mut dyn Observer,
) -> Result<Played>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
{
    let t0 = Instant::now();
    let noise = || config.noise.seeded(seed, config.beta);
    let (mut latency, mut realtime, mut identified, mut sensed) = (None, None, None, None);
    let mpc = match playing {
        Playing::LockStep => run_mpc(env, sim, task, config, steps, seed, observer)?,
        Playing::Latency(asked) => {
            let (mpc, stats) = run_mpc_with_latency(env, sim, task, config, steps, noise(), asked, observer)?;
            latency = Some(stats);
            mpc
        }
        Playing::Realtime { period, stop } => {
            let (mpc, stats) = run_mpc_realtime(env, sim, task, config, steps, noise(), period, stop, observer)?;
            realtime = Some(stats);
            mpc
        }
        Playing::Identifying { base, threads, identify } => {
            let (mpc, estimated) =
                run_mpc_identifying(env, base, threads, task, config, steps, noise(), identify, observer)?;
            identified = Some(estimated);
            mpc
        }
        Playing::Sensing { estimation_model, sensing } => {
            let (mpc, stats) =
                run_mpc_sensing(env, estimation_model, sim, task, config, steps, seed, sensing, observer)?;
            sensed = Some(stats);
            mpc
        }
    };
    // the clock's own account of a real-time episode, the episode's wall time otherwise
    let wall_s = realtime.as_ref().map_or_else(|| t0.elapsed().as_secs_f64(), |stats: &RealtimeStats| stats.wall_s);
    let random = run_random(env, task, steps, seed)?;
    Ok(Played { config: config.clone(), mpc, random, wall_s, latency, identified, realtime, sensed })
}

/// The rollout threads a run takes unless told: the machine's available parallelism.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
