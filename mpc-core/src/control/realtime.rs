//! Planning against the wall clock. An [`Agent`] plans on its own thread, continuously,
//! from the newest state it was handed; the control side asks it for the action at a
//! tick and gets what the newest finished plan planned for that tick (a plan made from
//! the state at tick `k0` and read at tick `k` gives its action `k - k0`, with its age
//! `k - k0`), never waiting for the planner. [`run_mpc_realtime`] is one such control
//! side: a world stepping at its control rate in real time, measuring its state at each
//! tick. Your own loop (a robot's, a simulator's) uses [`with_agent`] the same way. A run
//! is as fast as the machine: unlike [`crate::control::latency`], it does not repeat bit for bit.
//!
//! Every plan is at least a tick old when used, after an action it did not choose. With
//! [`PlannerConfig::compensate_latency`] the agent plans for the next tick instead: it
//! rolls the state measured at `k` one control step forward through its model, with the
//! action the world read for `k` ([`Agent::action_at`] before [`Agent::observe`], zeros
//! if there was none), and stamps the plan `k + 1`, so a plan finished within the period
//! is used at age 0.

use std::ops::Deref;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use ndarray::{Array2, Array3};

use crate::control::episode::{run_schedule, Episode, Recorder, Schedule};
use crate::engine::data::{Data, State};
use crate::engine::model::Model;
use crate::error::Result;
use crate::planner::config::PlannerConfig;
use crate::planner::noise::source::NoiseSource;
use crate::planner::observer::Observer;
use crate::planner::plan::plan;
use crate::planner::sim::Sim;
use crate::planner::warm::WarmStart;
use crate::task::step::clipped;
use crate::task::task_trait::Task;

/// A finished plan, stamped with the tick its state was measured at.
struct Stamped {
    tick: usize,
    mean: Array2<f64>,
    elites: Array3<f64>,
}

/// What the control side and the planner thread share.
struct Shared {
    /// The newest observed state and its tick.
    state: Option<(usize, State)>,
    /// The newest finished plan.
    plan: Option<Arc<Stamped>>,
    /// The plan the last [`Agent::action_at`] read, and its tick: what the world
    /// applies from the state it measures at that tick (the look-ahead's first action).
    served: Option<(usize, Arc<Stamped>)>,
    /// Set when the control side is done: the planner stops.
    done: bool,
}

/// The shared state, even if a thread panicked holding it (every write is one assignment).
fn lock(m: &Mutex<Shared>) -> MutexGuard<'_, Shared> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// The control side's handle on an agent planning on its own thread ([`with_agent`]).
#[derive(Debug)]
pub struct Agent<'a> {
    shared: &'a Mutex<Shared>,
    wake: &'a Condvar,
    failed: &'a AtomicBool,
    ranges: Vec<(f64, f64)>,
}

impl std::fmt::Debug for Shared {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Shared").field("state_tick", &self.state.as_ref().map(|s| s.0)).finish()
    }
}

impl Agent<'_> {
    /// Hands the agent the state measured at `tick`: its next plan starts from the newest.
    pub fn observe(&self, tick: usize, state: State) {
        lock(self.shared).state = Some((tick, state));
        self.wake.notify_all();
    }

    /// The action for `tick` (clipped to the actuators' ranges) from the newest finished
    /// plan, with that plan's age in ticks; `None` before the first plan is done, or
    /// once `tick` is past the newest plan's horizon.
    pub fn action_at(&self, tick: usize) -> Option<(Vec<f64>, usize)> {
        let (newest, age) = {
            let mut shared = lock(self.shared);
            let newest = shared.plan.clone()?;
            let age = tick.checked_sub(newest.tick)?;
            shared.served = Some((tick, newest.clone()));
            (newest, age)
        };
        let row = (age < newest.mean.nrows()).then(|| newest.mean.row(age))?;
        Some((clipped(row, &self.ranges), age))
    }

    /// The tick of the newest finished plan's state, if any.
    pub fn newest_plan_tick(&self) -> Option<usize> {
        lock(self.shared).plan.as_ref().map(|p| p.tick)
    }

    /// Whether the planner stopped with an error ([`with_agent`] returns it).
    pub fn failed(&self) -> bool {
        self.failed.load(Ordering::SeqCst)
    }
}

/// Runs `control` with an [`Agent`] planning through `sim` on its own thread; when
/// `control` returns, the planner is stopped and joined. Returns `control`'s result and
/// the number of plans finished, or the planner's error.
pub fn with_agent<M, T, N, R>(
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    mut noise: N,
    control: impl FnOnce(&Agent<'_>) -> R,
) -> Result<(R, usize)>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
    N: NoiseSource + Send,
{
    let nu = sim.model().nu();
    config.validate_for(nu, sim.model().nq())?;
    let ranges = sim.model().ctrl_ranges().to_vec();
    let shared = Mutex::new(Shared { state: None, plan: None, served: None, done: false });
    let (wake, failed) = (Condvar::new(), AtomicBool::new(false));
    let planner_ranges = ranges.clone();
    let planning = sim.planning_task(task); // the world's action meanwhile, as the planner steps it
    std::thread::scope(|scope| {
        let planner = scope.spawn(|| -> Result<usize> {
            let mut plans = 0;
            let mut last: Option<Arc<Stamped>> = None;
            let mut last_measured: Option<usize> = None;
            loop {
                let (measured_tick, measured, served) = {
                    let mut s = lock(&shared);
                    let newer =
                        |s: &Shared| s.state.as_ref().is_some_and(|(t, _)| last_measured.is_none_or(|m| m < *t));
                    while !s.done && !newer(&s) {
                        s = wake.wait(s).unwrap_or_else(|p| p.into_inner());
                    }
                    if s.done {
                        return Ok(plans);
                    }
                    let (tick, state) = s.state.clone().expect("a newer state is there");
                    (tick, state, s.served.clone().filter(|(t, _)| *t == tick).map(|(_, p)| p))
                };
                last_measured = Some(measured_tick);
                // with compensation: plan for the next tick, from where this tick's action takes the state
                let (tick, state) = if config.compensate_latency {
                    let applied = served.and_then(|p| {
                        let row = measured_tick.checked_sub(p.tick)?;
                        (row < p.mean.nrows()).then(|| clipped(p.mean.row(row), &planner_ranges))
                    });
                    let applied = applied.unwrap_or_else(|| vec![0.0; nu]);
                    match crate::control::latency::predict(sim.data_mut(), &planning, &measured, &[applied]) {
                        Ok(predicted) => (measured_tick + 1, predicted),
                        Err(e) => {
                            failed.store(true, Ordering::SeqCst);
                            return Err(e);
                        }
                    }
                } else {
                    (measured_tick, measured)
                };
                let warm = last.as_ref().map_or_else(
                    || WarmStart::zeros(config.horizon, nu),
                    |p| WarmStart::aged(&p.mean, &p.elites, tick - p.tick),
                );
                let planned = match plan(sim, task, &state, &warm, config, &mut noise, &mut ()) {
                    Ok(planned) => planned,
                    Err(e) => {
                        failed.store(true, Ordering::SeqCst);
                        return Err(e);
                    }
                };
                plans += 1;
                let stamped = Arc::new(Stamped { tick, mean: planned.mean, elites: planned.elites });
                last = Some(stamped.clone());
                lock(&shared).plan = Some(stamped);
            }
        });
        let agent = Agent { shared: &shared, wake: &wake, failed: &failed, ranges };
        let result = control(&agent);
        lock(&shared).done = true;
        wake.notify_all();
        let plans = planner.join().expect("the planner thread does not panic")?;
        Ok((result, plans))
    })
}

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

/// One real-time episode of `steps` ticks of `period` each: at each tick the world's
/// state is measured and handed to the agent, and the world takes the agent's action for
/// that tick (zeros before the first plan); `observer` sees every realised step as it
/// happens (`on_step` only: the planning runs on the agent's thread); `stop` is polled
/// every tick (a Ctrl-C, say) and ends the episode early with what it has.
#[allow(clippy::too_many_arguments)]
pub fn run_mpc_realtime<M, T, N>(
    env: &mut Data<M>,
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    steps: usize,
    noise: N,
    period: Duration,
    stop: &(dyn Fn() -> bool + Sync),
    observer: &mut dyn Observer,
) -> Result<(Episode, RealtimeStats)>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
    N: NoiseSource + Send,
{
    let sim_start = sim.mj_steps();
    let nu = sim.model().nu();
    let mut stats = RealtimeStats::default();
    let (recorder, plans) = with_agent(sim, task, config, noise, |agent| -> Result<Recorder> {
        let mut clock =
            Clocked { agent, period, stop, nu, start: Instant::now(), last_plan_tick: None, stats: &mut stats };
        let recorder = run_schedule(env, task, steps, &mut clock, observer);
        stats.wall_s = clock.start.elapsed().as_secs_f64();
        recorder
    })?;
    let recorder = recorder?;
    stats.plans = plans;
    Ok((recorder.finish(env, sim.mj_steps() - sim_start), stats))
}

/// The schedule of the wall clock: each tick, on time, the action of the newest plan
/// the agent finished by then, and the state measured now handed to it.
struct Clocked<'a, 'b> {
    agent: &'a Agent<'b>,
    period: Duration,
    stop: &'a (dyn Fn() -> bool + Sync),
    nu: usize,
    start: Instant,
    last_plan_tick: Option<usize>,
    stats: &'a mut RealtimeStats,
}

impl<W: Deref<Target = Model>> Schedule<W> for Clocked<'_, '_> {
    fn begin(&mut self, _: &mut Data<W>) -> Result<()> {
        self.start = Instant::now();
        Ok(())
    }

    fn stop(&mut self) -> bool {
        (self.stop)() || self.agent.failed() // asked to stop, or the planner failed (with_agent returns its error)
    }

    fn action(&mut self, tick: usize, env: &mut Data<W>, _: &mut Recorder, _: &mut dyn Observer) -> Result<Vec<f64>> {
        let due = self.start + self.period * tick as u32;
        match due.checked_duration_since(Instant::now()) {
            Some(wait) => std::thread::sleep(wait),
            None if Instant::now() - due > self.period => self.stats.late_ticks += 1,
            None => {}
        }
        // This tick's action comes from a plan finished before now, read before the
        // state measured now is handed over, so no plan is used at its own tick.
        let (action, newest) = match self.agent.action_at(tick) {
            Some((action, age)) => {
                self.stats.plan_age.push(age);
                (action, Some(tick - age))
            }
            None => (vec![0.0; self.nu], None),
        };
        self.agent.observe(tick, env.snapshot());
        if newest == self.last_plan_tick {
            self.stats.ticks_without_new_plan += 1;
        }
        self.last_plan_tick = newest;
        Ok(action)
    }
}
