//! The planner behind MuJoCo MPC's gRPC agent protocol: a server that MJPC's own clients
//! (its Python `mujoco_mpc.agent.Agent`, the robot bridges built on it) drive unchanged.
//! The wire format is MJPC's `agent.proto`, message for message (`proto/agent.proto`);
//! the binary `mpc-agent-server` takes MJPC's `--mjpc_port` and `--mjpc_workers`, and
//! `mpc agent-server` is the same server.
//!
//! The same server serves MJPC's state estimator, `StateEstimation` (`proto/filter.proto`,
//! `filter_service.rs`): a robot sends its controls and sensor readings and gets a state.
//!
//! One agent per server, as MJPC's: `Init` makes it, every other call is
//! `FAILED_PRECONDITION` before that. What each call does:
//!
//! - `Init`: `task_id` is a task name (`mpc tasks`) or a task file's path; the world's
//!   model is the task's own, or the request's `xml`, or its `mjb` (from this server's
//!   MuJoCo release). An unknown task is `NOT_FOUND`; a model that does not load,
//!   `INVALID_ARGUMENT`. The planner takes the task's defaults.
//! - `SetState` / `GetState`: the agent's copy of the world; an empty part of a state
//!   leaves that part as it was, a part of the wrong size is `INVALID_ARGUMENT`.
//! - `PlannerStep`: plans once from the state set (warm-started from the last plan).
//! - `GetAction`: the last plan's action at `time` (the last state's time when unset),
//!   averaged over `averaging_duration` when that is above zero. A sampling plan is
//!   open loop, so `nominal_action` changes nothing.
//! - `Step`: one physics step of the agent's world under the plan (or the one before
//!   it, `use_previous_policy`); `Reset`: back to the task's start, with no plan.
//! - Cost terms, by a task file's `[[cost]]` names: `GetResiduals`,
//!   `GetCostValuesAndWeights` (the unweighted norm and the weight), `SetCostWeights`.
//!   A built-in task writes its cost in Rust as one number: it has no named terms.
//! - Task parameters: a task file's cost terms whose target is one number, by the
//!   term's name (`Get`/`SetTaskParameters`).
//! - Modes: every task has one, `default`.
//! - `GetBestTrajectory`: the last plan rolled from its start state through the
//!   world's model (states `qpos, qvel, act`).
//! - `SetAnything`: a state, parameters, weights, mode and mocap poses by body name,
//!   every part checked before any is set; a mocap body that shows a task file's goal
//!   moves the goal.
//!
//! ```no_run
//! // the server, in-process, on a free port of loopback
//! let options = mpc_agent::AgentOptions { workers: 2, seed: 0 };
//! mpc_agent::run(0, options, mpc_agent::Stop::CtrlC).unwrap();
//! ```
#![warn(missing_docs, missing_debug_implementations)]

mod blocking;
pub mod error;
pub mod filter_service;
pub mod model_source;
pub mod server;
pub mod service;
pub mod session;
pub mod state;

/// The messages and the services generated from `proto/agent.proto` (here) and
/// `proto/filter.proto` (in `filter`).
#[allow(missing_docs, missing_debug_implementations, clippy::all)]
pub mod proto {
    tonic::include_proto!("agent");

    /// The state estimator's messages and service (`proto/filter.proto`).
    pub mod filter {
        tonic::include_proto!("filter");
    }
}

pub use error::AgentError;
pub use filter_service::FilterService;
pub use server::{bind, run, serve, Stop};
pub use service::{AgentOptions, AgentService};
pub use session::Session;

/// The planner's threads when none are asked for: the machine's cores.
pub fn default_workers() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
