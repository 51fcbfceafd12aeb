//! Planning against the wall clock. The world steps at its control rate in real time
//! (this thread sleeps to each tick) while a planner thread re-plans continuously from
//! the newest measured state; at every tick the world's state is measured, and the world
//! takes the action that the newest plan finished by then planned for that time (a plan
//! made from the state at tick `k0` and read at tick `k` gives its action `k - k0`, so
//! every plan is at least one tick old when used), never waiting for the planner. A run is as
//! fast as the machine: unlike [`crate::latency`], it does not repeat bit for bit.

use std::ops::Deref;
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use ndarray::Array2;

use crate::config::PlannerConfig;
use crate::episode::{advance_world, Episode, PREALLOCATED_STEPS};
use crate::error::Result;
use crate::mujoco::{Data, Model, State};
use crate::noise::NoiseSource;
use crate::planner::plan;
use crate::sim::Sim;
use crate::task::Task;
use crate::warm::WarmStart;

/// What the clock saw over a real-time episode.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RealtimeStats {
    /// Plans finished.
    pub plans: usize,
    /// Wall-clock seconds of the episode.
    pub wall_s: f64,
    /// For each tick with a plan, the age of that plan's state, in control steps.
    pub plan_age: Vec<usize>,
    /// Ticks at which no plan newer than the last tick's was ready.
    pub ticks_without_new_plan: usize,
    /// Ticks that started late by more than a control period (the world fell behind).
    pub late_ticks: usize,
}

/// The shared state, even if a thread panicked holding it (the data stays consistent:
/// every write is a single assignment).
fn lock(m: &Mutex<Shared>) -> std::sync::MutexGuard<'_, Shared> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// A finished plan, stamped with the tick its state was measured at.
struct Stamped {
    tick: usize,
    mean: Array2<f64>,
    elites: ndarray::Array3<f64>,
}

/// What the world thread and the planner thread share.
struct Shared {
    /// The newest measured state and its tick; `None` once the episode is over.
    state: Option<(usize, State)>,
    /// The newest finished plan.
    plan: Option<Arc<Stamped>>,
    /// Set when the world is done (or failed): the planner stops.
    done: bool,
}

/// One real-time episode of `steps` ticks of `period` each; `stop` is polled every tick
/// (a Ctrl-C, say) and ends the episode early with what it has.
#[allow(clippy::too_many_arguments)]
pub fn run_mpc_realtime<M, T, N>(
    env: &mut Data<M>,
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    mut noise: N,
    period: Duration,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<(Episode, RealtimeStats)>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
    N: NoiseSource + Send,
{
    let nu = sim.model().nu();
    config.validate_for(nu, sim.model().nq())?;
    task.reset(env)?;
    let (sim_start, env_start) = (sim.mj_steps(), env.mj_steps());
    let ranges = sim.model().ctrl_ranges().to_vec();
    let shared = Mutex::new(Shared { state: None, plan: None, done: false });
    let wake = Condvar::new();
    let mut stats = RealtimeStats::default();
    let mut records = Vec::with_capacity(steps.min(PREALLOCATED_STEPS));
    let planner_result = std::thread::scope(|scope| -> Result<Result<()>> {
        let planner = scope.spawn(|| -> Result<(usize, usize)> {
            let (mut plans, mut diverged) = (0, 0);
            let mut last: Option<Arc<Stamped>> = None;
            loop {
                let (tick, state) = {
                    let mut s = lock(&shared);
                    while !s.done && s.state.as_ref().is_none_or(|(t, _)| last.as_ref().is_some_and(|p| p.tick >= *t)) {
                        s = wake.wait(s).unwrap_or_else(|p| p.into_inner());
                    }
                    if s.done {
                        return Ok((plans, diverged));
                    }
                    s.state.clone().expect("checked above")
                };
                let mut warm = WarmStart::zeros(config.horizon, nu);
                if let Some(p) = &last {
                    warm = WarmStart { mean: p.mean.clone(), elites: p.elites.clone() };
                    (p.tick..tick).for_each(|_| warm.shift());
                }
                let planned = plan(sim, task, &state, &warm, config, &mut noise, &mut ())?;
                diverged += planned.diverged;
                plans += 1;
                let stamped = Arc::new(Stamped { tick, mean: planned.mean, elites: planned.elites });
                last = Some(stamped.clone());
                lock(&shared).plan = Some(stamped);
            }
        });
        let world = (|| -> Result<()> {
            let start = Instant::now();
            let mut last_plan_tick = None;
            for tick in 0..steps {
                if stop() || planner.is_finished() {
                    break; // asked to stop, or the planner failed (its error is returned below)
                }
                let due = start + period * tick as u32;
                match due.checked_duration_since(Instant::now()) {
                    Some(wait) => std::thread::sleep(wait),
                    None if Instant::now() - due > period => stats.late_ticks += 1,
                    None => {}
                }
                // The state is measured now, at the tick: the planner can start from it, but
                // this tick's action comes from a plan finished before now.
                let newest = {
                    let mut s = lock(&shared);
                    s.state = Some((tick, env.snapshot()));
                    s.plan.clone()
                };
                wake.notify_all();
                let action: Vec<f64> = match &newest {
                    Some(p) if tick - p.tick < config.horizon => {
                        stats.plan_age.push(tick - p.tick);
                        p.mean.row(tick - p.tick).iter().zip(&ranges).map(|(a, &(lo, hi))| a.clamp(lo, hi)).collect()
                    }
                    _ => vec![0.0; nu],
                };
                if newest.as_ref().map(|p| p.tick) == last_plan_tick {
                    stats.ticks_without_new_plan += 1;
                }
                last_plan_tick = newest.as_ref().map(|p| p.tick);
                records.push(advance_world(env, task, &action, tick)?);
            }
            stats.wall_s = start.elapsed().as_secs_f64();
            Ok(())
        })();
        lock(&shared).done = true;
        wake.notify_all();
        let (plans, diverged) = planner.join().expect("the planner thread does not panic")?;
        stats.plans = plans;
        let _ = diverged;
        Ok(world)
    });
    planner_result??;
    let sim_mj_steps = sim.mj_steps() - sim_start;
    let episode =
        Episode { steps: records, sim_mj_steps, env_mj_steps: env.mj_steps() - env_start, diverged_rollouts: 0 };
    Ok((episode, stats))
}
