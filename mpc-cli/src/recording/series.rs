//! What the live view and the whole recording log the same way: the plots' names and
//! colours, the cartpole's fixed scene, and one realised step's plots and scene.

use mpc_core::{StepRecord, TaskName};
use rerun::{
    Boxes2D, Boxes3D, Color, LineStrips2D, LineStrips3D, RecordingStream, Scalars, SeriesLines, ViewCoordinates,
};

use crate::scene::Scene;

// Colours as 0xRRGGBBAA, as rerun's `Color` stores them.
pub(super) const GREY: Color = Color(rerun::datatypes::Rgba32(0x969696a0));
pub(super) const ORANGE: Color = Color(rerun::datatypes::Rgba32(0xeb781eff));
pub(super) const BLUE: Color = Color(rerun::datatypes::Rgba32(0x3264c8ff));
pub(super) const RED: Color = Color(rerun::datatypes::Rgba32(0xc83c3cff));
pub(super) const FAINT: Color = Color(rerun::datatypes::Rgba32(0x96969630));

/// Half the width of the 2-D scene's frame, m.
const FRAME_HALF_WIDTH: f32 = 4.5;

pub(super) fn err(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!("cannot write the recording: {e}")
}

/// Rerun's 2-D views put y down: flip z so that up is up.
pub(super) fn flat(p: [f64; 2]) -> [f32; 2] {
    [p[0] as f32, -p[1] as f32]
}

/// Where the progress readout goes: the cartpole's `plots/upright_cos` (the chapter's
/// name), every other task's `plots/progress`.
pub(super) fn progress_path(task: Option<TaskName>) -> &'static str {
    if task == Some(TaskName::Cartpole) {
        "plots/upright_cos"
    } else {
        "plots/progress"
    }
}

/// The action's plot: `plots/action` for one actuator, `plots/action/I` for several.
pub(super) fn action_paths(nu: usize) -> Vec<String> {
    if nu == 1 {
        vec!["plots/action".into()]
    } else {
        (0..nu).map(|i| format!("plots/action/{i}")).collect()
    }
}

/// The plots' names and colours.
pub(super) fn log_series_styles(
    rec: &RecordingStream,
    task: Option<TaskName>,
    threshold: f64,
    nu: usize,
) -> anyhow::Result<()> {
    let progress = progress_path(task);
    let threshold_name =
        if task == Some(TaskName::Cartpole) { "upright (cos 0.9)".into() } else { format!("threshold ({threshold})") };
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
pub(super) fn log_cartpole_statics(rec: &RecordingStream) -> anyhow::Result<()> {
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

pub(super) fn log_scene(rec: &RecordingStream, scene: &Scene, qpos: &[f64]) -> anyhow::Result<()> {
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

/// One realised step's plots (and the cartpole's scene, when there is one) at the current time.
pub(super) fn log_step(
    rec: &RecordingStream,
    task: Option<TaskName>,
    threshold: f64,
    scene: Option<&Scene>,
    r: &StepRecord,
) -> anyhow::Result<()> {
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
