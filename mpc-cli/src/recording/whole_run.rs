//! The whole Rerun recording of a run: plots, the fan-out of sampled plans, the scene and
//! the summary, on the timeline `step` (no wall-clock timeline, so two runs of one seed
//! record the same data), with the layout of [`super::blueprint`]. Written to a
//! temporary file and renamed into place complete, or sent to a viewer after what a
//! live view sent already.

use std::time::Duration;

use mpc_core::{Episode, TaskName};
use rerun::{LineStrips2D, RecordingStream, RecordingStreamBuilder, Scalars, TextDocument, ViewCoordinates};

use super::blueprint::{self, Panels};
use super::geom_drawing::log_geoms;
use super::live::Sent;
use super::mesh_drawing::{log_mesh_poses, log_meshes};
use super::series::{err, flat, log_cartpole_statics, log_series_styles, log_step, progress_path, GREY, RED};
use crate::capture::StepFan;
use crate::model_scene::{ModelScene, Pose};
use crate::output::PendingFile;
use crate::scene::Scene;

/// What a recording is made from.
#[derive(Debug)]
pub struct RunData<'a> {
    pub task: Option<TaskName>,
    /// The cartpole's scene; `None` for the other tasks.
    pub scene: Option<Scene>,
    /// Every other task's 3-D scene, drawn from its model's geoms, with the moving
    /// geoms' poses at every step.
    pub model_scene: Option<(ModelScene, Vec<Vec<Pose>>)>,
    pub mpc: &'a Episode,
    pub random: &'a Episode,
    pub fans: &'a [StepFan],
    pub threshold: f64,
    pub summary: String,
    /// The identified parameters' names and the factors in force at every step (`--identify`).
    pub estimates: Option<(Vec<&'static str>, Vec<Vec<f64>>)>,
}

fn log_static_styles(rec: &RecordingStream, data: &RunData<'_>) -> anyhow::Result<()> {
    let nu = data.mpc.steps.first().map_or(1, |s| s.action.len());
    log_series_styles(rec, data.task, data.threshold, nu)?;
    if let Some((scene, _)) = &data.model_scene {
        rec.log_static("scene3d", &ViewCoordinates::RIGHT_HAND_Z_UP()).map_err(err)?;
        log_geoms(rec, "scene3d/world", scene.fixed.iter().map(|(g, pose)| (g, *pose)), true)?;
        log_meshes(rec, "scene3d/world", scene.fixed.iter().map(|(g, _)| g), &scene.meshes)?;
        log_mesh_poses(rec, "scene3d/world", scene.fixed.iter().map(|(g, pose)| (g, *pose)), true)?;
        log_meshes(rec, "scene3d/bodies", scene.moving.iter().map(|(g, _)| g), &scene.meshes)?;
    }
    if data.scene.is_some() {
        log_cartpole_statics(rec)?;
    }
    Ok(())
}

fn log_fan(rec: &RecordingStream, scene: &Scene, fan: &StepFan) -> anyhow::Result<()> {
    let start = flat(scene.tip(&fan.start_qpos));
    let strip = |path: &ndarray::Array2<f64>| -> Vec<[f32; 2]> {
        std::iter::once(start).chain(path.outer_iter().map(|q| flat(scene.tip(q.as_slice().unwrap())))).collect()
    };
    rec.log(
        "scene/plans/sampled",
        &LineStrips2D::new(fan.fan.iter().map(strip)).with_colors([GREY]).with_radii([0.01]),
    )
    .map_err(err)?;
    rec.log("scene/plans/best", &LineStrips2D::new([strip(&fan.best)]).with_colors([RED]).with_radii([0.02]))
        .map_err(err)?;
    Ok(())
}

fn log_model_scene(rec: &RecordingStream, scene: &ModelScene, poses: &[Pose]) -> anyhow::Result<()> {
    let posed = || scene.moving.iter().map(|(g, _)| g).zip(poses.iter().copied());
    log_geoms(rec, "scene3d/bodies", posed(), false)?;
    log_mesh_poses(rec, "scene3d/bodies", posed(), false)
}

/// Writes the whole recording to `file`'s temporary path, then renames it into place.
pub fn write(file: PendingFile, app_id: &'static str, data: &RunData<'_>) -> anyhow::Result<()> {
    let rec = RecordingStreamBuilder::new(app_id).save(file.temp_path()).map_err(err)?;
    log_all(&rec, data, None)?;
    // The footer is written when the last handle drops: flush, drop, then rename.
    rec.flush_blocking().map_err(err)?;
    drop(rec);
    file.commit()
}

/// How long a viewer gets to take the recording before the run reports that it did not.
const VIEWER_TIMEOUT: Duration = Duration::from_secs(10);

/// A stream to a viewer, opened before the episode so a bad address fails at once:
/// `--connect URL` (a running viewer) or `--spawn` (start one, then connect).
pub fn viewer(app_id: &'static str, connect: Option<&str>, spawn: bool) -> anyhow::Result<Option<RecordingStream>> {
    let builder = RecordingStreamBuilder::new(app_id);
    let rec = match (connect, spawn) {
        (Some(url), _) => {
            builder.connect_grpc_opts(url).map_err(|e| anyhow::anyhow!("cannot connect to the viewer at {url}: {e}"))?
        }
        (None, true) => builder.spawn().map_err(|e| anyhow::anyhow!("cannot start a viewer (`rerun` on PATH): {e}"))?,
        (None, false) => return Ok(None),
    };
    Ok(Some(rec))
}

/// Logs the whole recording to a viewer's stream, less what a live view on that stream
/// already `sent` (its layout, if it is the same, and its steps), and waits (at most ten
/// seconds) until the viewer has it.
pub fn send(rec: RecordingStream, data: &RunData<'_>, sent: Option<&Sent>, to: &str) -> anyhow::Result<()> {
    log_all(&rec, data, sent)?;
    match rec.flush_with_timeout(VIEWER_TIMEOUT) {
        Ok(()) => Ok(()),
        Err(e) => {
            // Dropping a stream whose viewer never answered joins its sender thread, which
            // waits for that viewer without end (seen once in CI: a 9-minute hang). The
            // run is about to exit with this error: leave the stream to the exit.
            std::mem::forget(rec);
            Err(anyhow::anyhow!("the viewer at {to} did not take the recording: {e}"))
        }
    }
}

/// The views `data`'s recording opens to.
fn panels(data: &RunData<'_>) -> Panels {
    Panels {
        progress: progress_path(data.task),
        cartpole_scene: data.scene.is_some(),
        model_scene: data.model_scene.is_some(),
        estimates: data.estimates.is_some(),
    }
}

/// Everything a recording holds: the layout, the styles, the summary and every step;
/// after a live view, less what that view has `sent` already.
fn log_all(rec: &RecordingStream, data: &RunData<'_>, sent: Option<&Sent>) -> anyhow::Result<()> {
    rec.set_log_time_enabled(false);
    let panels = panels(data);
    if sent.map(|s| s.panels) != Some(panels) {
        blueprint::send(rec, &blueprint::layout(panels))?;
    }
    let steps_sent = sent.map_or(0, |s| s.steps);
    log_static_styles(rec, data)?;
    // A fenced block, so the table's columns line up in the viewer's monospace font.
    let summary = format!("```text\n{}```\n", data.summary);
    rec.log_static("summary", &TextDocument::from_markdown(summary)).map_err(err)?;
    for (step, r) in data.mpc.steps.iter().enumerate() {
        rec.set_time_sequence("step", step as i64);
        if step >= steps_sent {
            log_step(rec, data.task, data.threshold, data.scene.as_ref(), r)?;
        }
        if let Some((scene, poses)) = &data.model_scene {
            log_model_scene(rec, scene, &poses[step])?;
        }
        if let Some((names, per_step)) = &data.estimates {
            for (name, factor) in names.iter().zip(&per_step[step]) {
                rec.log(format!("plots/estimate/{name}"), &Scalars::single(*factor)).map_err(err)?;
            }
        }
        if let (Some(fan), Some(scene)) = (data.fans.get(step), &data.scene) {
            log_fan(rec, scene, fan)?;
        }
    }
    for (step, r) in data.random.steps.iter().enumerate() {
        rec.set_time_sequence("step", step as i64);
        rec.log(format!("{}/random", progress_path(data.task)), &Scalars::single(r.progress)).map_err(err)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use mpc_core::{run_mpc, run_random, Data, PlannerConfig, Sim, Task};
    use rerun::log::{Chunk, LogMsg};
    use rerun::RecordingStreamBuilder;

    use super::*;
    use crate::recording::live::LiveView;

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
        let scene = Scene::of(&model, &mpc_core::AnyTask::Builtin(task)).unwrap();
        let config = PlannerConfig { samples: 4, ..Default::default() };
        let steps = 5;

        let (rec, storage) = RecordingStreamBuilder::new("live-test").memory().unwrap();
        let mut live = LiveView::start(&rec, Some(task.name()), task.success_threshold(), 1, scene).unwrap();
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
            task: Some(task.name()),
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
        blueprint::send(&once, &blueprint::layout(sent.panels)).unwrap();
        once.flush_blocking().unwrap();
        let (one_layout, _) = count(&once_storage.take());
        assert!(one_layout > 0);
        assert_eq!(blueprint, one_layout, "the layout went to the viewer once");
        assert_eq!(cost_rows, steps, "each step's cost went to the viewer once");
    }
}
