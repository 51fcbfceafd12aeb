//! The model the planner rolls through: one MuJoCo data per worker thread, built once
//! (and, for an ensemble, one per member model on each thread).
//!
//! The rollouts of one iteration fan out over the workers, each claiming the next
//! sample index as it frees up, and are gathered by index. A rollout depends only on its start state
//! and its actions (every rewind restores the full state), so the costs, and with them
//! every plan, are bitwise identical for any number of threads.

use std::ops::Deref;

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use ndarray::{ArrayView2, ArrayView3, Axis};

use crate::engine::data::{Data, State};
use crate::engine::engine_time::EngineTime;
use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::planner::ensemble::Risk;
use crate::task::retimed::Retimed;
use crate::task::step::step_task;
use crate::task::task_trait::Task;

/// Total cost of one candidate action sequence `seq` `(H, nu)`, IMAGINED through the
/// model from `start`: rewind the model to the shared start, then step the whole
/// horizon, accumulating `state_cost`. This is the call MPC makes N times per iteration.
/// A rollout that diverged (NaN/inf) costs `+inf`, so the planner steers away from it.
pub fn rollout_cost<M, T>(sim: &mut Data<M>, task: &T, start: &State, seq: ArrayView2<f64>) -> Result<f64>
where
    M: Deref<Target = Model>,
    T: Task,
{
    rollout_cost_recording(sim, task, start, seq, &mut [])
}

/// [`rollout_cost`], also writing `qpos` after every control step into `path`
/// (`H x nq` values, row-major) unless `path` is empty.
fn rollout_cost_recording<M, T>(
    sim: &mut Data<M>,
    task: &T,
    start: &State,
    seq: ArrayView2<f64>,
    path: &mut [f64],
) -> Result<f64>
where
    M: Deref<Target = Model>,
    T: Task,
{
    sim.restore(start)?;
    let nq = sim.model().nq();
    let mut total = 0.0;
    for (t, action) in seq.rows().into_iter().enumerate() {
        let action = action.as_slice().expect("rows of a standard-layout plan are contiguous");
        step_task(sim, task, action)?;
        total += task.state_cost(sim, action);
        if !path.is_empty() {
            path[t * nq..(t + 1) * nq].copy_from_slice(sim.qpos());
        }
    }
    Ok(if sim.diverged() || total.is_nan() { f64::INFINITY } else { total })
}

/// Where one rollout's results go: its cost and (maybe empty) recorded path.
type RolloutSlot<'a> = (&'a mut f64, &'a mut [f64]);

/// The planner's model: `threads` data of one model (or of each of K member models,
/// whose costs [`Risk`] combines), and the pool that drives them.
pub struct Sim<M: Deref<Target = Model>> {
    /// Per thread, one data per member.
    workers: Vec<Vec<Data<M>>>,
    pool: Option<rayon::ThreadPool>,
    risk: Risk,
    /// Physics steps per control step when the model steps at a timestep of its own
    /// ([`Sim::with_frame_skip`]); the task's otherwise.
    frame_skip: Option<usize>,
}

impl<M: Deref<Target = Model>> std::fmt::Debug for Sim<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Sim")
            .field("threads", &self.workers.len())
            .field("members", &self.members())
            .field("risk", &self.risk)
            .field("mj_steps", &self.mj_steps())
            .field("frame_skip", &self.frame_skip)
            .finish()
    }
}

impl<M: Deref<Target = Model> + Clone> Sim<M> {
    /// Makes one data per thread for `model` (`threads >= 1`). With one thread the
    /// rollouts run on the calling thread and no pool is made.
    pub fn new(model: M, threads: usize) -> Result<Self> {
        Sim::ensemble(vec![model], threads, Risk::Mean)
    }

    /// An ensemble: every candidate is rolled out through each of `members` (models of
    /// the same joints and actuators, differing in parameters) and its cost is `risk`
    /// over the member costs. One member is exactly [`Sim::new`].
    pub fn ensemble(members: Vec<M>, threads: usize, risk: Risk) -> Result<Self> {
        if threads == 0 {
            return Err(Error::InvalidConfig("threads must be at least 1".into()));
        }
        risk.validate()?;
        let first = members.first().ok_or_else(|| Error::InvalidConfig("an ensemble needs a member".into()))?;
        let shape = |m: &Model| (m.nq(), m.nv(), m.nu(), m.na());
        if let Some(j) = members.iter().position(|m| shape(m) != shape(first)) {
            return Err(Error::Shape(format!("ensemble member {j} has other joints or actuators than member 0")));
        }
        let workers = (0..threads)
            .map(|_| members.iter().map(|m| Data::new(m.clone())).collect::<Result<Vec<_>>>())
            .collect::<Result<Vec<_>>>()?;
        let pool = if threads > 1 {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads - 1)
                .thread_name(|i| format!("mpc-rollout-{i}"))
                .build()
                .map_err(|e| Error::InvalidConfig(format!("cannot start {threads} rollout threads: {e}")))?;
            Some(pool)
        } else {
            None
        };
        Ok(Sim { workers, pool, risk, frame_skip: None })
    }
}

impl<M: Deref<Target = Model>> Sim<M> {
    /// Each control step of a rollout takes `frame_skip` physics steps instead of the
    /// task's: for a model that steps at a timestep of its own, coarser than the world's
    /// ([`crate::planner::plan_physics::PlanPhysics::frame_skip`] computes it).
    pub fn with_frame_skip(mut self, frame_skip: usize) -> Result<Self> {
        if frame_skip == 0 {
            return Err(Error::InvalidConfig("a frame skip must be at least 1".into()));
        }
        self.frame_skip = Some(frame_skip);
        Ok(self)
    }

    /// `task` as the rollouts see it: its control step in this model's physics steps.
    pub fn planning_task<'t, T: Task>(&self, task: &'t T) -> Retimed<'t, T> {
        Retimed::new(task, self.frame_skip.unwrap_or_else(|| task.frame_skip()))
    }

    /// The model every worker's data belongs to.
    pub fn model(&self) -> &Model {
        self.workers[0][0].model()
    }

    /// Number of member models (1 unless an [`Sim::ensemble`]).
    pub fn members(&self) -> usize {
        self.workers[0].len()
    }

    /// Number of worker threads (and data).
    pub fn threads(&self) -> usize {
        self.workers.len()
    }

    /// `mj_step` calls made by all workers.
    pub fn mj_steps(&self) -> u64 {
        self.workers.iter().flatten().map(Data::mj_steps).sum()
    }

    /// `mj_forward` calls made by all workers (every rollout's restore, and the
    /// gradient step's finite differences of the cost).
    pub fn mj_forwards(&self) -> u64 {
        self.workers.iter().flatten().map(Data::mj_forwards).sum()
    }

    /// Times every worker's `mj_step` and `mj_forward` calls from now on ([`Data::time_engine`]).
    pub fn time_engine(&mut self) {
        self.workers.iter_mut().flatten().for_each(Data::time_engine);
    }

    /// The time all workers spent inside MuJoCo, summed over them (so up to `threads`
    /// times the wall time); `None` unless [`Sim::time_engine`] was called.
    pub fn engine_time(&self) -> Option<EngineTime> {
        self.workers.iter().flatten().map(Data::engine_time).sum()
    }

    /// The first worker's data (of the first member): the sim of a single-threaded planner.
    pub fn data_mut(&mut self) -> &mut Data<M> {
        &mut self.workers[0][0]
    }

    /// Scores every sequence of `samples` `(N, H, nu)` from `start` into `costs` (length
    /// N). If `paths` is not empty it receives each rollout's `qpos` after every control
    /// step, `(N, H, nq)` row-major (the first member's, for an ensemble).
    pub fn rollout_costs<T>(
        &mut self,
        task: &T,
        start: &State,
        samples: ArrayView3<f64>,
        costs: &mut [f64],
        paths: &mut [f64],
    ) -> Result<()>
    where
        M: Send,
        T: Task + Sync,
    {
        let (n, h, _) = samples.dim();
        let k = self.members();
        let task = &self.planning_task(task).planned_at(start.time);
        let stride = if paths.is_empty() { 0 } else { h * self.model().nq() };
        debug_assert_eq!(costs.len(), n);
        debug_assert!(paths.is_empty() || paths.len() == n * stride);
        // One slot per (sample, member). Whichever worker is free claims the next index,
        // so the caller starts at once and a worker that wakes late simply takes fewer.
        // Which data runs which rollout does not matter: a rollout's bits depend only on
        // (start, actions, member), and each result lands in its own slot.
        let mut member_costs = vec![0.0; n * k];
        let mut path_chunks = paths.chunks_mut(stride.max(1));
        let slots: Vec<Mutex<Option<RolloutSlot>>> = member_costs
            .iter_mut()
            .enumerate()
            .map(|(i, cost)| {
                let recorded = stride > 0 && i % k == 0;
                Mutex::new(Some((cost, if recorded { path_chunks.next().unwrap() } else { &mut [][..] })))
            })
            .collect();
        let next = AtomicUsize::new(0);
        let work = |data: &mut [Data<M>]| -> Result<()> {
            loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(slot) = slots.get(i) else { return Ok(()) };
                let (cost, path) = slot.lock().expect("no rollout panics holding a slot").take().expect("claimed once");
                let (sample, member) = (i / k, i % k);
                *cost =
                    rollout_cost_recording(&mut data[member], task, start, samples.index_axis(Axis(0), sample), path)?;
            }
        };
        let (own, others) = self.workers.split_first_mut().expect("at least one worker");
        match &self.pool {
            Some(pool) => {
                let results: Vec<Mutex<Result<()>>> = others.iter().map(|_| Mutex::new(Ok(()))).collect();
                let work = &work;
                let mine = pool.in_place_scope(|scope| {
                    for (data, result) in others.iter_mut().zip(&results) {
                        scope.spawn(move |_| *result.lock().expect("results are only written here") = work(data));
                    }
                    work(own)
                });
                results.into_iter().try_fold((), |(), r| r.into_inner().expect("results are only written here"))?;
                mine?;
            }
            None => work(own)?,
        }
        drop(slots);
        for (cost, members) in costs.iter_mut().zip(member_costs.chunks_mut(k)) {
            *cost = self.risk.combine(members);
        }
        Ok(())
    }

    /// `f(data, i)` for every `i` in `0..count`, across the worker threads (the first
    /// member's data of each), gathered by index: as with the rollouts, whichever worker
    /// is free claims the next index, so the results' bits do not depend on the thread
    /// count as long as each call starts by restoring a state. The first error wins.
    pub fn map_indices<R, F>(&mut self, count: usize, f: F) -> Result<Vec<R>>
    where
        M: Send,
        R: Send,
        F: Fn(&mut Data<M>, usize) -> Result<R> + Sync,
    {
        let slots: Vec<Mutex<Option<Result<R>>>> = (0..count).map(|_| Mutex::new(None)).collect();
        let next = AtomicUsize::new(0);
        let work = |data: &mut Data<M>| loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            let Some(slot) = slots.get(i) else { return };
            let result = f(data, i);
            *slot.lock().expect("no call panics holding a slot") = Some(result);
        };
        let (own, others) = self.workers.split_first_mut().expect("at least one worker");
        match &self.pool {
            Some(pool) => {
                let work = &work;
                pool.in_place_scope(|scope| {
                    for data in others.iter_mut() {
                        scope.spawn(move |_| work(&mut data[0]));
                    }
                    work(&mut own[0])
                });
            }
            None => work(&mut own[0]),
        }
        slots
            .into_iter()
            .map(|slot| slot.into_inner().expect("no call panics holding a slot").expect("every index is claimed"))
            .collect()
    }
}
