//! The live view (`--connect`, `--spawn`): each realised step goes to the viewer as it
//! happens (the progress readout, the threshold, the cost, the action and, for the
//! cartpole, its scene), in the recording's own layout; the rest of the recording
//! follows when the episode ends (the baseline, the planned fan-out, any task's model
//! scene, the summary), without the layout or the steps sent already.

use mpc_core::{Observer, StepRecord, TaskName};
use rerun::RecordingStream;

use crate::blueprint::Panels;
use crate::recording::{log_cartpole_statics, log_series_styles, log_step, progress_path};
use crate::scene::Scene;

/// An observer that streams each realised step to a viewer.
#[derive(Debug)]
pub struct LiveView<'a> {
    rec: &'a RecordingStream,
    task: TaskName,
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
        task: TaskName,
        threshold: f64,
        nu: usize,
        scene: Option<Scene>,
    ) -> Result<Self, String> {
        rec.set_log_time_enabled(false);
        let panels = Panels {
            progress: progress_path(task),
            cartpole_scene: scene.is_some(),
            model_scene: task != TaskName::Cartpole,
            estimates: false,
        };
        crate::blueprint::send(rec, &crate::blueprint::layout(panels))?;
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
            self.error = log_step(self.rec, self.task, self.threshold, self.scene.as_ref(), record).err();
            if self.error.is_none() && step == self.steps_sent {
                self.steps_sent += 1;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use mpc_core::{run_mpc, run_random, Data, PlannerConfig, Sim, Task};
    use rerun::log::{Chunk, LogMsg};
    use rerun::RecordingStreamBuilder;

    use super::*;
    use crate::recording::{send, RunData};

    /// Blueprint messages, and rows of `plots/cost` on the step timeline.
    fn count(messages: &[LogMsg]) -> (usize, usize) {
        let (mut blueprint, mut cost_rows) = (0, 0);
        for msg in messages {
            let LogMsg::ArrowMsg(store, arrow) = msg else { continue };
            if store.is_blueprint() {
                blueprint += 1;
                continue;
            }
            let chunk = Chunk::from_arrow_msg(arrow).unwrap();
            if chunk.entity_path().to_string() == "/plots/cost" && !chunk.is_static() {
                cost_rows += chunk.num_rows();
            }
        }
        (blueprint, cost_rows)
    }

    #[test]
    fn the_recording_after_a_live_view_sends_neither_its_layout_nor_its_steps_again() {
        let model = TaskName::Cartpole.model().unwrap();
        let task = TaskName::Cartpole.build(&model).unwrap();
        let scene = Scene::of(&model, &task).unwrap();
        let config = PlannerConfig { samples: 4, ..Default::default() };
        let steps = 5;

        let (rec, storage) = RecordingStreamBuilder::new("live-test").memory().unwrap();
        let mut live = LiveView::start(&rec, task.name(), task.success_threshold(), 1, scene).unwrap();
        let mpc = run_mpc(
            &mut Data::new(&model).unwrap(),
            &mut Sim::new(&model, 1).unwrap(),
            &task,
            &config,
            steps,
            0,
            &mut live,
        )
        .unwrap();
        let (sent, error) = live.finish();
        assert_eq!((sent.steps, error), (steps, None));
        let random = run_random(&mut Data::new(&model).unwrap(), &task, steps, 0).unwrap();
        let data = RunData {
            task: task.name(),
            scene,
            model_scene: None,
            mpc: &mpc,
            random: &random,
            fans: &[],
            threshold: task.success_threshold(),
            summary: String::new(),
            estimates: None,
        };
        send(rec, &data, Some(&sent), "memory").unwrap();
        let (blueprint, cost_rows) = count(&storage.take());

        // The layout alone, once, on a stream of its own: what one sending takes.
        let (once, once_storage) = RecordingStreamBuilder::new("live-test").memory().unwrap();
        crate::blueprint::send(&once, &crate::blueprint::layout(sent.panels)).unwrap();
        once.flush_blocking().unwrap();
        let (one_layout, _) = count(&once_storage.take());
        assert!(one_layout > 0);
        assert_eq!(blueprint, one_layout, "the layout went to the viewer once");
        assert_eq!(cost_rows, steps, "each step's cost went to the viewer once");
    }
}
