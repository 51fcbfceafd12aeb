//! The live view (`--connect`, `--spawn`): each realised step goes to the viewer as it
//! happens (the progress readout, the threshold, the cost, the action and, for the
//! cartpole, its scene), in the recording's own layout; the whole recording follows
//! when the episode ends (the baseline, the planned fan-out, any task's model scene).

use mpc_core::{Observer, StepRecord, TaskName};
use rerun::RecordingStream;

use crate::recording::{log_cartpole_statics, log_series_styles, log_step, progress_path};
use crate::scene::Scene;

/// An observer that streams each realised step to a viewer.
#[derive(Debug)]
pub struct LiveView<'a> {
    rec: &'a RecordingStream,
    task: TaskName,
    threshold: f64,
    scene: Option<Scene>,
    /// The first error logging met; later steps are not sent.
    pub error: Option<String>,
}

impl<'a> LiveView<'a> {
    /// Sends the layout and the fixed parts, so the viewer shows the run as it starts.
    pub fn start(
        rec: &'a RecordingStream,
        task: TaskName,
        threshold: f64,
        nu: usize,
        scene: Option<Scene>,
    ) -> Result<Self, String> {
        rec.set_log_time_enabled(false);
        let layout = crate::blueprint::layout(progress_path(task), scene.is_some(), task != TaskName::Cartpole, false);
        crate::blueprint::send(rec, &layout)?;
        log_series_styles(rec, task, threshold, nu)?;
        if scene.is_some() {
            log_cartpole_statics(rec)?;
        }
        Ok(LiveView { rec, task, threshold, scene, error: None })
    }
}

impl Observer for LiveView<'_> {
    fn on_step(&mut self, step: usize, record: &StepRecord) {
        if self.error.is_none() {
            self.rec.set_time_sequence("step", step as i64);
            self.error = log_step(self.rec, self.task, self.threshold, self.scene.as_ref(), record).err();
        }
    }
}
