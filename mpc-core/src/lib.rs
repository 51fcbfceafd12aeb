//! Sampling-based model-predictive control that plans through real MuJoCo: chapter 3.9
//! of the zero2robot course, "Plan Through Your Engine", in Rust. No policy is learned;
//! at every control step, from the state the world is actually in:
//!
//! 1. **Sample** N candidate action sequences, each H steps long, around a mean plan
//!    (the noise comes from a [`NoiseSource`], seeded by default).
//! 2. **Roll** each one through the model ([`Sim`], a second copy of the world, one MuJoCo
//!    data per thread) and **score** it with a cost you write down ([`Task::state_cost`]).
//! 3. **Refine** the sampling distribution toward the good plans, a couple of times:
//!    CEM refits a Gaussian to the elites ([`cem_update`]), MPPI takes a softmax-weighted
//!    mean ([`mppi_update`]), predictive sampling keeps the best ([`ps_update`]). That is
//!    the only place they differ: see [`plan`]. Opt-in, a few gradient steps can follow
//!    (iLQR through the same model, [`ilqr`]): what catches a balance sampling cannot aim at.
//! 4. **Execute** only the first action on the world, and re-plan from where it lands
//!    ([`Controller`] in your own loop, or [`run_mpc`] for a whole episode).
//!
//! The pieces: [`mujoco`] (safe [`Model`] and [`Data`] handles, the only `unsafe` of the
//! crate), [`planner`], [`sim`], [`controller`], [`episode`], [`noise`], [`observer`]
//! (see every iteration), [`ilqr`] (the gradient step), [`task`] (the trait a task
//! implements), [`cost`] (a cost as a short table of terms), [`latency`] (planning that
//! takes time: a plan used L steps after its state, reproducibly), [`ensemble`]
//! (planning over what the model does not know), [`identify`] (learning it while
//! acting) and [`tasks`]: the chapter's [`cartpole`] and the others, one file each. To
//! write your own task, start from any file in `tasks/`.
//!
//! ```
//! use mpc_core::{run_mpc, Cartpole, Data, PlannerConfig, Sim, Task, TaskName};
//! let model = TaskName::Cartpole.model()?; // the chapter's MJCF, built in (or Model::from_xml(path))
//! let task = Cartpole::new(&model)?;
//! let mut env = Data::new(&model)?; // the real world: read its state, apply one action per tick
//! let mut sim = Sim::new(&model, 2)?; // the model the planner rolls through, on 2 threads
//! let episode = run_mpc(&mut env, &mut sim, &task, &PlannerConfig::default(), 120, 0, &mut ())?;
//! let metrics = episode.metrics(task.success_threshold());
//! assert_eq!(metrics.upright_frac, 1.0); // swung up and held, with zero learning
//! # Ok::<(), mpc_core::Error>(())
//! ```
#![warn(missing_docs, missing_debug_implementations)]

pub mod colored;
pub mod config;
pub mod controller;
pub mod cost;
pub mod ensemble;
pub mod episode;
pub mod error;
pub mod identify;
pub mod ilqr;
pub mod latency;
pub mod mujoco;
pub mod noise;
pub mod observer;
pub mod planner;
pub mod preset;
pub mod realtime;
pub mod sim;
pub mod spline;
pub mod task;
pub mod tasks;
pub mod warm;

pub use tasks::cartpole;

pub use cartpole::{wrap_angle, Cartpole};
pub use config::{Method, PlannerConfig};
pub use controller::Controller;
pub use ensemble::Risk;
pub use episode::{advance_world, run_mpc, run_mpc_with, run_random, Episode, Metrics, StepRecord};
pub use error::{Error, Result};
pub use identify::{run_mpc_identifying, Identified, Identify};
pub use latency::{run_mpc_with_latency, Latency, LatencyStats};
pub use mujoco::{Data, Geom, GeomShape, Mocap, Model, Parameter, Sensor, State};
pub use noise::{ColoredNoise, NoiseKind, NoiseSource, RecordedNoise, Recorder, SeededNoise};
pub use observer::{Both, Iteration, Observer};
pub use planner::{cem_update, elite_indices, mppi_update, mppi_weights, plan, ps_update, Plan};
pub use preset::Preset;
pub use realtime::{run_mpc_realtime, with_agent, Agent, RealtimeStats};
pub use sim::{rollout_cost, Sim};
pub use spline::{Interp, Spline};
pub use task::{step_model, step_task, Task};
pub use tasks::{Acrobot, BuiltinTask, DoubleCartpole, Particle, TaskName, Walker};
pub use warm::WarmStart;
