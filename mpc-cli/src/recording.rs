//! The Rerun recording of a run: plots, the fan-out of sampled plans, the scene and the
//! summary, on the timeline `step` (no wall-clock timeline, so two runs of one seed
//! record the same data), with the layout of [`crate::blueprint`]. Written to a
//! temporary file and renamed into place complete.

use mpc_core::{Episode, StepRecord, TaskName};
use std::time::Duration;

use rerun::{
    Boxes2D, Boxes3D, Color, LineStrips2D, LineStrips3D, RecordingStream, RecordingStreamBuilder, Scalars, SeriesLines,
    TextDocument, ViewCoordinates,
};

use crate::blueprint::Panels;
use crate::capture::StepFan;
use crate::geom_drawing::log_geoms;
use crate::model_scene::{ModelScene, Pose};
use crate::output::PendingFile;
use crate::scene::Scene;

/// What a recording is made from.
#[derive(Debug)]
pub struct RunData<'a> {
    pub task: TaskName,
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

// Colours as 0xRRGGBBAA, as rerun's `Color` stores them.
const GREY: Color = Color(rerun::datatypes::Rgba32(0x969696a0));
const ORANGE: Color = Color(rerun::datatypes::Rgba32(0xeb781eff));
const BLUE: Color = Color(rerun::datatypes::Rgba32(0x3264c8ff));
const RED: Color = Color(rerun::datatypes::Rgba32(0xc83c3cff));
const FAINT: Color = Color(rerun::datatypes::Rgba32(0x96969630));

/// Half the width of the 2-D scene's frame, m.
const FRAME_HALF_WIDTH: f32 = 4.5;

pub(crate) fn err(e: impl std::fmt::Display) -> String {
    format!("cannot write the recording: {e}")
}

/// Rerun's 2-D views put y down: flip z so that up is up.
fn flat(p: [f64; 2]) -> [f32; 2] {
    [p[0] as f32, -p[1] as f32]
}

/// Where the progress readout goes: the cartpole's `plots/upright_cos` (the chapter's
/// name), every other task's `plots/progress`.
pub(crate) fn progress_path(task: TaskName) -> &'static str {
    if task == TaskName::Cartpole {
        "plots/upright_cos"
    } else {
        "plots/progress"
    }
}

/// The action's plot: `plots/action` for one actuator, `plots/action/I` for several.
pub(crate) fn action_paths(nu: usize) -> Vec<String> {
    if nu == 1 {
        vec!["plots/action".into()]
    } else {
        (0..nu).map(|i| format!("plots/action/{i}")).collect()
    }
}

fn log_static_styles(rec: &RecordingStream, data: &RunData<'_>) -> Result<(), String> {
    let nu = data.mpc.steps.first().map_or(1, |s| s.action.len());
    log_series_styles(rec, data.task, data.threshold, nu)?;
    if let Some((scene, _)) = &data.model_scene {
        rec.log_static("scene3d", &ViewCoordinates::RIGHT_HAND_Z_UP()).map_err(err)?;
        log_geoms(rec, "scene3d/world", scene.fixed.iter().map(|(g, pose)| (g, *pose)), true)?;
    }
    if data.scene.is_some() {
        log_cartpole_statics(rec)?;
    }
    Ok(())
}

/// The plots' names and colours.
pub(crate) fn log_series_styles(
    rec: &RecordingStream,
    task: TaskName,
    threshold: f64,
    nu: usize,
) -> Result<(), String> {
    let progress = progress_path(task);
    let threshold_name =
        if task == TaskName::Cartpole { "upright (cos 0.9)".into() } else { format!("threshold ({threshold})") };
    let series = [
        (format!("{progress}/mpc"), "MPC".to_string(), ORANGE),
        (format!("{progress}/random"), "random (no plan)".into(), GREY),
        (format!("{progress}/threshold"), threshold_name, RED),
        ("plots/cost".into(), "realised cost".into(), ORANGE),
    ];
    for (path, name, color) in series {
        rec.log_static(path, &SeriesLines::new().with_names([name]).with_colors([color])).map_err(err)?;
    }
    for (i, path) in action_paths(nu).into_iter().enumerate() {
        let name = if nu == 1 { "action".to_string() } else { format!("action {i}") };
        rec.log_static(path, &SeriesLines::new().with_names([name]).with_colors([BLUE])).map_err(err)?;
    }
    Ok(())
}

/// The cartpole scene's fixed parts: the rail in 2-D and 3-D, and the 2-D frame.
pub(crate) fn log_cartpole_statics(rec: &RecordingStream) -> Result<(), String> {
    rec.log_static("scene3d", &ViewCoordinates::RIGHT_HAND_Z_UP()).map_err(err)?;
    rec.log_static("scene/rail", &LineStrips2D::new([[[-4.0f32, 0.0], [4.0, 0.0]]]).with_colors([GREY]))
        .map_err(err)?;
    // The 2-D view frames what it is given: a faint outline of where the cart and the
    // plans go (the cart roams about +-2.5 m, a plan's tip up to a pole beyond it) keeps
    // all of it in view at every step.
    rec.log_static(
        "scene/frame",
        &Boxes2D::from_centers_and_half_sizes([(0.0, -0.1)], [(FRAME_HALF_WIDTH, 1.4)]).with_colors([FAINT]),
    )
    .map_err(err)?;
    rec.log_static("scene3d/rail", &LineStrips3D::new([[[-4.0f32, 0.0, 0.0], [4.0, 0.0, 0.0]]]).with_colors([GREY]))
        .map_err(err)?;
    Ok(())
}

pub(crate) fn log_scene(rec: &RecordingStream, scene: &Scene, qpos: &[f64]) -> Result<(), String> {
    let (x, tip) = (scene.cart_x(qpos), scene.tip(qpos));
    rec.log("scene/cart", &Boxes2D::from_centers_and_half_sizes([(x as f32, 0.0)], [(0.2, 0.1)]).with_colors([BLUE]))
        .map_err(err)?;
    rec.log("scene/pole", &LineStrips2D::new([[flat([x, 0.0]), flat(tip)]]).with_colors([ORANGE]).with_radii([0.045]))
        .map_err(err)?;
    let (x, tip) = (x as f32, [tip[0] as f32, tip[1] as f32]);
    rec.log(
        "scene3d/cart",
        &Boxes3D::from_centers_and_half_sizes([(x, 0.0, 0.0)], [(0.2, 0.15, 0.1)]).with_colors([BLUE]),
    )
    .map_err(err)?;
    rec.log("scene3d/pole", &LineStrips3D::new([[[x, 0.0, 0.0], [tip[0], 0.0, tip[1]]]]).with_colors([ORANGE]))
        .map_err(err)?;
    Ok(())
}

fn log_fan(rec: &RecordingStream, scene: &Scene, fan: &StepFan) -> Result<(), String> {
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

/// One realised step's plots (and the cartpole's scene, when there is one) at the current time.
pub(crate) fn log_step(
    rec: &RecordingStream,
    task: TaskName,
    threshold: f64,
    scene: Option<&Scene>,
    r: &StepRecord,
) -> Result<(), String> {
    let progress = progress_path(task);
    rec.log(format!("{progress}/mpc"), &Scalars::single(r.progress)).map_err(err)?;
    rec.log(format!("{progress}/threshold"), &Scalars::single(threshold)).map_err(err)?;
    rec.log("plots/cost", &Scalars::single(r.cost)).map_err(err)?;
    for (path, &a) in action_paths(r.action.len()).into_iter().zip(&r.action) {
        rec.log(path, &Scalars::single(a)).map_err(err)?;
    }
    match scene {
        Some(scene) => log_scene(rec, scene, &r.qpos),
        None => Ok(()),
    }
}

fn log_model_scene(rec: &RecordingStream, scene: &ModelScene, poses: &[Pose]) -> Result<(), String> {
    log_geoms(rec, "scene3d/bodies", scene.moving.iter().map(|(g, _)| g).zip(poses.iter().copied()), false)
}

/// Writes the whole recording to `file`'s temporary path, then renames it into place.
pub fn write(file: PendingFile, app_id: &'static str, data: &RunData<'_>) -> Result<(), String> {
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
pub fn viewer(app_id: &'static str, connect: Option<&str>, spawn: bool) -> Result<Option<RecordingStream>, String> {
    let builder = RecordingStreamBuilder::new(app_id);
    let rec = match (connect, spawn) {
        (Some(url), _) => {
            builder.connect_grpc_opts(url).map_err(|e| format!("cannot connect to the viewer at {url}: {e}"))?
        }
        (None, true) => builder.spawn().map_err(|e| format!("cannot start a viewer (`rerun` on PATH): {e}"))?,
        (None, false) => return Ok(None),
    };
    Ok(Some(rec))
}

/// Logs the whole recording to a viewer's stream, less what a live view on that stream
/// already `sent` (its layout, if it is the same, and its steps), and waits (at most ten
/// seconds) until the viewer has it.
pub fn send(
    rec: RecordingStream,
    data: &RunData<'_>,
    sent: Option<&crate::live::Sent>,
    to: &str,
) -> Result<(), String> {
    log_all(&rec, data, sent)?;
    match rec.flush_with_timeout(VIEWER_TIMEOUT) {
        Ok(()) => Ok(()),
        Err(e) => {
            // Dropping a stream whose viewer never answered joins its sender thread, which
            // waits for that viewer without end (seen once in CI: a 9-minute hang). The
            // run is about to exit with this error: leave the stream to the exit.
            std::mem::forget(rec);
            Err(format!("the viewer at {to} did not take the recording: {e}"))
        }
    }
}

/// The views `data`'s recording opens to.
pub(crate) fn panels(data: &RunData<'_>) -> Panels {
    Panels {
        progress: progress_path(data.task),
        cartpole_scene: data.scene.is_some(),
        model_scene: data.model_scene.is_some(),
        estimates: data.estimates.is_some(),
    }
}

/// Everything a recording holds: the layout, the styles, the summary and every step;
/// after a live view, less what that view has `sent` already.
fn log_all(rec: &RecordingStream, data: &RunData<'_>, sent: Option<&crate::live::Sent>) -> Result<(), String> {
    rec.set_log_time_enabled(false);
    let panels = panels(data);
    if sent.map(|s| s.panels) != Some(panels) {
        crate::blueprint::send(rec, &crate::blueprint::layout(panels))?;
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
