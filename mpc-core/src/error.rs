//! The one error type of the library.

use std::path::PathBuf;

/// Everything that can go wrong in `mpc-core`, as one typed enum.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// MuJoCo could not load the model; `message` is MuJoCo's own text.
    #[error("cannot load model {}: {message}", path.display())]
    Load {
        /// The file that was asked for.
        path: PathBuf,
        /// What went wrong, in MuJoCo's words where it said something.
        message: String,
    },
    /// The MuJoCo library loaded at run time is not the release the bindings were built
    /// against (struct layouts differ between releases, so nothing else is tried).
    #[error(
        "the MuJoCo library loaded at run time is {loaded}, but mpc-core was built against {built}: \
         rebuild against it, or load {built} (check LD_LIBRARY_PATH)"
    )]
    MujocoVersion {
        /// The release of the headers the bindings came from.
        built: String,
        /// The release `mj_versionString()` reports.
        loaded: String,
    },
    /// MuJoCo raised an error while running (its message). The data was reset.
    #[error("MuJoCo error: {0}")]
    Mujoco(String),
    /// The model has no joint with this name.
    #[error("the model has no joint named `{0}`")]
    MissingJoint(String),
    /// The model has no body with this name.
    #[error("the model has no body named `{0}`")]
    MissingBody(String),
    /// The model has no site with this name.
    #[error("the model has no site named `{0}`")]
    MissingSite(String),
    /// The model has no sensor with this name.
    #[error("the model has no sensor named `{0}`")]
    MissingSensor(String),
    /// The body exists but is not a mocap body (`mocap="true"`), so it cannot be moved.
    #[error("the body `{0}` is not a mocap body")]
    NotMocap(String),
    /// The model has no actuator with this name.
    #[error("the model has no actuator named `{0}`")]
    MissingActuator(String),
    /// The model has no body, joint, site, sensor, actuator or keyframe of this name;
    /// `have` lists the names of that kind it does have.
    #[error("the model has no {kind} named `{name}` (its {kind} names: {have})")]
    UnknownName {
        /// What kind of thing was asked for ("body", "joint", ...).
        kind: &'static str,
        /// The name asked for.
        name: String,
        /// The names of that kind the model has, comma-separated.
        have: String,
    },
    /// A file could not be read at all (a task file): which, and why; `source.kind()`
    /// says whether it is missing.
    #[error("{}:0: (file): cannot read it: {source}", file.display())]
    Unreadable {
        /// The file.
        file: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A task file is wrong: where, and what.
    #[error("{}:{line}: {key}: {message}", file.display())]
    TaskFile {
        /// The task file.
        file: PathBuf,
        /// The 1-based line of the offending key or value.
        line: usize,
        /// The key, as a dotted path (`cost[2].residual.body`).
        key: String,
        /// What is wrong with it.
        message: String,
    },
    /// The model has no actuator at all: there is nothing to plan.
    #[error("the model has no actuator: there is nothing to plan")]
    NoActuator,
    /// A user's task failed in its own terms (for [`crate::Task`] implementations).
    #[error("task error: {0}")]
    Task(String),
    /// A planner or episode setting is out of range.
    #[error("invalid configuration: {0}")]
    InvalidConfig(String),
    /// A state or plan does not fit the model it is used with.
    #[error("shape mismatch: {0}")]
    Shape(String),
    /// The state cannot be estimated as asked: no sensors, or too few, or a filter
    /// that lost its way.
    #[error("state estimation: {0}")]
    Estimation(String),
    /// Every rollout of one planning iteration diverged (NaN/inf): no plan to refine toward.
    #[error("every rollout of a planning iteration diverged (NaN or inf in the simulation)")]
    AllRolloutsDiverged,
    /// The world itself diverged during the realised episode.
    #[error("the world diverged at control step {step}: {message}")]
    WorldDiverged {
        /// The 0-based control step at which it happened.
        step: usize,
        /// What was found.
        message: String,
    },
}

/// `Result` with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
