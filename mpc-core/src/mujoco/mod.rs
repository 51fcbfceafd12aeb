//! Safe handles over MuJoCo: the only module of `mpc-core` with `unsafe`.
//!
//! [`Model`] owns an `mjModel*`; [`Data`] owns an `mjData*` and holds its model (a
//! `&Model`, an `Arc<Model>`, anything that derefs to one), so data can never outlive
//! the model it was made from. Every MuJoCo call that can raise an error goes through
//! the C shim's guard, so an error is an [`Err`] with MuJoCo's message, never a blocked
//! stdin, a `MUJOCO_LOG.TXT` or an exit.

use std::ffi::{CStr, CString};
use std::ops::Deref;
use std::path::Path;
use std::ptr::NonNull;
use std::sync::Once;

use mujoco_sys as sys;

use crate::error::{Error, Result};

mod geoms;
mod readouts;
pub use geoms::{Geom, GeomShape};
pub use readouts::{Mocap, Sensor};

static INSTALL_HANDLERS: Once = Once::new();

/// Installs the shim's error and warning handlers once per process.
fn ensure_handlers() {
    INSTALL_HANDLERS.call_once(|| {
        // SAFETY: the shim only stores two function pointers in MuJoCo's globals; this
        // runs once, before any other MuJoCo call of this library.
        unsafe { sys::mjshim_install_handlers() }
    });
}

/// This thread's last MuJoCo error message.
fn last_error() -> String {
    // SAFETY: the shim returns a pointer to a NUL-terminated thread-local buffer that
    // lives as long as the thread; we copy it out at once.
    unsafe { CStr::from_ptr(sys::mjshim_last_error()) }.to_string_lossy().into_owned()
}

/// MuJoCo's messages span lines; an error is one line.
fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The library's MuJoCo version, e.g. 222 for 2.2.2.
pub fn mujoco_version() -> i32 {
    // SAFETY: mj_version has no preconditions.
    unsafe { sys::mj_version() }
}

/// A compiled MuJoCo model. Read-only once loaded, so it is `Send` and `Sync`.
#[derive(Debug)]
pub struct Model {
    ptr: NonNull<sys::mjModel>,
    ctrl_ranges: Vec<(f64, f64)>,
}

// SAFETY: the model is never mutated through a shared reference after loading, and
// MuJoCo's step/forward take it as `const mjModel*`; many threads may read it at once.
unsafe impl Send for Model {}
// SAFETY: as above: shared access is read-only.
unsafe impl Sync for Model {}

impl Drop for Model {
    fn drop(&mut self) {
        // SAFETY: we own the pointer, made by mj_loadXML; every Data borrows or holds
        // the model, so none is alive here.
        unsafe { sys::mj_deleteModel(self.ptr.as_ptr()) }
    }
}

impl Model {
    /// Loads and compiles an MJCF file. On failure the error carries MuJoCo's own text;
    /// a warning MuJoCo leaves in its buffer on success is not a failure.
    ///
    /// MuJoCo's compiler swaps the process-wide error handler for its own while it runs:
    /// load models before other threads start stepping, not while they step.
    pub fn from_xml(path: impl AsRef<Path>) -> Result<Model> {
        ensure_handlers();
        let path = path.as_ref();
        let load_error = |message: String| Error::Load { path: path.to_path_buf(), message };
        if path.is_dir() {
            return Err(load_error("is a directory, not an MJCF file".into()));
        }
        if !path.exists() {
            return Err(load_error("no such file".into()));
        }
        let c_path = path_to_cstring(path).ok_or_else(|| load_error("the path contains a NUL byte".into()))?;
        Model::compile(path, |buf, raw| {
            // SAFETY: c_path is NUL-terminated, buf is writable for its stated length, raw
            // is a valid out pointer; the guard catches MuJoCo errors raised while compiling.
            unsafe { sys::mjshim_load_xml(c_path.as_ptr(), buf.as_mut_ptr(), buf.len() as i32, raw) }
        })
    }

    /// Compiles MJCF text held in memory (the built-in models of
    /// [`crate::TaskName::model`] are loaded this way, touching no file). `name` stands for
    /// its file name in errors; the text should not include other files.
    pub fn from_xml_str(name: &str, xml: &str) -> Result<Model> {
        ensure_handlers();
        let load_error = |message: &str| Error::Load { path: name.into(), message: message.into() };
        let c_name = CString::new(name).map_err(|_| load_error("the name contains a NUL byte"))?;
        if xml.trim().is_empty() {
            return Err(load_error("the MJCF text is empty"));
        }
        let len = i32::try_from(xml.len()).map_err(|_| load_error("the text is over 2 GiB"))?;
        Model::compile(Path::new(name), |buf, raw| {
            // SAFETY: c_name is NUL-terminated; xml is valid for len bytes (the shim copies
            // exactly len of them); buf is writable for its stated length; raw is a valid
            // out pointer; the guard catches MuJoCo errors raised while compiling.
            unsafe {
                sys::mjshim_load_xml_string(
                    c_name.as_ptr(),
                    xml.as_ptr().cast(),
                    len,
                    buf.as_mut_ptr(),
                    buf.len() as i32,
                    raw,
                )
            }
        })
    }

    /// Runs a shim loader (`load(buf, raw)`: 0 done, 1 a MuJoCo error, 2 a message left
    /// in `buf`) and checks what it made.
    fn compile(
        path: &Path,
        load: impl FnOnce(&mut [std::os::raw::c_char], &mut *mut sys::mjModel) -> i32,
    ) -> Result<Model> {
        let load_error = |message: String| Error::Load { path: path.to_path_buf(), message };
        let mut buf = vec![0 as std::os::raw::c_char; 1024];
        let mut raw: *mut sys::mjModel = std::ptr::null_mut();
        let rc = load(&mut buf, &mut raw);
        // SAFETY: MuJoCo (or the shim) NUL-terminates what it writes into buf (zeroed to
        // begin with, and never written to its last byte).
        let text = one_line(&unsafe { CStr::from_ptr(buf.as_ptr()) }.to_string_lossy());
        match NonNull::new(raw) {
            Some(ptr) if rc == 0 => {
                let mut model = Model { ptr, ctrl_ranges: Vec::new() };
                model.ctrl_ranges = model.read_ctrl_ranges();
                // MuJoCo rejects `ctrlrange="1 -1"` but not a NaN bound (its check is
                // `low >= high`), and clipping an action to a NaN bound would panic.
                if let Some(i) = model.ctrl_ranges.iter().position(|(lo, hi)| lo.is_nan() || hi.is_nan()) {
                    return Err(load_error(format!("actuator {i} has NaN in its ctrlrange")));
                }
                Ok(model)
            }
            _ if rc == 1 => Err(load_error(one_line(&last_error()))),
            _ if text.is_empty() => Err(load_error("MuJoCo returned no model and no message".into())),
            _ => Err(load_error(text)),
        }
    }

    /// A deep copy with its own memory (a parameter scaled in one does not touch the other).
    pub fn try_clone(&self) -> Result<Model> {
        ensure_handlers();
        let mut raw: *mut sys::mjModel = std::ptr::null_mut();
        // SAFETY: the model is valid and only read; raw is a valid out pointer; the guard
        // catches an allocation error.
        let rc = unsafe { sys::mjshim_copy_model(self.ptr.as_ptr(), &mut raw) };
        match NonNull::new(raw) {
            Some(ptr) if rc == 0 => Ok(Model { ptr, ctrl_ranges: self.ctrl_ranges.clone() }),
            _ => Err(Error::Mujoco(one_line(&last_error()))),
        }
    }

    fn raw(&self) -> &sys::mjModel {
        // SAFETY: the pointer is valid for the model's lifetime and only read here.
        unsafe { self.ptr.as_ref() }
    }

    /// Number of position coordinates.
    pub fn nq(&self) -> usize {
        self.raw().nq as usize
    }
    /// Number of degrees of freedom (velocity coordinates).
    pub fn nv(&self) -> usize {
        self.raw().nv as usize
    }
    /// Number of actuators (controls).
    pub fn nu(&self) -> usize {
        self.raw().nu as usize
    }
    /// Number of actuator activations.
    pub fn na(&self) -> usize {
        self.raw().na as usize
    }
    /// Physics timestep, seconds.
    pub fn timestep(&self) -> f64 {
        self.raw().opt.timestep
    }

    fn name_to_id(&self, kind: sys::mjtObj, name: &str) -> Option<usize> {
        let c_name = CString::new(name).ok()?;
        // SAFETY: the model is valid and c_name NUL-terminated; mj_name2id only reads.
        let id = unsafe { sys::mj_name2id(self.ptr.as_ptr(), kind as i32, c_name.as_ptr()) };
        usize::try_from(id).ok()
    }

    fn id_to_name(&self, kind: sys::mjtObj, id: usize) -> Option<String> {
        let id = i32::try_from(id).ok()?;
        // SAFETY: the model is valid; mj_id2name returns null for a bad id or an unnamed
        // object, else a NUL-terminated name inside the model, copied here at once.
        let name = unsafe { sys::mj_id2name(self.ptr.as_ptr(), kind as i32, id) };
        // SAFETY: non-null names point at NUL-terminated text that lives with the model.
        (!name.is_null()).then(|| unsafe { CStr::from_ptr(name) }.to_string_lossy().into_owned())
    }

    /// Index of the named joint's first coordinate in `qpos`.
    pub fn joint_qpos_index(&self, name: &str) -> Result<usize> {
        let id = self.name_to_id(sys::mjtObj__mjOBJ_JOINT, name).ok_or_else(|| Error::MissingJoint(name.into()))?;
        Ok(self.int_slice(self.raw().jnt_qposadr, self.raw().njnt)[id] as usize)
    }

    /// Index of the named joint's first degree of freedom in `qvel`.
    pub fn joint_dof_index(&self, name: &str) -> Result<usize> {
        let id = self.name_to_id(sys::mjtObj__mjOBJ_JOINT, name).ok_or_else(|| Error::MissingJoint(name.into()))?;
        Ok(self.int_slice(self.raw().jnt_dofadr, self.raw().njnt)[id] as usize)
    }

    /// Index of the named actuator in `ctrl`.
    pub fn actuator_index(&self, name: &str) -> Result<usize> {
        self.name_to_id(sys::mjtObj__mjOBJ_ACTUATOR, name).ok_or_else(|| Error::MissingActuator(name.into()))
    }

    /// Index of the named body.
    pub fn body_index(&self, name: &str) -> Result<usize> {
        self.name_to_id(sys::mjtObj__mjOBJ_BODY, name).ok_or_else(|| Error::MissingBody(name.into()))
    }

    /// Index of the named site, if the model has one.
    pub fn site_index(&self, name: &str) -> Option<usize> {
        self.name_to_id(sys::mjtObj__mjOBJ_SITE, name)
    }

    /// Each actuator's control range `(low, high)`; unlimited actuators get `(-inf, inf)`.
    pub fn ctrl_ranges(&self) -> &[(f64, f64)] {
        &self.ctrl_ranges
    }

    fn read_ctrl_ranges(&self) -> Vec<(f64, f64)> {
        let nu = self.raw().nu;
        let limited = self.byte_slice(self.raw().actuator_ctrllimited, nu);
        let range = self.num_slice(self.raw().actuator_ctrlrange, 2 * nu);
        (0..nu as usize)
            .map(
                |i| if limited[i] != 0 { (range[2 * i], range[2 * i + 1]) } else { (f64::NEG_INFINITY, f64::INFINITY) },
            )
            .collect()
    }

    /// Scales a model parameter, e.g. to give the planner a model that differs from the
    /// world's. Exclusive access (`&mut self`) means no data is stepping meanwhile.
    pub fn scale(&mut self, parameter: Parameter, factor: f64) -> Result<()> {
        if !(factor.is_finite() && factor > 0.0) {
            return Err(Error::InvalidConfig(format!("a model scale factor must be finite and > 0, got {factor}")));
        }
        let raw = self.raw();
        let (nbody, nu, nv) = (raw.nbody as usize, raw.nu as usize, raw.nv as usize);
        let (mass, inertia, ipos, gear, damping) =
            (raw.body_mass, raw.body_inertia, raw.body_ipos, raw.actuator_gear, raw.dof_damping);
        // SAFETY: each array is allocated by the compiler with the stated size and lives
        // as long as the model; `&mut self` makes this the only access.
        unsafe {
            match parameter {
                Parameter::BodyMass(b) if b < nbody => {
                    // a denser body of the same shape: mass and inertia scale together
                    slice_mut_or_empty(mass, nbody)[b] *= factor;
                    slice_mut_or_empty(inertia, 3 * nbody)[3 * b..3 * b + 3].iter_mut().for_each(|i| *i *= factor);
                }
                Parameter::BodyLength(b) if b < nbody => {
                    // the same mass stretched: the centre of mass moves out, inertia grows as length^2
                    slice_mut_or_empty(ipos, 3 * nbody)[3 * b..3 * b + 3].iter_mut().for_each(|p| *p *= factor);
                    let inertia = &mut slice_mut_or_empty(inertia, 3 * nbody)[3 * b..3 * b + 3];
                    inertia.iter_mut().for_each(|i| *i *= factor * factor);
                }
                Parameter::Gear => slice_mut_or_empty(gear, 6 * nu).iter_mut().for_each(|g| *g *= factor),
                Parameter::Damping => slice_mut_or_empty(damping, nv).iter_mut().for_each(|d| *d *= factor),
                Parameter::BodyMass(b) | Parameter::BodyLength(b) => {
                    return Err(Error::Shape(format!("body {b} out of range (the model has {nbody})")))
                }
            }
        }
        self.set_const()
    }

    /// Recomputes the constants MuJoCo derives from the parameters (subtree masses, ...).
    fn set_const(&mut self) -> Result<()> {
        let mut raw: *mut sys::mjData = std::ptr::null_mut();
        // SAFETY: the model is valid; raw is a valid out pointer.
        if unsafe { sys::mjshim_make_data(self.ptr.as_ptr(), &mut raw) } != 0 || raw.is_null() {
            return Err(Error::Mujoco(last_error()));
        }
        // SAFETY: model and the fresh data belong together; the data is deleted right after.
        let rc = unsafe { sys::mjshim_set_const(self.ptr.as_ptr(), raw) };
        // SAFETY: raw came from mj_makeData and nothing else holds it.
        unsafe { sys::mj_deleteData(raw) };
        if rc == 0 {
            Ok(())
        } else {
            Err(Error::Mujoco(last_error()))
        }
    }

    fn int_slice(&self, ptr: *const i32, len: i32) -> &[i32] {
        // SAFETY: ptr is one of the model's arrays, allocated with `len` elements by the
        // compiler, and lives as long as the model.
        unsafe { slice_or_empty(ptr, len as usize) }
    }
    fn byte_slice(&self, ptr: *const u8, len: i32) -> &[u8] {
        // SAFETY: as in int_slice.
        unsafe { slice_or_empty(ptr, len as usize) }
    }
    fn num_slice(&self, ptr: *const f64, len: i32) -> &[f64] {
        // SAFETY: as in int_slice.
        unsafe { slice_or_empty(ptr, len as usize) }
    }
}

#[cfg(unix)]
fn path_to_cstring(path: &Path) -> Option<CString> {
    use std::os::unix::ffi::OsStrExt;
    CString::new(path.as_os_str().as_bytes()).ok()
}
#[cfg(not(unix))]
fn path_to_cstring(path: &Path) -> Option<CString> {
    CString::new(path.to_str()?).ok()
}

/// A slice over a MuJoCo array. MuJoCo leaves the pointer null for a zero-size array.
///
/// # Safety
/// `ptr` must be null with `len == 0`, or valid for `len` reads for the returned lifetime.
unsafe fn slice_or_empty<'a, T>(ptr: *const T, len: usize) -> &'a [T] {
    if len == 0 || ptr.is_null() {
        &[]
    } else {
        // SAFETY: guaranteed by the caller.
        unsafe { std::slice::from_raw_parts(ptr, len) }
    }
}

/// A model parameter [`Model::scale`] can change.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    /// A body's mass (and its inertia with it).
    BodyMass(usize),
    /// A body's length: its centre of mass and inertia, mass unchanged.
    BodyLength(usize),
    /// Every actuator's gear.
    Gear,
    /// Every degree of freedom's damping.
    Damping,
}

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

/// Simulation data of one [`Model`]; `M` holds the model (`&Model`, `Arc<Model>`, ...).
pub struct Data<M: Deref<Target = Model>> {
    model: M,
    ptr: NonNull<sys::mjData>,
    mj_steps: u64,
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
        ensure_handlers();
        let mut raw: *mut sys::mjData = std::ptr::null_mut();
        // SAFETY: the model pointer is valid; raw is a valid out pointer; the guard
        // catches an allocation error raised by mj_makeData.
        let rc = unsafe { sys::mjshim_make_data(model.ptr.as_ptr(), &mut raw) };
        match NonNull::new(raw) {
            Some(ptr) if rc == 0 => Ok(Data { model, ptr, mj_steps: 0 }),
            _ => Err(Error::Mujoco(last_error())),
        }
    }

    /// The model this data belongs to.
    pub fn model(&self) -> &Model {
        &self.model
    }

    fn raw(&self) -> &sys::mjData {
        // SAFETY: the pointer is valid for self's lifetime; shared access only reads.
        unsafe { self.ptr.as_ref() }
    }

    /// Simulation time, seconds.
    pub fn time(&self) -> f64 {
        self.raw().time
    }
    /// Number of `mj_step` calls made on this data since it was made.
    pub fn mj_steps(&self) -> u64 {
        self.mj_steps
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
        // SAFETY: model and data are valid and belong together (the data holds its
        // model); the guard turns a MuJoCo error into rc = 1 and resets the data.
        let rc = unsafe { sys::mjshim_step(self.model.ptr.as_ptr(), self.ptr.as_ptr(), n) };
        self.mj_steps += nstep as u64;
        if rc == 0 {
            Ok(())
        } else {
            Err(Error::Mujoco(last_error()))
        }
    }

    /// Recomputes every derived quantity (positions of bodies, sites, ...) from the state.
    pub fn forward(&mut self) -> Result<()> {
        // SAFETY: as in step.
        let rc = unsafe { sys::mjshim_forward(self.model.ptr.as_ptr(), self.ptr.as_ptr()) };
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
        [sys::mjtWarning__mjWARN_BADQPOS, sys::mjtWarning__mjWARN_BADQVEL, sys::mjtWarning__mjWARN_BADQACC]
            .iter()
            .any(|&i| w[i as usize].number > 0)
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
}

/// # Safety
/// As [`slice_or_empty`], and no other reference to the array may exist meanwhile.
unsafe fn slice_mut_or_empty<'a, T>(ptr: *mut T, len: usize) -> &'a mut [T] {
    if len == 0 || ptr.is_null() {
        &mut []
    } else {
        // SAFETY: guaranteed by the caller.
        unsafe { std::slice::from_raw_parts_mut(ptr, len) }
    }
}
