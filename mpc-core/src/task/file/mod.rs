//! Tasks written in a file, with no Rust: a TOML file names the model, the start, the
//! control period and the episode, and writes the cost as a table of terms over
//! quantities the engine computes, found by the names in the model's own MJCF.
//!
//! ```toml
//! name = "walker-file"
//! model = "../models/walker.xml"   # relative to this file; `--model` overrides it
//! frame_skip = 4                   # physics steps per control step
//! steps = 500                      # control steps per episode
//! start = { keyframe = "home" }    # or { qpos = [...], qvel = [...], ctrl = [...] }; the model's own when left out
//!
//! [planner]                        # the planner's defaults, by the CLI's flag names; flags still win
//! horizon = 30
//! samples = 256
//! # plan-timestep = 0.01           # the planner's own, coarser physics: plan-timestep,
//! # plan-cone = "pyramidal"        # plan-cone and plan-impratio, in its copy of the model only
//!
//! [[cost]]                         # weight * norm(residual - target)
//! name = "torso height below 1.2 m"
//! residual = { body = "torso", quantity = "position", index = 2 }
//! target = 1.2
//! only = "below"                   # one-sided: only a residual below its target costs
//! weight = 30                      # >= 0
//! norm = "quadratic"               # quadratic (default), l2, or smooth-abs with p = 0.1
//!
//! [[cost]]
//! residual = { control = true }
//! weight = 0.1
//!
//! [progress]                       # one number per realised step, and its threshold
//! name = "torso height, m"
//! residual = { body = "torso", index = 2 }
//! threshold = 0.8
//!
//! [success]                        # rule: settle (default), always, or at = [times]
//! rule = "always"
//! mean = [{ residual = { joint = "rootx", quantity = "velocity" }, seconds = 5, target = 1, tolerance = 0.2 }]
//! ```
//!
//! A quantity (`residual`, a `target` table, a check) is exactly one of:
//! - `sensor = "NAME"`: an MJCF sensor of any type, its values as MuJoCo computes them;
//! - `body = "NAME"` with `quantity` = `position` (default), `xaxis`, `yaxis`, `zaxis`
//!   (a column of its orientation), `subtree-com`, `linvel`, `angvel` (world axes, at its
//!   centre of mass) or `subtree-linvel`;
//! - `site = "NAME"` with `position`, `xaxis`, `yaxis` or `zaxis`;
//! - `joint = "NAME"` with `position` (its `qpos`) or `velocity` (its `qvel`);
//! - `goal = "NAME"` with `position` or `heading` (`(cos, sin, 0)`), for a `[goal.NAME]`
//!   the task moves through `waypoints = [{ at = 0.0, position = [x, y, z], heading = 0 }, ...]`
//!   (and shows on a mocap body `mocap = "NAME"` where the model has one; `preview = false`
//!   scores the planner's rollouts against the goal as it stood when the plan was made);
//! - `gait = "NAME"` with `height`: one target height a foot, for a `[gait.NAME]` phase
//!   clock (`cadence`, `duty`, `amplitude`, `ground`, `phases`; `gait.rs`, MJPC's
//!   quadruped gait); a term with such a target counts only while its foot swings;
//! - `control = true`: the action applied.
//!
//! and `index` keeps some of its components. A target is a number, an array, or such a
//! table. `[[push]]` (`body`, `at`, `duration`, `force`) pushes a body of the world, never
//! of the planner's model. Every error names the file, the line and the key; a name the
//! model does not have lists the ones it does.
//!
//! What state a residual describes is said in `quantity.rs`: poses and sensors are one
//! physics step behind `qpos` after a step, in rollouts and the world alike.

pub mod file_task;
pub mod gait;
pub mod load;
pub mod quantity;
mod resolve;
mod schema;
pub mod shipped;
#[cfg(test)]
mod tests;

pub use file_task::FileTask;
pub use load::TaskFile;
pub use shipped::{Shipped, SHIPPED};
