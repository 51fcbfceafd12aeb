//! Sampling-based model-predictive control (CEM and MPPI) that plans through real
//! MuJoCo: chapter 3.9 of the zero2robot course, "Plan Through Your Engine", in Rust.
//!
//! At every control step, from the state the world is actually in: sample N action
//! sequences over a horizon H, roll each through a model of the world, score them with a
//! cost you write down, refine the sampling distribution a couple of times, execute the
//! first action and re-plan from where you land.
//!
//! - [`mujoco`]: safe handles, [`Model`] and [`Data`] (the only `unsafe` of this crate);
//! - [`planner`]: [`plan`], where CEM and MPPI differ in one visible place;
//! - [`sim`]: [`Sim`], the model the planner rolls through, one data per thread;
//! - [`episode`]: the receding-horizon loop [`run_mpc`] and the baseline [`run_random`];
//! - [`cartpole`]: the chapter's task and cost.
//!
//! ```no_run
//! use mpc_core::{run_mpc, Cartpole, Data, Model, PlannerConfig, Sim, Task};
//! let model = Model::from_xml("assets/cartpole.xml")?;
//! let task = Cartpole::new(&model)?;
//! let mut env = Data::new(&model)?; // the real world: read its state, apply one action per tick
//! let mut sim = Sim::new(&model, 2)?; // the model the planner rolls through, on 2 threads
//! let episode = run_mpc(&mut env, &mut sim, &task, &PlannerConfig::default(), 120, 0, &mut ())?;
//! println!("{:?}", episode.metrics(task.success_threshold()));
//! # Ok::<(), mpc_core::Error>(())
//! ```
#![warn(missing_debug_implementations)]

pub mod cartpole;
pub mod colored;
pub mod config;
pub mod controller;
pub mod episode;
pub mod error;
pub mod mujoco;
pub mod noise;
pub mod observer;
pub mod planner;
pub mod preset;
pub mod sim;
pub mod spline;
pub mod task;
pub mod warm;

pub use cartpole::Cartpole;
pub use config::{Method, PlannerConfig};
pub use controller::Controller;
pub use episode::{run_mpc, run_mpc_with, run_random, Episode, Metrics, StepRecord};
pub use error::{Error, Result};
pub use mujoco::{Data, Model, State};
pub use noise::{ColoredNoise, NoiseKind, NoiseSource, RecordedNoise, Recorder, SeededNoise};
pub use observer::{Iteration, Observer};
pub use planner::{cem_update, elite_indices, mppi_update, mppi_weights, plan, ps_update, Plan};
pub use preset::Preset;
pub use sim::{rollout_cost, Sim};
pub use spline::{Interp, Spline};
pub use task::{step_model, Task};
pub use warm::WarmStart;
