//! The task: what the planner is asked to do, and what an episode is judged on.
//!
//! - `task_trait.rs`: the [`Task`] trait. To write your own task, implement it (start
//!   from the built-in file closest to yours), or write a task file (`file/`).
//! - `step.rs`: one control step, as rollouts and the world both take it.
//! - `record.rs`: the record of a realised step, and the chapter's summary numbers.
//! - `cost.rs`: a cost as a short table of terms (residual, norm, weight).
//! - `builtin/`: the chapter's cartpole and the other built-in tasks, one file each.
//! - `file/`: tasks read from a TOML file, over the names in the model's MJCF.
//! - `any.rs`: a built-in task or a file's, behind one type, picked at run time.
//! - `retimed.rs`: a task whose control step takes another number of physics steps (a
//!   planner's model at a coarser timestep).

pub mod any;
pub mod builtin;
pub mod cost;
pub mod file;
pub mod record;
pub mod retimed;
pub mod step;
pub mod task_trait;

pub use any::AnyTask;
pub use builtin::{Acrobot, BuiltinTask, Cartpole, DoubleCartpole, Particle, TaskName, Walker};
pub use file::{FileTask, TaskFile};
pub use record::{Metrics, StepRecord};
pub use retimed::Retimed;
pub use step::{clipped, step_model, step_task};
pub use task_trait::Task;
