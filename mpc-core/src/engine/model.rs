//! [`Model`]: a compiled MJCF, read-only once loaded, and the parameters that scale it.

use std::ffi::{CStr, CString};
use std::path::Path;
use std::ptr::NonNull;

use mujoco_sys as sys;

use super::ffi::{count, ensure_handlers, last_error, one_line, path_to_cstring, slice_mut_or_empty, slice_or_empty};
use crate::error::{Error, Result};

/// A compiled MuJoCo model. Read-only once loaded, so it is `Send` and `Sync`.
#[derive(Debug)]
pub struct Model {
    pub(super) ptr: NonNull<sys::mjModel>,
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
        ensure_handlers()?;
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
        ensure_handlers()?;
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

    /// Loads a model saved as MJB (what [`Model::to_mjb`] and `mj_saveModel` write)
    /// from memory. MJB is tied to the MuJoCo release that wrote it: bytes of another
    /// release, or bytes that are no model, are an error that says so. `name` stands for
    /// its file name in errors.
    pub fn from_mjb(name: &str, mjb: &[u8]) -> Result<Model> {
        ensure_handlers()?;
        let load_error = |message: String| Error::Load { path: name.into(), message };
        let c_name = CString::new(name).map_err(|_| load_error("the name contains a NUL byte".into()))?;
        if mjb.is_empty() {
            return Err(load_error("the MJB is empty".into()));
        }
        let len = i32::try_from(mjb.len()).map_err(|_| load_error("the MJB is over 2 GiB".into()))?;
        let loaded = Model::compile(Path::new(name), |buf, raw| {
            // SAFETY: c_name is NUL-terminated; mjb is valid for len bytes (the shim copies
            // exactly len of them); buf is writable for its stated length; raw is a valid
            // out pointer; the guard catches MuJoCo errors raised while loading.
            unsafe {
                sys::mjshim_load_mjb(c_name.as_ptr(), mjb.as_ptr().cast(), len, buf.as_mut_ptr(), buf.len() as i32, raw)
            }
        });
        let release = crate::engine::loaded_version();
        loaded.map_err(|e| match e {
            Error::Load { path, message } if message == "MuJoCo returned no model and no message" => Error::Load {
                path,
                message: format!(
                    "not an MJB of MuJoCo {release}: a model saved by another release, or bytes that are no model"
                ),
            },
            Error::Load { path, message } => {
                Error::Load { path, message: format!("not an MJB of MuJoCo {release}: {message}") }
            }
            other => other,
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
                // SAFETY: the model is valid; the shim only reads a count.
                let actuators = unsafe { sys::mjshim_actuator_count(ptr.as_ptr()) };
                if usize::try_from(actuators).ok() != Some(model.nu()) {
                    return Err(load_error(format!(
                        "{actuators} actuators drive {} controls: actuators with several controls are not supported",
                        model.nu()
                    )));
                }
                model.ctrl_ranges = model.read_ctrl_ranges();
                // MuJoCo rejects `ctrlrange="1 -1"` but not a NaN bound (its check is
                // `low >= high`), and clipping an action to a NaN bound would panic.
                if let Some(i) = model.ctrl_ranges.iter().position(|(lo, hi)| lo.is_nan() || hi.is_nan()) {
                    return Err(load_error(format!("actuator {i} has NaN in its ctrlrange")));
                }
                Ok(model)
            }
            _ if rc == 1 => Err(load_error(last_error())),
            _ if text.is_empty() => Err(load_error("MuJoCo returned no model and no message".into())),
            _ => Err(load_error(text)),
        }
    }

    /// A deep copy with its own memory (a parameter scaled in one does not touch the other).
    pub fn try_clone(&self) -> Result<Model> {
        ensure_handlers()?;
        let mut raw: *mut sys::mjModel = std::ptr::null_mut();
        // SAFETY: the model is valid and only read; raw is a valid out pointer; the guard
        // catches an allocation error.
        let rc = unsafe { sys::mjshim_copy_model(self.ptr.as_ptr(), &mut raw) };
        match NonNull::new(raw) {
            Some(ptr) if rc == 0 => Ok(Model { ptr, ctrl_ranges: self.ctrl_ranges.clone() }),
            _ => Err(Error::Mujoco(last_error())),
        }
    }

    /// The compiled model as MuJoCo's binary format (MJB, what `mj_saveModel` writes):
    /// every number and name it holds and no address, so two processes that compiled
    /// the same files get the same bytes (on the same MuJoCo release).
    pub fn to_mjb(&self) -> Result<Vec<u8>> {
        ensure_handlers()?;
        // SAFETY: the model is valid and only read.
        let size = unsafe { sys::mjshim_size_model(self.ptr.as_ptr()) };
        let mut bytes = vec![0u8; count(size)];
        // SAFETY: the model is valid and only read; bytes is writable for `size` bytes,
        // what mj_sizeModel says mj_saveModel writes; the guard catches a MuJoCo error.
        let rc = unsafe { sys::mjshim_save_model(self.ptr.as_ptr(), bytes.as_mut_ptr().cast(), size) };
        if rc != 0 {
            return Err(Error::Mujoco(last_error()));
        }
        Ok(bytes)
    }

    pub(super) fn raw(&self) -> &sys::mjModel {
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
    /// The model's spatial extent, m: MuJoCo's `stat.extent`, the size of its bodies'
    /// bounding box that MuJoCo's own viewer frames its camera by.
    pub fn extent(&self) -> f64 {
        self.raw().stat.extent
    }

    pub(super) fn name_to_id(&self, kind: sys::mjtObj, name: &str) -> Option<usize> {
        let c_name = CString::new(name).ok()?;
        // SAFETY: the model is valid and c_name NUL-terminated; mj_name2id only reads.
        let id = unsafe { sys::mj_name2id(self.ptr.as_ptr(), kind as i32, c_name.as_ptr()) };
        usize::try_from(id).ok()
    }

    pub(super) fn id_to_name(&self, kind: sys::mjtObj, id: usize) -> Option<String> {
        let id = i32::try_from(id).ok()?;
        // SAFETY: the model is valid; mj_id2name returns null for a bad id or an unnamed
        // object, else a NUL-terminated name inside the model, copied here at once.
        let name = unsafe { sys::mj_id2name(self.ptr.as_ptr(), kind as i32, id) };
        // SAFETY: non-null names point at NUL-terminated text that lives with the model.
        (!name.is_null()).then(|| unsafe { CStr::from_ptr(name) }.to_string_lossy().into_owned())
    }

    /// Index of the named joint's first coordinate in `qpos`.
    pub fn joint_qpos_index(&self, name: &str) -> Result<usize> {
        let id = self.name_to_id(sys::mjOBJ_JOINT, name).ok_or_else(|| Error::MissingJoint(name.into()))?;
        Ok(self.int_slice(self.raw().jnt_qposadr, self.raw().njnt)[id] as usize)
    }

    /// Index of the named joint's first degree of freedom in `qvel`.
    pub fn joint_dof_index(&self, name: &str) -> Result<usize> {
        let id = self.name_to_id(sys::mjOBJ_JOINT, name).ok_or_else(|| Error::MissingJoint(name.into()))?;
        Ok(self.int_slice(self.raw().jnt_dofadr, self.raw().njnt)[id] as usize)
    }

    /// Index of the named actuator in `ctrl`.
    pub fn actuator_index(&self, name: &str) -> Result<usize> {
        self.name_to_id(sys::mjOBJ_ACTUATOR, name).ok_or_else(|| Error::MissingActuator(name.into()))
    }

    /// Index of the named body.
    pub fn body_index(&self, name: &str) -> Result<usize> {
        self.name_to_id(sys::mjOBJ_BODY, name).ok_or_else(|| Error::MissingBody(name.into()))
    }

    /// Index of the named site, if the model has one.
    pub fn site_index(&self, name: &str) -> Option<usize> {
        self.name_to_id(sys::mjOBJ_SITE, name)
    }

    /// Each actuator's control range `(low, high)`; unlimited actuators get `(-inf, inf)`.
    pub fn ctrl_ranges(&self) -> &[(f64, f64)] {
        &self.ctrl_ranges
    }

    fn read_ctrl_ranges(&self) -> Vec<(f64, f64)> {
        let nu = self.raw().nu;
        let limited = self.flag_slice(self.raw().actuator_ctrllimited, nu);
        let range = self.num_slice(self.raw().actuator_ctrlrange, 2 * nu);
        (0..count(nu))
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

    // MuJoCo's sizes are `int` up to 3.x and `mjtSize` (int64) from 4.0: the helpers take either.
    pub(super) fn int_slice(&self, ptr: *const i32, len: impl Into<i64>) -> &[i32] {
        // SAFETY: ptr is one of the model's arrays, allocated with `len` elements by the
        // compiler, and lives as long as the model.
        unsafe { slice_or_empty(ptr, count(len)) }
    }
    /// A flag array (`mjtByte` up to 3.x, `mjtBool` in 4.x: one byte, 0 or 1, either way).
    fn flag_slice<T>(&self, ptr: *const T, len: impl Into<i64>) -> &[u8] {
        const { assert!(std::mem::size_of::<T>() == 1) };
        // SAFETY: as in int_slice; T is one byte holding 0 or 1, read here as a u8.
        unsafe { slice_or_empty(ptr.cast::<u8>(), count(len)) }
    }
    pub(super) fn num_slice(&self, ptr: *const f64, len: impl Into<i64>) -> &[f64] {
        // SAFETY: as in int_slice.
        unsafe { slice_or_empty(ptr, count(len)) }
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
