//! The layout the recording opens to, sent with it as a Rerun blueprint: the chapter's
//! one picture first (the progress readout of MPC against random and the threshold, in
//! one chart), the action and the realised cost beside it, then the scene (where the
//! task has one) and the summary as a document.

use rerun::blueprint::components::PanelState;
use rerun::blueprint::{
    Blueprint, BlueprintActivation, BlueprintPanel, ContainerLike, Horizontal, SelectionPanel, Spatial2DView,
    Spatial3DView, TextDocumentView, TimePanel, TimeSeriesView, Vertical,
};
use rerun::RecordingStream;

/// The views' names, as the viewer's tabs show them (the recording test reads them back).
pub const PROGRESS_VIEW: &str = "progress: MPC vs random vs threshold";
pub const ACTION_VIEW: &str = "action";
pub const COST_VIEW: &str = "realised cost";
pub const SCENE_2D_VIEW: &str = "scene (x-z): cart, pole, sampled and best plans";
pub const SCENE_3D_VIEW: &str = "scene 3-D";
pub const SUMMARY_VIEW: &str = "summary";
pub const ESTIMATE_VIEW: &str = "identified factors (on the planner's belief)";

/// Which views a recording's layout holds: two equal `Panels` make the same layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Panels {
    /// Where the progress readout is logged (for example `plots/upright_cos`).
    pub progress: &'static str,
    /// The cartpole's 2-D and 3-D scenes.
    pub cartpole_scene: bool,
    /// The 3-D scene drawn from the model's geoms.
    pub model_scene: bool,
    /// A chart of the identified factors beside the action and the cost.
    pub estimates: bool,
}

/// The layout of `panels`.
pub fn layout(panels: Panels) -> Blueprint {
    let Panels { progress, cartpole_scene, model_scene, estimates } = panels;
    let chart = TimeSeriesView::new(PROGRESS_VIEW).with_origin(progress);
    let action = TimeSeriesView::new(ACTION_VIEW).with_origin("plots/action");
    let cost = TimeSeriesView::new(COST_VIEW).with_origin("plots/cost");
    let mut under: Vec<ContainerLike> = vec![action.into(), cost.into()];
    if estimates {
        under.push(TimeSeriesView::new(ESTIMATE_VIEW).with_origin("plots/estimate").into());
    }
    let plots = Vertical::new([chart.into(), Horizontal::new(under).into()]).with_row_shares([2.0, 1.0]);
    let summary = TextDocumentView::new(SUMMARY_VIEW).with_origin("summary");
    let scene_3d = || Spatial3DView::new(SCENE_3D_VIEW).with_origin("scene3d").into();
    let (right, shares): (Vec<ContainerLike>, Vec<f32>) = if cartpole_scene {
        let scene_2d = Spatial2DView::new(SCENE_2D_VIEW).with_origin("scene").into();
        (vec![scene_2d, scene_3d(), summary.into()], vec![2.0, 1.4, 1.4])
    } else if model_scene {
        (vec![scene_3d(), summary.into()], vec![2.5, 1.0])
    } else {
        (vec![summary.into()], vec![1.0])
    };
    // The side panels start collapsed (one click opens them), so the views get the room.
    Blueprint::new(Horizontal::new([plots.into(), Vertical::new(right).with_row_shares(shares).into()]))
        .with_auto_views(false)
        .with_auto_layout(false)
        .with_blueprint_panel(BlueprintPanel::from_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::from_state(PanelState::Collapsed))
        .with_time_panel(TimePanel::new().with_state(PanelState::Collapsed).with_timeline("step"))
}

/// Sends `blueprint` with the recording, as the layout it opens to and returns to on reset.
pub fn send(rec: &RecordingStream, blueprint: &Blueprint) -> anyhow::Result<()> {
    let activation = BlueprintActivation { make_active: true, make_default: true };
    blueprint.send(rec, activation).map_err(|e| anyhow::anyhow!("cannot write the recording's layout: {e}"))
}
