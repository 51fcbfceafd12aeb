//! The run layer both front ends stand on, the CLI's `mpc` and Python's `mpc_py`: which
//! task a run plays and over which model ([`TaskChoice`], loaded into a [`LoadedTask`]),
//! one episode with its no-plan baseline ([`play`], or [`play_as`] for another
//! schedule, giving a [`Played`]), and its report,
//! the JSON object `mpc --json` prints ([`Report`]). Each front end keeps only its edge:
//! flags and tables for the CLI, keyword arguments and dicts for Python.

pub mod played;
pub mod report;
pub mod report_sections;
pub mod task_choice;

pub use played::{default_threads, play, play_as, Played, Playing};
pub use report::{Asked, ProgressWords, Report};
pub use report_sections::{EstimateJson, IdentifyJson, LatencyJson, MetricsJson, PlanPhysicsJson, RealtimeJson};
pub use task_choice::{task_names, LoadedTask, ModelSource, TaskChoice};
