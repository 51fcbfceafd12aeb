//! One episode as both front ends play it: the MPC episode, timed, then the no-plan
//! baseline from the same start and seed ([`play`]); what the schedules other than lock
//! step saw rides along in [`Played`].

use std::ops::Deref;
use std::time::Instant;

use crate::control::episode::{run_mpc, run_random, Episode};
use crate::control::identify::Identified;
use crate::control::latency::LatencyStats;
use crate::control::realtime::RealtimeStats;
use crate::control::sensing::SensingStats;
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

impl Played {
    /// `mpc` and its baseline `random`, `wall_s` the MPC episode's; nothing else seen.
    pub fn new(config: PlannerConfig, mpc: Episode, random: Episode, wall_s: f64) -> Played {
        Played { config, mpc, random, wall_s, latency: None, identified: None, realtime: None, sensed: None }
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
    let t0 = Instant::now();
    let mpc = run_mpc(env, sim, task, config, steps, seed, observer)?;
    let wall_s = t0.elapsed().as_secs_f64();
    let random = run_random(env, task, steps, seed)?;
    Ok(Played::new(config.clone(), mpc, random, wall_s))
}

/// The rollout threads a run takes unless told: the machine's available parallelism.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
