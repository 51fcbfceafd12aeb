//! The live view (`--connect`, `--spawn`): each realised step goes to the viewer as it
//! happens (the progress readout, the threshold, the cost, the action and, for the
//! cartpole, its scene), in the recording's own layout; the rest of the recording
//! follows when the episode ends (the baseline, the planned fan-out, any task's model
//! scene, the summary), without the layout or the steps sent already.

use mpc_core::{Observer, StepRecord, TaskName};
use rerun::RecordingStream;

use super::blueprint::{self, Panels};
use super::series::{log_cartpole_statics, log_series_styles, log_step, progress_path};
use crate::scene::Scene;

/// An observer that streams each realised step to a viewer.
#[derive(Debug)]
pub struct LiveView<'a> {
    rec: &'a RecordingStream,
    task: Option<TaskName>,
    threshold: f64,
    scene: Option<Scene>,
    panels: Panels,
    steps_sent: usize,
    /// The first error logging met; later steps are not sent.
    pub error: Option<String>,
}

/// What a live view put on the stream, so the recording that follows sends only the rest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sent {
    /// The layout it opened with.
    pub panels: Panels,
    /// The realised steps it logged, all of them from the first, before any error.
    pub steps: usize,
}

impl<'a> LiveView<'a> {
    /// Sends the layout and the fixed parts, so the viewer shows the run as it starts.
    pub fn start(
        rec: &'a RecordingStream,
        task: Option<TaskName>,
        threshold: f64,
        nu: usize,
        scene: Option<Scene>,
    ) -> anyhow::Result<Self> {
        rec.set_log_time_enabled(false);
        let panels = Panels {
            progress: progress_path(task),
            cartpole_scene: scene.is_some(),
            model_scene: task != Some(TaskName::Cartpole),
            estimates: false,
        };
        blueprint::send(rec, &blueprint::layout(panels))?;
        log_series_styles(rec, task, threshold, nu)?;
        if scene.is_some() {
            log_cartpole_statics(rec)?;
        }
        Ok(LiveView { rec, task, threshold, scene, panels, steps_sent: 0, error: None })
    }

    /// What it sent, and the first error it met (after which it sent no more steps).
    pub fn finish(self) -> (Sent, Option<String>) {
        (Sent { panels: self.panels, steps: self.steps_sent }, self.error)
    }
}

impl Observer for LiveView<'_> {
    fn on_step(&mut self, step: usize, record: &StepRecord) {
        if self.error.is_none() {
            self.rec.set_time_sequence("step", step as i64);
            self.error =
                log_step(self.rec, self.task, self.threshold, self.scene.as_ref(), record).err().map(|e| e.to_string());
            if self.error.is_none() && step == self.steps_sent {
                self.steps_sent += 1;
            }
        }
    }
}
