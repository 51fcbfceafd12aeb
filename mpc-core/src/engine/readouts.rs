//! What a cost reads besides `qpos` and `qvel`: bodies' and sites' poses, sensors by
//! name, mocap bodies (read and write), and the contact count. Names resolve once, on
//! the [`Model`], to ids with a typed error for a bad name; reading through an id is
//! then a plain array lookup, cheap enough for every step of every rollout.
//!
//! Poses and sensors are what MuJoCo computed at the start of the last `mj_step` (or the
//! last [`Data::forward`]): one physics step behind the state `qpos` holds after a step.

use std::ops::Deref;

use mujoco_sys as sys;

use super::data::Data;
use super::ffi::{slice_mut_or_empty, slice_or_empty};
use super::model::Model;
use crate::error::{Error, Result};

/// A sensor's place in `sensordata`, found by name with [`Model::sensor`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sensor {
    /// First index in `sensordata`.
    pub adr: usize,
    /// Number of values it writes.
    pub dim: usize,
}

/// One sensor as [`Model::sensors`] lists it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorInfo {
    /// Where it writes.
    pub sensor: Sensor,
    /// The state coordinate it reads, for a `jointpos` or `jointvel` sensor.
    pub reads: StateCoordinate,
    /// Its `noise`: the standard deviation of a reading.
    pub noise: f64,
}

/// A coordinate of the state that a sensor reads directly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateCoordinate {
    /// `qpos[i]` (a hinge's or slide's `jointpos`).
    Qpos(usize),
    /// `qvel[i]` (a hinge's or slide's `jointvel`).
    Qvel(usize),
    /// No single coordinate.
    None,
}

/// A mocap body's index among the model's mocap bodies, found with [`Model::mocap`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mocap(pub usize);

impl Model {
    /// Number of bodies, the world (body 0) included.
    pub fn nbody(&self) -> usize {
        self.raw().nbody as usize
    }
    /// Number of sites.
    pub fn nsite(&self) -> usize {
        self.raw().nsite as usize
    }
    /// Number of mocap bodies.
    pub fn nmocap(&self) -> usize {
        self.raw().nmocap as usize
    }

    /// Numbers in `userdata` (the model's `nuserdata`: free for a user's own state).
    pub fn nuserdata(&self) -> usize {
        self.raw().nuserdata as usize
    }

    /// Index of the named site; a missing one is an error that names it.
    pub fn site_id(&self, name: &str) -> Result<usize> {
        self.site_index(name).ok_or_else(|| Error::MissingSite(name.into()))
    }

    /// Where the named sensor writes in `sensordata`.
    pub fn sensor(&self, name: &str) -> Result<Sensor> {
        let id = self.name_to_id(sys::mjOBJ_SENSOR, name).ok_or_else(|| Error::MissingSensor(name.into()))?;
        let n = self.raw().nsensor;
        let adr = self.int_slice(self.raw().sensor_adr, n)[id] as usize;
        let dim = self.int_slice(self.raw().sensor_dim, n)[id] as usize;
        Ok(Sensor { adr, dim })
    }

    /// Numbers in `sensordata`: every sensor's values, one sensor after another.
    pub fn nsensordata(&self) -> usize {
        self.raw().nsensordata as usize
    }

    /// Every sensor, in `sensordata` order: where it writes, what it reads where that
    /// is a coordinate of the state, and its `noise` (the MJCF attribute: the standard
    /// deviation of its readings, which MuJoCo itself never adds).
    pub fn sensors(&self) -> Vec<SensorInfo> {
        let raw = self.raw();
        let n = raw.nsensor;
        let (types, objects) = (self.int_slice(raw.sensor_type, n), self.int_slice(raw.sensor_objid, n));
        let (adrs, dims) = (self.int_slice(raw.sensor_adr, n), self.int_slice(raw.sensor_dim, n));
        let noise = self.num_slice(raw.sensor_noise, n);
        let (qpos, dof) = (self.int_slice(raw.jnt_qposadr, raw.njnt), self.int_slice(raw.jnt_dofadr, raw.njnt));
        (0..n as usize)
            .map(|i| {
                let joint = objects[i] as usize;
                // as i64: the enum's integer type is not the same in every release's bindings
                let reads = match i64::from(types[i]) {
                    t if t == sys::mjSENS_JOINTPOS as i64 => StateCoordinate::Qpos(qpos[joint] as usize),
                    t if t == sys::mjSENS_JOINTVEL as i64 => StateCoordinate::Qvel(dof[joint] as usize),
                    _ => StateCoordinate::None,
                };
                SensorInfo { sensor: Sensor { adr: adrs[i] as usize, dim: dims[i] as usize }, reads, noise: noise[i] }
            })
            .collect()
    }

    /// The named body as a mocap body; a body that is not `mocap="true"` is an error.
    pub fn mocap(&self, body: &str) -> Result<Mocap> {
        let id = self.body_index(body)?;
        let mocap_id = self.int_slice(self.raw().body_mocapid, self.raw().nbody)[id];
        usize::try_from(mocap_id).map(Mocap).map_err(|_| Error::NotMocap(body.into()))
    }
}

/// Row `i` of an array of `N`-value rows, e.g. one body's position out of `xpos`.
///
/// # Panics
/// If there is no row `i`, naming `what` it is.
fn row<const N: usize>(all: &[f64], i: usize, what: &str) -> [f64; N] {
    match all.get(N * i..N * i + N) {
        Some(r) => std::array::from_fn(|k| r[k]),
        None => panic!("{what} {i} out of range ({} of them)", all.len() / N),
    }
}

impl<M: Deref<Target = Model>> Data<M> {
    /// World position of body `i` (an index from [`Model::body_index`]).
    ///
    /// # Panics
    /// If `i` is not a body of the model.
    pub fn body_xpos(&self, i: usize) -> [f64; 3] {
        let n = self.model().nbody();
        // SAFETY: xpos holds 3 x nbody numbers, allocated with the data.
        row(unsafe { slice_or_empty(self.raw().xpos, 3 * n) }, i, "body")
    }

    /// World orientation of body `i` as a unit quaternion (w, x, y, z).
    ///
    /// # Panics
    /// If `i` is not a body of the model.
    pub fn body_xquat(&self, i: usize) -> [f64; 4] {
        let n = self.model().nbody();
        // SAFETY: xquat holds 4 x nbody numbers, allocated with the data.
        row(unsafe { slice_or_empty(self.raw().xquat, 4 * n) }, i, "body")
    }

    /// World orientation of site `i` as a row-major 3 x 3 rotation matrix.
    ///
    /// # Panics
    /// If `i` is not a site of the model.
    pub fn site_xmat(&self, i: usize) -> [f64; 9] {
        let n = self.model().nsite();
        // SAFETY: site_xmat holds 9 x nsite numbers, allocated with the data.
        row(unsafe { slice_or_empty(self.raw().site_xmat, 9 * n) }, i, "site")
    }

    /// The values `sensor` wrote (length `sensor.dim`).
    ///
    /// # Panics
    /// If `sensor` is not of this data's model.
    pub fn sensor_data(&self, sensor: Sensor) -> &[f64] {
        let n = self.model().raw().nsensordata as usize;
        // SAFETY: sensordata holds nsensordata numbers, allocated with the data; the
        // shared borrow of self forbids a concurrent write.
        let all = unsafe { slice_or_empty(self.raw().sensordata, n) };
        &all[sensor.adr..sensor.adr + sensor.dim]
    }

    /// Every sensor's values as of the last `forward` (or the start of the last step),
    /// length `nsensordata`.
    pub fn sensordata(&self) -> &[f64] {
        let n = self.model().nsensordata();
        // SAFETY: sensordata holds nsensordata numbers, allocated with the data; the
        // shared borrow of self forbids a concurrent write.
        unsafe { slice_or_empty(self.raw().sensordata, n) }
    }

    /// The user's own numbers, length `nuserdata`.
    pub fn userdata(&self) -> &[f64] {
        let n = self.model().nuserdata();
        // SAFETY: userdata holds nuserdata numbers, allocated with the data; the shared
        // borrow of self forbids a concurrent write.
        unsafe { slice_or_empty(self.raw().userdata, n) }
    }

    /// The user's own numbers to write, length `nuserdata`.
    pub fn userdata_mut(&mut self) -> &mut [f64] {
        let n = self.model().nuserdata();
        // SAFETY: as in userdata; the exclusive borrow of self makes this the only access.
        unsafe { slice_mut_or_empty(self.raw().userdata, n) }
    }

    /// A mocap body's position.
    ///
    /// # Panics
    /// If `mocap` is not of this data's model.
    pub fn mocap_pos(&self, mocap: Mocap) -> [f64; 3] {
        let n = self.model().nmocap();
        // SAFETY: mocap_pos holds 3 x nmocap numbers, allocated with the data.
        row(unsafe { slice_or_empty(self.raw().mocap_pos, 3 * n) }, mocap.0, "mocap body")
    }

    /// Moves a mocap body (it takes effect at the next step or forward).
    ///
    /// # Panics
    /// If `mocap` is not of this data's model.
    pub fn set_mocap_pos(&mut self, mocap: Mocap, pos: [f64; 3]) {
        let n = self.model().nmocap();
        // SAFETY: as in mocap_pos; the exclusive borrow of self makes this the only access.
        let all = unsafe { slice_mut_or_empty(self.raw().mocap_pos, 3 * n) };
        all[3 * mocap.0..3 * mocap.0 + 3].copy_from_slice(&pos);
    }

    /// A mocap body's orientation, a unit quaternion (w, x, y, z).
    ///
    /// # Panics
    /// If `mocap` is not of this data's model.
    pub fn mocap_quat(&self, mocap: Mocap) -> [f64; 4] {
        let n = self.model().nmocap();
        // SAFETY: mocap_quat holds 4 x nmocap numbers, allocated with the data.
        row(unsafe { slice_or_empty(self.raw().mocap_quat, 4 * n) }, mocap.0, "mocap body")
    }

    /// Turns a mocap body (it takes effect at the next step or forward).
    ///
    /// # Panics
    /// If `mocap` is not of this data's model.
    pub fn set_mocap_quat(&mut self, mocap: Mocap, quat: [f64; 4]) {
        let n = self.model().nmocap();
        // SAFETY: as in set_mocap_pos.
        let all = unsafe { slice_mut_or_empty(self.raw().mocap_quat, 4 * n) };
        all[4 * mocap.0..4 * mocap.0 + 4].copy_from_slice(&quat);
    }

    /// World orientation of body `i` as a row-major 3 x 3 rotation matrix: its columns
    /// are the body's x, y and z axes in the world.
    ///
    /// # Panics
    /// If `i` is not a body of the model.
    pub fn body_xmat(&self, i: usize) -> [f64; 9] {
        let n = self.model().nbody();
        // SAFETY: xmat holds 9 x nbody numbers, allocated with the data.
        row(unsafe { slice_or_empty(self.raw().xmat, 9 * n) }, i, "body")
    }

    /// The centre of mass of the subtree rooted at body `i`, in the world.
    ///
    /// # Panics
    /// If `i` is not a body of the model.
    pub fn subtree_com(&self, i: usize) -> [f64; 3] {
        let n = self.model().nbody();
        // SAFETY: subtree_com holds 3 x nbody numbers, allocated with the data.
        row(unsafe { slice_or_empty(self.raw().subtree_com, 3 * n) }, i, "body")
    }

    /// Body `i`'s velocity at its centre of mass in world axes, `[angular; linear]`
    /// (MuJoCo's `mj_objectVelocity` of its inertial frame).
    ///
    /// # Panics
    /// If `i` is not a body of the model.
    pub fn body_velocity(&self, i: usize) -> [f64; 6] {
        assert!(i < self.model().nbody(), "body {i} out of range ({} of them)", self.model().nbody());
        let mut out = [0.0; 6];
        // SAFETY: model and data are valid and belong together; i is a body index
        // (checked above); mj_objectVelocity only reads them and writes 6 numbers to out.
        unsafe {
            sys::mj_objectVelocity(
                self.model().ptr.as_ptr(),
                self.raw(),
                sys::mjOBJ_BODY as i32,
                i as i32,
                out.as_mut_ptr(),
                0,
            )
        };
        out
    }

    /// Sets the force and torque applied to body `i` in world axes (`xfrc_applied`,
    /// `[force; torque]`), held until changed.
    ///
    /// # Panics
    /// If `i` is not a body of the model.
    pub fn set_body_force(&mut self, i: usize, wrench: [f64; 6]) {
        let n = self.model().nbody();
        // SAFETY: xfrc_applied holds 6 x nbody numbers; the exclusive borrow of self makes
        // this the only access.
        let all = unsafe { slice_mut_or_empty(self.raw().xfrc_applied, 6 * n) };
        assert!(i < n, "body {i} out of range ({n} of them)");
        all[6 * i..6 * i + 6].copy_from_slice(&wrench);
    }

    /// Potential and kinetic energy, J, as of the last step or forward; MuJoCo computes
    /// them only for a model with `<flag energy="enable"/>` (zeros otherwise).
    pub fn energy(&self) -> [f64; 2] {
        self.raw().energy
    }

    /// Number of active contacts, as of the last step or forward.
    pub fn ncon(&self) -> usize {
        self.raw().ncon.max(0) as usize
    }
}
