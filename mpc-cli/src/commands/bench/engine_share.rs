//! How much of an episode is MuJoCo: its wall time over the time spent inside
//! `mj_step` and `mj_forward`, timed around every call in the same episodes.

use mpc_core::EngineTime;

use super::floors::median;

/// An episode's wall time over the time it spent inside MuJoCo, timed around every call
/// in the same run: no floor from other states or another minute enters it. The
/// planner's time is summed over its threads, so each thread's share is counted.
#[derive(Debug, Clone, Copy)]
pub struct EngineShare {
    /// Over the time inside `mj_step`.
    pub over_steps: f64,
    /// Over the time inside `mj_step` and `mj_forward`.
    pub over_engine: f64,
}

impl EngineShare {
    pub fn of(wall_s: f64, world: EngineTime, planner: EngineTime, threads: usize) -> EngineShare {
        let share = |d: std::time::Duration| d.as_secs_f64() / threads as f64;
        let steps = world.step.as_secs_f64() + share(planner.step);
        let engine = steps + world.forward.as_secs_f64() + share(planner.forward);
        EngineShare { over_steps: wall_s / steps, over_engine: wall_s / engine }
    }

    /// The median of each ratio over the repeats, `None` when none was timed inside.
    pub fn median(shares: Vec<EngineShare>) -> Option<EngineShare> {
        if shares.is_empty() {
            return None;
        }
        let mut steps: Vec<f64> = shares.iter().map(|s| s.over_steps).collect();
        let mut engine: Vec<f64> = shares.iter().map(|s| s.over_engine).collect();
        Some(EngineShare { over_steps: median(&mut steps), over_engine: median(&mut engine) })
    }
}
