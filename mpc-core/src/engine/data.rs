//! [`Data`]: one simulation state of a [`Model`], and [`State`], the snapshot that
//! restores it exactly.

use std::ops::Deref;
use std::ptr::NonNull;
use std::time::Instant;

use mujoco_sys as sys;

use super::engine_time::EngineTime;
use super::ffi::{ensure_handlers, last_error, slice_mut_or_empty, slice_or_empty};
use super::model::Model;
use crate::error::{Error, Result};

/// A full snapshot of the dynamical state: everything `mj_step` reads to continue.
///
/// Besides the chapter's `qpos`/`qvel` it keeps `act`, `time` and `qacc_warmstart`
/// (the constraint solver's warm start), so a restored rollout depends only on
/// (snapshot, actions), never on what the data did before.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Simulation time, seconds.
    pub time: f64,
    /// Positions, length nq.
    pub qpos: Vec<f64>,
    /// Velocities, length nv.
    pub qvel: Vec<f64>,
    /// Actuator activations, length na.
    pub act: Vec<f64>,
    /// The constraint solver's warm start, length nv.
    pub qacc_warmstart: Vec<f64>,
}

/// The first stages of `mj_forward` that [`Data::restore_stages`] recomputes, each with
/// the ones before it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stages {
    /// `mj_kinematics`: the poses of bodies, sites and geoms.
    Poses = 1,
    /// And `mj_comPos`: the subtrees' centres of mass and the motion subspaces.
    CentresOfMass = 2,
    /// And `mj_comVel`: the bodies' velocities.
    Velocities = 3,
}

/// Simulation data of one [`Model`]; `M` holds the model (`&Model`, `Arc<Model>`, ...).
pub struct Data<M: Deref<Target = Model>> {
    pub(super) model: M,
    pub(super) ptr: NonNull<sys::mjData>,
    pub(super) mj_steps: u64,
    mj_forwards: u64,
    /// Time inside MuJoCo's `mj_step` and `mj_forward`, once [`Data::time_engine`] asks.
    pub(super) engine_time: Option<EngineTime>,
}

// SAFETY: the mjData is owned exclusively by this value; moving it to another thread
// is sound when the model handle can move too.
unsafe impl<M: Deref<Target = Model> + Send> Send for Data<M> {}
// SAFETY: `&self` methods only read the data; every mutation takes `&mut self`.
unsafe impl<M: Deref<Target = Model> + Sync> Sync for Data<M> {}

impl<M: Deref<Target = Model>> Drop for Data<M> {
    fn drop(&mut self) {
        // SAFETY: we own the pointer, made by mj_makeData; nothing borrows it past self.
        unsafe { sys::mj_deleteData(self.ptr.as_ptr()) }
    }
}

impl<M: Deref<Target = Model>> std::fmt::Debug for Data<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Data").field("time", &self.time()).field("mj_steps", &self.mj_steps).finish()
    }
}

impl<M: Deref<Target = Model>> Data<M> {
    /// Makes data for `model`, in the model's default state (`qpos0`, at rest).
    pub fn new(model: M) -> Result<Self> {
        ensure_handlers()?;
        let mut raw: *mut sys::mjData = std::ptr::null_mut();
        // SAFETY: the model pointer is valid; raw is a valid out pointer; the guard
        // catches an allocation error raised by mj_makeData.
        let rc = unsafe { sys::mjshim_make_data(model.ptr.as_ptr(), &mut raw) };
        match NonNull::new(raw) {
            Some(ptr) if rc == 0 => Ok(Data { model, ptr, mj_steps: 0, mj_forwards: 0, engine_time: None }),
            _ => Err(Error::Mujoco(last_error())),
        }
    }

    /// The model this data belongs to.
    pub fn model(&self) -> &Model {
        &self.model
    }

    pub(super) fn raw(&self) -> &sys::mjData {
        // SAFETY: the pointer is valid for self's lifetime; shared access only reads.
        unsafe { self.ptr.as_ref() }
    }

    /// Simulation time, seconds.
    pub fn time(&self) -> f64 {
        self.raw().time
    }
    /// Sets the simulation time, seconds (a keyframe's, say; what a task moves by time
    /// reads it).
    pub fn set_time(&mut self, time: f64) {
        // SAFETY: the pointer is valid for self's lifetime; the exclusive borrow of self
        // makes this the only access.
        unsafe { self.ptr.as_mut() }.time = time;
    }
    /// Number of `mj_step` calls made on this data since it was made.
    pub fn mj_steps(&self) -> u64 {
        self.mj_steps
    }
    /// Number of `mj_forward` calls made on this data since it was made: each
    /// [`Data::forward`] and [`Data::restore`] (the ones inside `mj_step` are its own).
    pub fn mj_forwards(&self) -> u64 {
        self.mj_forwards
    }

    /// From now on, times every `mj_step` and `mj_forward` call (off by default: two
    /// clock reads a call, nothing else changes; the states are the same bits).
    pub fn time_engine(&mut self) {
        self.engine_time.get_or_insert_with(EngineTime::default);
    }

    /// The time spent inside MuJoCo since [`Data::time_engine`]; `None` if never asked.
    pub fn engine_time(&self) -> Option<EngineTime> {
        self.engine_time
    }

    /// Positions, length `nq`.
    pub fn qpos(&self) -> &[f64] {
        // SAFETY: mjData arrays are allocated with the model's sizes and live as long
        // as the data; the shared borrow of self forbids a concurrent write.
        unsafe { slice_or_empty(self.raw().qpos, self.model.nq()) }
    }
    /// Velocities, length `nv`.
    pub fn qvel(&self) -> &[f64] {
        // SAFETY: as in qpos.
        unsafe { slice_or_empty(self.raw().qvel, self.model.nv()) }
    }
    /// Controls, length `nu`.
    pub fn ctrl(&self) -> &[f64] {
        // SAFETY: as in qpos.
        unsafe { slice_or_empty(self.raw().ctrl, self.model.nu()) }
    }
    /// Actuator activations, length `na`.
    pub fn act(&self) -> &[f64] {
        // SAFETY: as in qpos.
        unsafe { slice_or_empty(self.raw().act, self.model.na()) }
    }

    /// Mutable positions, length `nq`.
    pub fn qpos_mut(&mut self) -> &mut [f64] {
        let n = self.model.nq();
        // SAFETY: as in qpos; the exclusive borrow of self makes this the only access.
        unsafe { slice_mut_or_empty(self.raw().qpos, n) }
    }
    /// Mutable velocities, length `nv`.
    pub fn qvel_mut(&mut self) -> &mut [f64] {
        let n = self.model.nv();
        // SAFETY: as in qpos_mut.
        unsafe { slice_mut_or_empty(self.raw().qvel, n) }
    }
    /// Mutable controls, length `nu`.
    pub fn ctrl_mut(&mut self) -> &mut [f64] {
        let n = self.model.nu();
        // SAFETY: as in qpos_mut.
        unsafe { slice_mut_or_empty(self.raw().ctrl, n) }
    }
    /// Mutable activations, length `na`.
    pub fn act_mut(&mut self) -> &mut [f64] {
        let n = self.model.na();
        // SAFETY: as in qpos_mut.
        unsafe { slice_mut_or_empty(self.raw().act, n) }
    }
    fn qacc_warmstart_mut(&mut self) -> &mut [f64] {
        let n = self.model.nv();
        // SAFETY: as in qpos_mut.
        unsafe { slice_mut_or_empty(self.raw().qacc_warmstart, n) }
    }
    fn qacc_warmstart(&self) -> &[f64] {
        // SAFETY: as in qpos.
        unsafe { slice_or_empty(self.raw().qacc_warmstart, self.model.nv()) }
    }

    /// World position of site `i`, as of the last `forward` (or the start of the last step).
    pub fn site_xpos(&self, i: usize) -> Option<[f64; 3]> {
        let n = self.model.raw().nsite as usize;
        // SAFETY: site_xpos holds 3 x nsite numbers, allocated with the data.
        let all = unsafe { slice_or_empty(self.raw().site_xpos, 3 * n) };
        all.get(3 * i..3 * i + 3).map(|p| [p[0], p[1], p[2]])
    }

    /// Sets the controls to `action`, each clipped to its actuator's `ctrlrange`.
    pub fn set_ctrl_clipped(&mut self, action: &[f64]) {
        let n = self.model.nu();
        // SAFETY: as in qpos_mut; the model is borrowed through the other field.
        let ctrl = unsafe { slice_mut_or_empty(self.raw().ctrl, n) };
        for ((c, &a), &(lo, hi)) in ctrl.iter_mut().zip(action).zip(self.model.ctrl_ranges()) {
            *c = a.clamp(lo, hi);
        }
    }

    /// Advances the physics `nstep` times with the current controls.
    pub fn step(&mut self, nstep: usize) -> Result<()> {
        let n = i32::try_from(nstep).map_err(|_| Error::InvalidConfig(format!("{nstep} steps in one call")))?;
        let t0 = self.engine_time.map(|_| Instant::now());
        // SAFETY: model and data are valid and belong together (the data holds its
        // model); the guard turns a MuJoCo error into rc = 1 and resets the data.
        let rc = unsafe { sys::mjshim_step(self.model.ptr.as_ptr(), self.ptr.as_ptr(), n) };
        if let (Some(t0), Some(time)) = (t0, &mut self.engine_time) {
            time.step += t0.elapsed();
        }
        self.mj_steps += nstep as u64;
        if rc == 0 {
            Ok(())
        } else {
            Err(Error::Mujoco(last_error()))
        }
    }

    /// Recomputes every derived quantity (positions of bodies, sites, ...) from the state.
    pub fn forward(&mut self) -> Result<()> {
        let t0 = self.engine_time.map(|_| Instant::now());
        // SAFETY: as in step.
        let rc = unsafe { sys::mjshim_forward(self.model.ptr.as_ptr(), self.ptr.as_ptr()) };
        if let (Some(t0), Some(time)) = (t0, &mut self.engine_time) {
            time.forward += t0.elapsed();
        }
        self.mj_forwards += 1;
        if rc == 0 {
            Ok(())
        } else {
            Err(Error::Mujoco(last_error()))
        }
    }

    /// Resets to the model's default state (`qpos0`, at rest, time 0). Clears the
    /// whole ~3 MB arena: fine for an episode start, too slow for a rollout rewind.
    pub fn reset(&mut self) -> Result<()> {
        // SAFETY: as in step.
        let rc = unsafe { sys::mjshim_reset_data(self.model.ptr.as_ptr(), self.ptr.as_ptr()) };
        if rc == 0 {
            Ok(())
        } else {
            Err(Error::Mujoco(last_error()))
        }
    }

    /// Whether MuJoCo found NaN, inf or a huge value in qpos, qvel or qacc since the last
    /// [`Data::restore`]. MuJoCo then silently resets to `qpos0` and carries on, so a
    /// rollout that tripped this is invalid whatever its cost says.
    pub fn diverged(&self) -> bool {
        let w = &self.raw().warning;
        [sys::mjWARN_BADQPOS, sys::mjWARN_BADQVEL, sys::mjWARN_BADQACC].iter().any(|&i| w[i as usize].number > 0)
    }

    /// Snapshot of the full dynamical state.
    pub fn snapshot(&self) -> State {
        State {
            time: self.time(),
            qpos: self.qpos().to_vec(),
            qvel: self.qvel().to_vec(),
            act: self.act().to_vec(),
            qacc_warmstart: self.qacc_warmstart().to_vec(),
        }
    }

    /// Rewinds to a snapshot, as the chapter's `set_state` does (write the state, zero
    /// the controls, `mj_forward`), plus time, activations, the solver's warm start and
    /// the divergence counters, so the next `mj_step` continues from exactly there.
    pub fn restore(&mut self, state: &State) -> Result<()> {
        let m = &self.model;
        if state.qpos.len() != m.nq()
            || state.qvel.len() != m.nv()
            || state.act.len() != m.na()
            || state.qacc_warmstart.len() != m.nv()
        {
            return Err(Error::Shape("the state was taken from a model of another size".into()));
        }
        self.qpos_mut().copy_from_slice(&state.qpos);
        self.qvel_mut().copy_from_slice(&state.qvel);
        self.act_mut().copy_from_slice(&state.act);
        self.qacc_warmstart_mut().copy_from_slice(&state.qacc_warmstart);
        self.ctrl_mut().fill(0.0);
        // SAFETY: exclusive access through &mut self; plain field writes.
        let raw = unsafe { self.ptr.as_mut() };
        raw.time = state.time;
        for w in raw.warning.iter_mut() {
            w.number = 0;
        }
        self.forward()
    }

    /// Moves to `state`'s positions, velocities and time and recomputes only `stages`,
    /// the first stages of `mj_forward` (the same bits [`Data::restore`] gives what they
    /// compute); every other derived quantity, sensors among them, is left as it was,
    /// stale, until the next [`Data::restore`], [`Data::forward`] or step. For reading
    /// poses or motions at many nearby states cheaply (the gradient step's cost fit); not
    /// counted as an `mj_forward`.
    pub fn restore_stages(&mut self, state: &State, stages: Stages) -> Result<()> {
        if state.qpos.len() != self.model.nq() || state.qvel.len() != self.model.nv() {
            return Err(Error::Shape("the state was taken from a model of another size".into()));
        }
        self.qpos_mut().copy_from_slice(&state.qpos);
        self.qvel_mut().copy_from_slice(&state.qvel);
        self.set_time(state.time);
        let t0 = self.engine_time.map(|_| Instant::now());
        // SAFETY: as in step; `stages` is 1, 2 or 3.
        let rc = unsafe { sys::mjshim_kinematics(self.model.ptr.as_ptr(), self.ptr.as_ptr(), stages as i32) };
        if let (Some(t0), Some(time)) = (t0, &mut self.engine_time) {
            time.forward += t0.elapsed();
        }
        if rc == 0 {
            Ok(())
        } else {
            Err(Error::Mujoco(last_error()))
        }
    }
}
