//! What an episode is judged on: the record of one realised step, and the chapter's
//! summary numbers over many.

/// One realised control step, recorded after the world advanced.
#[derive(Debug, Clone, PartialEq)]
pub struct StepRecord {
    /// The action applied (clipped to the actuator range), length nu.
    pub action: Vec<f64>,
    /// The world's positions after the step.
    pub qpos: Vec<f64>,
    /// The world's velocities after the step.
    pub qvel: Vec<f64>,
    /// `state_cost` of the realised step.
    pub cost: f64,
    /// The task's progress readout (the cartpole's upright cos).
    pub progress: f64,
}

/// The chapter's summary of an episode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    /// Mean `state_cost` over the realised steps.
    pub mean_cost: f64,
    /// Share of the settle window (the last quarter of the episode) with progress at or
    /// above the threshold (named after the chapter's cartpole, where it is "upright").
    pub upright_frac: f64,
    /// First step at or above threshold, if any.
    pub first_upright_step: Option<usize>,
}

impl Metrics {
    /// The metrics of per-step `costs` and `progress` readouts against `threshold`.
    pub fn of(costs: &[f64], progress: &[f64], threshold: f64) -> Metrics {
        let n = progress.len();
        let window = &progress[n - (n / 4).max(1).min(n)..];
        let up = window.iter().filter(|&&p| p >= threshold).count();
        Metrics {
            mean_cost: costs.iter().sum::<f64>() / costs.len().max(1) as f64,
            upright_frac: if window.is_empty() { 0.0 } else { up as f64 / window.len() as f64 },
            first_upright_step: progress.iter().position(|&p| p >= threshold),
        }
    }
}
