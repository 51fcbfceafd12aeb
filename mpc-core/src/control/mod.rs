//! The loop: the receding-horizon control around the planner, and what it is run as.
//!
//! - `controller.rs`: [`Controller`], the handle for your own loop (state in, action out).
//! - `episode.rs`: the one loop every episode is, each runner only a schedule of where
//!   a step's action comes from, with the record it keeps of the world; a whole episode
//!   ([`run_mpc`]) and the no-plan baseline ([`run_random`]) are its first two.
//! - `latency.rs`: planning that takes time, reproducibly (a plan used L steps late).
//! - `realtime.rs`: the world against the wall clock, the planner on its own thread.
//! - `timed_plan.rs`: a finished plan and the tick its first action is for, which both
//!   of those serve from.
//! - `identify.rs`: learning the model from the loop's own transitions while acting.
//! - `estimator.rs`: a state from the model's sensors ([`Estimator`], an extended Kalman filter).
//! - `sensing.rs`: an episode planned from the world's noisy sensors, not its state.

pub mod controller;
pub mod episode;
pub mod estimator;
pub mod identify;
pub mod latency;
pub mod realtime;
pub mod sensing;
mod timed_plan;

pub use controller::Controller;
pub use episode::{advance_world, run_mpc, run_mpc_with, run_random, Episode};
pub use estimator::{Estimator, EstimatorConfig};
pub use sensing::{run_mpc_sensing, PlanFrom, Sensing, SensingStats};
