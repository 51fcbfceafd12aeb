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
//! [`PlannerConfig::compensate_latency`] the agent plans for the tick it expects to be
//! used at instead, as [`crate::control::latency`] does in lock step: the last plan's
//! lead, the ticks from its state to its first use (one where it finished within the
//! period). It rolls the state measured at `k` that many control steps forward through
//! its model, with the action the world read for `k` ([`Agent::action_at`] before
//! [`Agent::observe`], zeros if there was none) and then the actions the plans it has
//! finished give those ticks, and stamps the plan `k + lead`. A plan finished before its
//! tick waits for it, the plans before it serving meanwhile; so a plan is used at age 0
//! when it takes no longer than the last, and its state is then `lead` ticks old
//! ([`RealtimeStats::state_age`]).

use std::ops::Deref;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use crate::control::episode::{run_schedule, Episode, Recorder, Schedule};
use crate::control::timed_plan::{warm_start_from, TimedPlan};
use crate::engine::data::{Data, State};
use crate::engine::model::Model;
use crate::error::Result;
use crate::planner::config::PlannerConfig;
use crate::planner::noise::source::NoiseSource;
use crate::planner::observer::Observer;
use crate::planner::plan::plan;
use crate::planner::sim::Sim;
use crate::task::task_trait::Task;

/// A finished plan (its first action for the tick its state was measured at, or with
/// compensation the later tick it was predicted for) and the tick of its state.
struct Stamped {
    plan: TimedPlan,
    /// The tick of the measured state it was planned from.
    measured: usize,
}

/// What the control side and the planner thread share.
struct Shared {
    /// The newest observed state and its tick.
    state: Option<(usize, State)>,
    /// The newest finished plan whose tick had come when an action was last read.
    plan: Option<Arc<Stamped>>,
    /// Plans finished since, oldest first, each waiting for its tick.
    pending: Vec<Arc<Stamped>>,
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

impl Shared {
    /// The plan that will serve `tick` if no other plan finishes first: the newest
    /// finished one whose tick has come by then.
    fn serving(&self, tick: usize) -> Option<&Arc<Stamped>> {
        self.pending.iter().rev().chain(&self.plan).find(|p| p.plan.tick <= tick)
    }

    /// The newest finished plan, due or not.
    fn newest(&self) -> Option<&Arc<Stamped>> {
        self.pending.last().or(self.plan.as_ref())
    }
}

/// What the world reads at a tick ([`Agent::served_at`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Served {
    /// The action for the tick, clipped to the actuators' ranges.
    pub action: Vec<f64>,
    /// Ticks since the tick the plan was made for (0: its first action).
    pub age: usize,
    /// Ticks since the state the plan started from was measured: `age` plus the lead a
    /// compensating plan predicted (without compensation, `age`).
    pub state_age: usize,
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
        self.served_at(tick).map(|served| (served.action, served.age))
    }

    /// [`Agent::action_at`], with the age of the plan's state too. A plan whose tick has
    /// not come yet does not serve; the newest whose tick has come does, from then on.
    pub fn served_at(&self, tick: usize) -> Option<Served> {
        let newest = {
            let mut shared = lock(self.shared);
            let due = shared.pending.iter().rposition(|p| p.plan.tick <= tick);
            if let Some(due) = due {
                shared.plan = Some(shared.pending[due].clone());
                shared.pending.drain(..=due);
            }
            let newest = shared.plan.clone()?;
            tick.checked_sub(newest.plan.tick)?;
            shared.served = Some((tick, newest.clone()));
            newest
        };
        let action = newest.plan.action(tick, &self.ranges)?;
        Some(Served { action, age: tick - newest.plan.tick, state_age: tick - newest.measured })
    }

    /// The tick of the newest finished plan (its state's, or the tick it was predicted
    /// for), if any.
    pub fn newest_plan_tick(&self) -> Option<usize> {
        lock(self.shared).newest().map(|p| p.plan.tick)
    }

    /// Whether the planner stopped with an error ([`with_agent`] returns it).
    pub fn failed(&self) -> bool {
        self.failed.load(Ordering::SeqCst)
    }
}

/// Runs `control` with an [`Agent`] planning through `sim` on its own thread; when
/// `control` returns, the planner is stopped and joined. Returns `control`'s result and
/// the work of each plan finished, in order (the wall time from taking its state to
/// handing the plan over: the prediction, the warm start and [`plan`]), or the planner's
/// error.
pub fn with_agent<M, T, N, R>(
    sim: &mut Sim<M>,
    task: &T,
    config: &PlannerConfig,
    mut noise: N,
    control: impl FnOnce(&Agent<'_>) -> R,
) -> Result<(R, Vec<Duration>)>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
    N: NoiseSource + Send,
{
    let nu = sim.model().nu();
    config.validate_for(nu, sim.model().nq())?;
    let ranges = sim.model().ctrl_ranges().to_vec();
    let shared = Mutex::new(Shared { state: None, plan: None, pending: Vec::new(), served: None, done: false });
    let (wake, failed) = (Condvar::new(), AtomicBool::new(false));
    let planner_ranges = ranges.clone();
    let planning = sim.planning_task(task); // the world's action meanwhile, as the planner steps it
    std::thread::scope(|scope| {
        let planner = scope.spawn(|| -> Result<Vec<Duration>> {
            let mut plan_times = Vec::new();
            let mut last_measured: Option<usize> = None;
            let mut lead = 1; // the ticks from the last plan's state to its first use
            loop {
                let (measured_tick, measured, served, meanwhile) = {
                    let mut s = lock(&shared);
                    let newer =
                        |s: &Shared| s.state.as_ref().is_some_and(|(t, _)| last_measured.is_none_or(|m| m < *t));
                    while !s.done && !newer(&s) {
                        s = wake.wait(s).unwrap_or_else(|p| p.into_inner());
                    }
                    if s.done {
                        return Ok(plan_times);
                    }
                    let (tick, state) = s.state.clone().expect("a newer state is there");
                    let served = s.served.clone().filter(|(t, _)| *t == tick).map(|(_, p)| p);
                    // what the world will read after this tick, until this plan is due: the plans finished so far
                    let ahead = if config.compensate_latency { lead } else { 0 };
                    let later = |k| s.serving(k).and_then(|p| p.plan.action(k, &planner_ranges));
                    let meanwhile: Vec<Option<Vec<f64>>> = (tick + 1..tick + ahead).map(later).collect();
                    (tick, state, served, meanwhile)
                };
                last_measured = Some(measured_tick);
                let began = Instant::now();
                // with compensation: plan for the tick this plan is expected to be used at,
                // from where the actions until then take the state
                let (tick, state) = if config.compensate_latency {
                    let applied = served.and_then(|p| p.plan.action(measured_tick, &planner_ranges));
                    let actions: Vec<Vec<f64>> =
                        std::iter::once(applied).chain(meanwhile).map(|a| a.unwrap_or_else(|| vec![0.0; nu])).collect();
                    match crate::control::latency::predict(sim.data_mut(), &planning, &measured, &actions) {
                        Ok(predicted) => (measured_tick + actions.len(), predicted),
                        Err(e) => {
                            failed.store(true, Ordering::SeqCst);
                            return Err(e);
                        }
                    }
                } else {
                    (measured_tick, measured)
                };
                // warm from the plan that serves this plan's tick until it is used
                let warm = warm_start_from(lock(&shared).serving(tick).map(|p| &p.plan), tick, config.horizon, nu);
                let planned = match plan(sim, task, &state, &warm, config, &mut noise, &mut ()) {
                    Ok(planned) => planned,
                    Err(e) => {
                        failed.store(true, Ordering::SeqCst);
                        return Err(e);
                    }
                };
                let plan = TimedPlan { tick, mean: planned.mean, elites: planned.elites };
                let stamped = Arc::new(Stamped { plan, measured: measured_tick });
                let mut s = lock(&shared);
                // first read at the tick after the newest observed one
                let first_use = s.state.as_ref().map_or(measured_tick, |(t, _)| *t) + 1;
                lead = first_use.saturating_sub(measured_tick).max(1);
                s.pending.push(stamped);
                plan_times.push(began.elapsed());
            }
        });
        let agent = Agent { shared: &shared, wake: &wake, failed: &failed, ranges };
        let result = control(&agent);
        lock(&shared).done = true;
        wake.notify_all();
        let plan_times = planner.join().expect("the planner thread does not panic")?;
        Ok((result, plan_times))
    })
}

/// What the clock saw over a real-time episode.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RealtimeStats {
    /// Plans finished.
    pub plans: usize,
    /// Wall-clock seconds of the episode.
    pub wall_s: f64,
    /// For each tick with a plan, that plan's age: ticks since the tick it was made for.
    pub plan_age: Vec<usize>,
    /// For each tick with a plan, the age of the state it started from: ticks since that
    /// state was measured (`plan_age` plus the lead a compensating plan predicted).
    pub state_age: Vec<usize>,
    /// Ticks at which no plan newer than the last tick's was ready.
    pub ticks_without_new_plan: usize,
    /// Ticks that started late by more than a control period (the world fell behind).
    pub late_ticks: usize,
    /// For each plan finished, in order, its work: the wall time from taking its state
    /// to handing the plan over. Past the control period, the next plan's state is a
    /// tick older when it is used.
    pub plan_time: Vec<Duration>,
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
    let (recorder, plan_time) = with_agent(sim, task, config, noise, |agent| -> Result<Recorder> {
        let mut clock =
            Clocked { agent, period, stop, nu, start: Instant::now(), last_plan_tick: None, stats: &mut stats };
        let recorder = run_schedule(env, task, steps, &mut clock, observer);
        stats.wall_s = clock.start.elapsed().as_secs_f64();
        recorder
    })?;
    let recorder = recorder?;
    stats.plans = plan_time.len();
    stats.plan_time = plan_time;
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
        let (action, newest) = match self.agent.served_at(tick) {
            Some(served) => {
                self.stats.plan_age.push(served.age);
                self.stats.state_age.push(served.state_age);
                (served.action, Some(tick - served.age))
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

#[cfg(test)]
mod tests {
    use ndarray::{Array2, Array3};

    use super::*;

    fn stamped(tick: usize, measured: usize) -> Arc<Stamped> {
        let mean = Array2::from_shape_fn((4, 1), |(row, _)| (tick * 10 + row) as f64);
        Arc::new(Stamped { plan: TimedPlan { tick, mean, elites: Array3::zeros((0, 4, 1)) }, measured })
    }

    fn agent_over(shared: &Mutex<Shared>, run: impl FnOnce(&Agent<'_>)) {
        let (wake, failed) = (Condvar::new(), AtomicBool::new(false));
        run(&Agent { shared, wake: &wake, failed: &failed, ranges: vec![(-100.0, 100.0)] });
    }

    #[test]
    fn a_plan_for_a_later_tick_waits_for_it_while_the_plan_before_serves() {
        let shared = Mutex::new(Shared {
            state: None,
            plan: Some(stamped(2, 1)),
            pending: vec![stamped(6, 3)], // measured at 3, predicted for 6
            served: None,
            done: false,
        });
        agent_over(&shared, |agent| {
            assert_eq!(agent.newest_plan_tick(), Some(6), "the newest finished plan, due or not");
            let before = agent.served_at(5).unwrap();
            assert_eq!((before.action, before.age, before.state_age), (vec![23.0], 3, 4), "the plan before serves");
            let due = agent.served_at(6).unwrap();
            assert_eq!((due.action, due.age, due.state_age), (vec![60.0], 0, 3), "its first action at its tick");
            assert_eq!(agent.served_at(5), None, "once it has served, the plan before is gone");
            assert_eq!(agent.served_at(10), None, "past its horizon there is no action");
        });
    }

    #[test]
    fn the_world_is_predicted_through_the_plans_that_will_serve_meanwhile() {
        let shared = Shared {
            state: None,
            plan: Some(stamped(2, 1)),
            pending: vec![stamped(6, 3), stamped(5, 4)], // the newest is due first
            served: None,
            done: false,
        };
        let ticks = |k| shared.serving(k).map(|p| p.plan.tick);
        assert_eq!([ticks(1), ticks(4), ticks(5), ticks(6), ticks(9)], [None, Some(2), Some(5), Some(5), Some(5)]);
    }
}
