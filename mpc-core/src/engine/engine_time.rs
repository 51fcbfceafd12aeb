//! [`EngineTime`]: how long a [`Data`](super::Data) spent inside MuJoCo, timed around
//! each `mj_step` and `mj_forward` once asked (`Data::time_engine`).

use std::time::Duration;

/// Wall time spent inside MuJoCo by one [`Data`](crate::engine::data::Data) (or summed over several), measured
/// around each call: what a benchmark weighs the rest of the work against, on the very
/// states the work visited.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EngineTime {
    /// Inside `mj_step` calls.
    pub step: Duration,
    /// Inside `mj_forward` calls (a rollout's restore runs one).
    pub forward: Duration,
}

impl std::iter::Sum for EngineTime {
    fn sum<I: Iterator<Item = EngineTime>>(times: I) -> EngineTime {
        times.fold(EngineTime::default(), |a, b| a + b)
    }
}

impl std::ops::Add for EngineTime {
    type Output = EngineTime;
    fn add(self, other: EngineTime) -> EngineTime {
        EngineTime { step: self.step + other.step, forward: self.forward + other.forward }
    }
}
