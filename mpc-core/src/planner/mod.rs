//! The planner: [`plan()`] with its three methods side by side (`plan.rs`), and what it
//! is made of.
//!
//! - `plan.rs`: sample, roll, score, refine; CEM, MPPI and predictive sampling differ
//!   in one `match`.
//! - `config.rs` and `preset.rs`: its settings, their defaults and validation, and named
//!   bundles of them; `task_defaults.rs`: what each built-in task runs with;
//!   `settings.rs`: every setting a run may change, declared once for task files, flags
//!   and Python, and how they resolve over a task's defaults and a preset.
//! - `sim.rs`: the model it rolls through, one MuJoCo data per thread; `ensemble.rs`:
//!   several models at once, and how their costs combine; `plan_physics.rs`: a cheaper
//!   model to plan through (a coarser timestep, another friction cone).
//! - `noise/`: where the draws come from; `spline.rs`: plans set by a few knots;
//!   `warm.rs`: what a plan call returns and where the next one starts.
//! - `ilqr.rs`: the opt-in gradient step on the sampled plan.
//! - `observer.rs`: see every iteration, plan and step, instead of private hooks.

pub mod config;
pub mod ensemble;
pub mod ilqr;
pub mod noise;
pub mod observer;
pub mod plan;
pub mod plan_physics;
pub mod preset;
pub mod settings;
pub mod sim;
pub mod spline;
pub mod task_defaults;
pub mod warm;

pub use config::{Method, PlannerConfig};
pub use plan::{cem_update, elite_indices, mppi_update, mppi_weights, plan, ps_update, CEM_STD_FLOOR};
pub use plan_physics::PlanPhysics;
pub use settings::{PlannerSettings, ReadSettings};
pub use sim::{rollout_cost, Sim};
pub use task_defaults::TaskDefaults;
pub use warm::{shift_mean, Plan, WarmStart};
