//! Safe handles over MuJoCo: the only module of `mpc-core` with `unsafe`.
//!
//! [`Model`] owns an `mjModel*`; [`Data`] owns an `mjData*` and holds its model (a
//! `&Model`, an `Arc<Model>`, anything that derefs to one), so data can never outlive
//! the model it was made from. Every MuJoCo call that can raise an error goes through
//! the C shim's guard, so an error is an [`Err`] with MuJoCo's message, never a blocked
//! stdin, a `MUJOCO_LOG.TXT` or an exit.
//!
//! The files: [`model`] (the compiled MJCF), [`data`] (a simulation state that holds its
//! model), [`derivatives`] (MuJoCo's finite-differenced transition of a step),
//! [`engine_time`] (how long a data spent inside MuJoCo, when asked), [`names`]
//! (what the model names, listed and resolved), [`options`] (the timestep and contact
//! options a planner's copy may change), [`readouts`] (poses, velocities, sensors and
//! mocap bodies), [`geoms`] (shapes for drawing), [`meshes`] (the vertices and triangles
//! of mesh geoms), [`tangent`] (moving and comparing positions on a free joint's
//! manifold), and `ffi` (the error handlers and raw slices every other file goes
//! through).

pub mod data;
pub mod derivatives;
pub mod engine_time;
mod ffi;
pub mod geoms;
pub mod meshes;
pub mod model;
pub mod names;
pub mod options;
pub mod readouts;
pub mod tangent;

pub use data::{Data, Stages, State};
pub use engine_time::EngineTime;
pub use ffi::{built_version, loaded_version};
pub use geoms::{Geom, GeomShape};
pub use meshes::Mesh;
pub use model::{Model, Parameter};
pub use names::{JointSlots, Keyframe, NameKind};
pub use options::Cone;
pub use readouts::{Mocap, Sensor, SensorInfo, StateCoordinate};
