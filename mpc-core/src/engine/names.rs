//! What a model names: every body, joint, site, sensor, actuator and keyframe, listed
//! for error messages and resolved to where its numbers live. A task written against
//! names (a task file) reads the model only through here and [`super::readouts`].

use mujoco_sys as sys;

use super::ffi::count;
use super::model::Model;
use crate::error::{Error, Result};

/// The kinds of named things a task can refer to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NameKind {
    /// A body (`<body name=...>`).
    Body,
    /// A joint.
    Joint,
    /// A site.
    Site,
    /// A sensor.
    Sensor,
    /// An actuator.
    Actuator,
    /// A keyframe (`<key name=...>`).
    Keyframe,
}

impl NameKind {
    fn object(self) -> sys::mjtObj {
        match self {
            NameKind::Body => sys::mjOBJ_BODY,
            NameKind::Joint => sys::mjOBJ_JOINT,
            NameKind::Site => sys::mjOBJ_SITE,
            NameKind::Sensor => sys::mjOBJ_SENSOR,
            NameKind::Actuator => sys::mjOBJ_ACTUATOR,
            NameKind::Keyframe => sys::mjOBJ_KEY,
        }
    }

    /// The word for one of them, as an error message says it.
    pub fn word(self) -> &'static str {
        match self {
            NameKind::Body => "body",
            NameKind::Joint => "joint",
            NameKind::Site => "site",
            NameKind::Sensor => "sensor",
            NameKind::Actuator => "actuator",
            NameKind::Keyframe => "keyframe",
        }
    }
}

/// Where a joint's numbers live: its coordinates in `qpos` and its degrees of freedom in `qvel`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JointSlots {
    /// First index in `qpos`.
    pub qpos: usize,
    /// Coordinates in `qpos`: 7 free, 4 ball, 1 slide or hinge.
    pub qpos_len: usize,
    /// First index in `qvel`.
    pub dof: usize,
    /// Degrees of freedom: 6 free, 3 ball, 1 slide or hinge.
    pub dof_len: usize,
}

/// A keyframe's state, as the model stores it.
#[derive(Debug, Clone, PartialEq)]
pub struct Keyframe {
    /// Simulation time, s.
    pub time: f64,
    /// Positions, length nq.
    pub qpos: Vec<f64>,
    /// Velocities, length nv.
    pub qvel: Vec<f64>,
    /// Controls, length nu.
    pub ctrl: Vec<f64>,
}

impl Model {
    fn count_of(&self, kind: NameKind) -> usize {
        let raw = self.raw();
        count(match kind {
            NameKind::Body => raw.nbody,
            NameKind::Joint => raw.njnt,
            NameKind::Site => raw.nsite,
            NameKind::Sensor => raw.nsensor,
            NameKind::Actuator => raw.nu,
            NameKind::Keyframe => raw.nkey,
        })
    }

    /// The names of every `kind` the model has, in index order (unnamed ones left out).
    pub fn names(&self, kind: NameKind) -> Vec<String> {
        (0..self.count_of(kind)).filter_map(|i| self.id_to_name(kind.object(), i)).collect()
    }

    /// The index of the `kind` named `name`; a missing one is an error that lists the
    /// names the model does have.
    pub fn find(&self, kind: NameKind, name: &str) -> Result<usize> {
        self.name_to_id(kind.object(), name).ok_or_else(|| {
            let names = self.names(kind);
            let have = if names.is_empty() { "none".to_string() } else { names.join(", ") };
            Error::UnknownName { kind: kind.word(), name: name.into(), have }
        })
    }

    /// Where the joint `name` keeps its coordinates and degrees of freedom.
    pub fn joint_slots(&self, name: &str) -> Result<JointSlots> {
        let id = self.find(NameKind::Joint, name)?;
        let raw = self.raw();
        let kind = self.int_slice(raw.jnt_type, raw.njnt)[id];
        let (qpos_len, dof_len) = match i64::from(kind) {
            k if k == sys::mjJNT_FREE as i64 => (7, 6),
            k if k == sys::mjJNT_BALL as i64 => (4, 3),
            _ => (1, 1),
        };
        let qpos = self.int_slice(raw.jnt_qposadr, raw.njnt)[id] as usize;
        let dof = self.int_slice(raw.jnt_dofadr, raw.njnt)[id] as usize;
        Ok(JointSlots { qpos, qpos_len, dof, dof_len })
    }

    /// The keyframe `name`'s state.
    // `nkey` is an `int` in MuJoCo 2.x and 3.x and an `mjtSize` (i64) from 4.0: the
    // conversion is needed on the first two and a no-op on the last.
    #[allow(clippy::useless_conversion)]
    pub fn keyframe(&self, name: &str) -> Result<Keyframe> {
        let id = self.find(NameKind::Keyframe, name)?;
        let raw = self.raw();
        let (nq, nv, nu) = (self.nq(), self.nv(), self.nu());
        let nkey = raw.nkey;
        let time = self.num_slice(raw.key_time, nkey)[id];
        let qpos = self.num_slice(raw.key_qpos, i64::from(nkey) * nq as i64)[id * nq..(id + 1) * nq].to_vec();
        let qvel = self.num_slice(raw.key_qvel, i64::from(nkey) * nv as i64)[id * nv..(id + 1) * nv].to_vec();
        let ctrl = self.num_slice(raw.key_ctrl, i64::from(nkey) * nu as i64)[id * nu..(id + 1) * nu].to_vec();
        Ok(Keyframe { time, qpos, qvel, ctrl })
    }

    /// Each body's mass, kg, in index order (the world's 0 first).
    pub fn body_masses(&self) -> &[f64] {
        self.num_slice(self.raw().body_mass, self.raw().nbody)
    }

    /// Each body's parent, in index order (the world is its own parent).
    pub fn body_parents(&self) -> Vec<usize> {
        self.int_slice(self.raw().body_parentid, self.raw().nbody).iter().map(|&p| p as usize).collect()
    }
}
