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
//!    (iLQR through the same model, [`planner::ilqr`]): what catches a balance sampling cannot aim at.
//! 4. **Execute** only the first action on the world, and re-plan from where it lands
//!    ([`Controller`] in your own loop, or [`run_mpc`] for a whole episode).
//!
//! The crate is built in floors, each a folder, every import pointing down:
//!
//! - [`engine`]: the safe MuJoCo handles, [`Model`] and [`Data`] (the only `unsafe` of
//!   the crate);
//! - [`task`]: what is asked ([`Task`], the record of a step it is judged on, costs as
//!   tables, and the built-in tasks in `task/builtin/`: the chapter's [`Cartpole`] and
//!   the others, one file each; to write your own, start from any of them);
//! - [`planner`]: [`plan`] and what it is made of: its config and presets, the [`Sim`]
//!   it rolls through, noise, splines, warm starts, the gradient step ([`planner::ilqr`]),
//!   ensembles, and the [`Observer`] that sees every iteration;
//! - [`control`]: the loop around it: the [`Controller`], whole episodes, latency
//!   ([`run_mpc_with_latency`]), real time ([`run_mpc_realtime`]) and identification
//!   ([`run_mpc_identifying`]), which learns the model from the loop's transitions, and
//!   a state from the model's sensors ([`Estimator`], planned from in [`run_mpc_sensing`]).
//!
//! [`error`] sits under all four, and [`run`] over them: the run layer both front ends
//! (the CLI and Python) stand on, from a task's name to an episode's report.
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

pub mod control;
pub mod engine;
pub mod error;
mod named;
pub mod planner;
pub mod run;
pub mod task;

pub use task::builtin::cartpole;
pub use task::cost;

pub use cartpole::{wrap_angle, Cartpole};
pub use control::controller::Controller;
pub use control::episode::{advance_world, run_mpc, run_mpc_with, run_random, Episode};
pub use control::estimator::{Estimator, EstimatorConfig};
pub use control::identify::{run_mpc_identifying, Identified, Identify};
pub use control::latency::{run_mpc_with_latency, Latency, LatencyStats};
pub use control::realtime::{run_mpc_realtime, with_agent, Agent, RealtimeStats, Served};
pub use control::sensing::{run_mpc_sensing, PlanFrom, Sensing, SensingStats};
pub use engine::{Cone, Data, EngineTime, Geom, GeomShape, Mesh, Mocap, Model, Parameter, Sensor, State};
pub use error::{Error, Result};
pub use planner::config::{Derivatives, Method, PlannerConfig, StdScale};
pub use planner::ensemble::Risk;
pub use planner::noise::{ColoredNoise, NoiseKind, NoiseSource, RecordedNoise, Recorder, SeededNoise};
pub use planner::observer::{Both, Iteration, Observer};
pub use planner::plan::{cem_update, elite_indices, mppi_update, mppi_weights, plan, ps_update};
pub use planner::plan_physics::PlanPhysics;
pub use planner::preset::Preset;
pub use planner::settings::{PlannerSettings, ReadSettings, Shown, ShownSetting, ShownSettings};
pub use planner::sim::{rollout_cost, Sim};
pub use planner::spline::{Interp, Spline};
pub use planner::task_defaults::TaskDefaults;
pub use planner::warm::{Plan, WarmStart};
pub use task::any::AnyTask;
pub use task::builtin::{Acrobot, BuiltinTask, DoubleCartpole, Particle, TaskName, Walker};
pub use task::file::{FileTask, Shipped, TaskFile, SHIPPED};
pub use task::record::{Metrics, StepRecord};
pub use task::retimed::Retimed;
pub use task::step::{step_model, step_task};
pub use task::task_trait::Task;
