//! The loop: the receding-horizon control around the planner, and what it is run as.
//!
//! - `controller.rs`: [`Controller`], the handle for your own loop (state in, action out).
//! - `episode.rs`: a whole episode ([`run_mpc`]) and the no-plan baseline ([`run_random`]).
//! - `latency.rs`: planning that takes time, reproducibly (a plan used L steps late).
//! - `realtime.rs`: the world against the wall clock, the planner on its own thread.
//! - `identify.rs`: learning the model from the loop's own transitions while acting.

pub mod controller;
pub mod episode;
pub mod identify;
pub mod latency;
pub mod realtime;

pub use controller::Controller;
pub use episode::{advance_world, run_mpc, run_mpc_with, run_random, Episode};
