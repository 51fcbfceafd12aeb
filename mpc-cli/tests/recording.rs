//! The recording, read back with rerun's own decoder: the entities a viewer shows, one
//! row per control step on the `step` timeline, and no wall-clock timeline.
#![cfg(feature = "rerun")]

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufReader;
use std::path::Path;
use std::process::Command;

use re_log_encoding::DecoderApp;
use rerun::components::{Position3D, TriangleIndices};
use rerun::log::{Chunk, LogMsg};
use rerun::Mesh3D;

fn mpc(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_mpc")).current_dir(dir).args(args).output().unwrap()
}

/// Rows per entity path on the `step` timeline (static rows under key "static").
fn rows_per_entity(path: &Path) -> BTreeMap<String, BTreeMap<String, usize>> {
    let mut rows: BTreeMap<String, BTreeMap<String, usize>> = BTreeMap::new();
    for msg in DecoderApp::decode_lazy(BufReader::new(File::open(path).unwrap())) {
        let LogMsg::ArrowMsg(store, arrow) = msg.expect("the file decodes") else { continue };
        if store.is_blueprint() {
            continue; // the layout, read by `blueprint_text`
        }
        let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk");
        let entity = chunk.entity_path().to_string();
        let timelines: Vec<String> = chunk.timelines().keys().map(|t| t.to_string()).collect();
        let key = if chunk.is_static() { "static".to_string() } else { timelines.join("+") };
        *rows.entry(entity).or_default().entry(key).or_default() += chunk.num_rows();
    }
    rows
}

/// Every chunk of the recording's blueprint store, printed (entity paths, components
/// and their values), and how many blueprint stores the file holds.
fn blueprint_text(path: &Path) -> (String, usize) {
    let (mut text, mut stores) = (String::new(), std::collections::BTreeSet::new());
    for msg in DecoderApp::decode_lazy(BufReader::new(File::open(path).unwrap())) {
        let LogMsg::ArrowMsg(store, arrow) = msg.expect("the file decodes") else { continue };
        if store.is_blueprint() {
            text += &format!("{}\n", Chunk::from_arrow_msg(&arrow).expect("a chunk"));
            stores.insert(format!("{store:?}"));
        }
    }
    (text, stores.len())
}

#[test]
fn the_recording_opens_to_the_chapters_layout() {
    let dir = tempfile::tempdir().unwrap();
    let out = mpc(dir.path(), &["--steps", "5", "--samples", "4"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (text, stores) = blueprint_text(&dir.path().join("outputs/ch3.9-mpc/mpc.rrd"));
    assert_eq!(stores, 1, "one layout");
    for view in [
        "progress: MPC vs random vs threshold",
        "action",
        "realised cost",
        "scene (x-z): cart, pole, sampled and best plans",
        "scene 3-D",
        "summary",
    ] {
        assert!(text.contains(view), "no view named `{view}` in the blueprint:\n{text}");
    }
    for class in ["TimeSeries", "TextDocument"] {
        assert!(text.contains(class), "no {class} view in the blueprint");
    }
    // the chart holds MPC, random and the threshold together: its origin is their parent
    assert!(text.contains("/plots/upright_cos"), "the chart's origin");

    let out = mpc(dir.path(), &["--task", "particle", "--steps", "5", "--samples", "4", "--rrd", "p.rrd"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (text, _) = blueprint_text(&dir.path().join("p.rrd"));
    assert!(text.contains("/plots/progress") && text.contains("summary") && text.contains("scene 3-D"), "{text}");
    assert!(!text.contains("scene (x-z)"), "the 2-D scene is the cartpole's");
}

#[test]
fn an_identifying_run_records_its_estimates_and_shows_them() {
    let dir = tempfile::tempdir().unwrap();
    let args =
        ["--model-error", "gear=0.5", "--identify", "gear", "--identify-every", "4", "--steps", "8", "--samples", "4"];
    let out = mpc(dir.path(), &args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let file = dir.path().join("outputs/ch3.9-mpc/mpc.rrd");
    assert_eq!(rows_per_entity(&file).get("/plots/estimate/gear").and_then(|r| r.get("step")), Some(&8));
    assert!(blueprint_text(&file).0.contains("identified factors"));
}

#[test]
fn another_tasks_scene_is_drawn_from_its_models_geoms() {
    let dir = tempfile::tempdir().unwrap();
    for (task, moving, fixed) in [
        ("particle", "/scene3d/bodies/ellipsoids", "/scene3d/world/boxes"), // point mass and goal; floor, walls, obstacle
        ("acrobot", "/scene3d/bodies/capsules", "/scene3d/world/cylinders"), // links; post
        ("double-cartpole", "/scene3d/bodies/capsules", "/scene3d/world/capsules"), // poles; rail
    ] {
        let rrd = format!("{task}.rrd");
        let out = mpc(dir.path(), &["--task", task, "--steps", "6", "--samples", "4", "--rrd", &rrd]);
        assert!(out.status.success(), "{task}: {}", String::from_utf8_lossy(&out.stderr));
        let rows = rows_per_entity(&dir.path().join(&rrd));
        assert_eq!(rows.get(moving).and_then(|r| r.get("step")), Some(&6), "{task}: {rows:?}");
        assert!(rows.get(fixed).is_some_and(|r| r.contains_key("static")), "{task}: {rows:?}");
        assert!(!rows.contains_key("/scene/cart"), "{task}: no cartpole scene");
    }
}

/// Each entity's mesh: its vertex and triangle counts, from the rows that carry them.
fn mesh_sizes(path: &Path) -> BTreeMap<String, (usize, usize)> {
    let mut sizes = BTreeMap::new();
    for msg in DecoderApp::decode_lazy(BufReader::new(File::open(path).unwrap())) {
        let LogMsg::ArrowMsg(store, arrow) = msg.expect("the file decodes") else { continue };
        if store.is_blueprint() {
            continue;
        }
        let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk");
        let vertices = Mesh3D::descriptor_vertex_positions().component;
        let triangles = Mesh3D::descriptor_triangle_indices().component;
        let n_vertices: usize = chunk.iter_component::<Position3D>(vertices).map(|row| row.len()).sum();
        let n_triangles: usize = chunk.iter_component::<TriangleIndices>(triangles).map(|row| row.len()).sum();
        if n_vertices + n_triangles > 0 {
            sizes.insert(chunk.entity_path().to_string(), (n_vertices, n_triangles));
        }
    }
    sizes
}

#[test]
fn a_models_meshes_are_drawn_from_its_own_vertices_and_move_with_their_geoms() {
    let dir = tempfile::tempdir().unwrap();
    let task = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/mesh_cart.toml");
    let out = mpc(dir.path(), &["--task-file", task, "--steps", "6", "--samples", "4", "--rrd", "cart.rrd"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let file = dir.path().join("cart.rrd");
    let (rows, sizes) = (rows_per_entity(&file), mesh_sizes(&file));
    // The hull (a box mesh) on the cart, the wedge on the world: each logged once, whole.
    assert_eq!(sizes.get("/scene3d/bodies/meshes/0"), Some(&(8, 12)), "{sizes:?}");
    assert_eq!(sizes.get("/scene3d/world/meshes/0"), Some(&(6, 8)), "{sizes:?}");
    assert_eq!(sizes.len(), 2, "{sizes:?}");
    // The hull moves with its geom every step; the wedge is placed once.
    let hull = &rows["/scene3d/bodies/meshes/0"];
    assert_eq!((hull.get("step"), hull.contains_key("static")), (Some(&6), true), "{rows:?}");
    assert_eq!(rows["/scene3d/world/meshes/0"].keys().collect::<Vec<_>>(), ["static"], "{rows:?}");
    // The floor is still a box; the cart's collision box (group 3) is hidden, as MuJoCo's viewer hides it.
    assert!(rows.contains_key("/scene3d/world/boxes"), "{rows:?}");
    assert!(!rows.contains_key("/scene3d/bodies/boxes"), "{rows:?}");
}

#[test]
fn the_built_in_robots_have_no_meshes_to_draw() {
    let dir = tempfile::tempdir().unwrap();
    let out = mpc(dir.path(), &["--task", "go1-stand", "--steps", "2", "--samples", "4", "--rrd", "go1.rrd"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rows = rows_per_entity(&dir.path().join("go1.rrd"));
    assert!(rows.keys().any(|e| e.starts_with("/scene3d/bodies/")), "{rows:?}");
    assert!(!rows.keys().any(|e| e.contains("/meshes")), "{rows:?}");
}

#[test]
fn the_default_recording_round_trips_through_rerun() {
    let dir = tempfile::tempdir().unwrap();
    let out = mpc(dir.path(), &["--seed", "0", "--method", "mppi", "--steps", "40", "--samples", "16"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let file = dir.path().join("outputs/ch3.9-mpc/mpc.rrd");
    let rows = rows_per_entity(&file);
    for entity in [
        "/plots/upright_cos/mpc",
        "/plots/upright_cos/random",
        "/plots/upright_cos/threshold",
        "/plots/cost",
        "/plots/action",
        "/scene/cart",
        "/scene/pole",
        "/scene/plans/sampled",
        "/scene/plans/best",
        "/scene3d/cart",
        "/scene3d/pole",
    ] {
        assert_eq!(rows.get(entity).and_then(|r| r.get("step")), Some(&40), "{entity}: {rows:?}");
    }
    assert!(rows["/summary"].contains_key("static"), "{rows:?}");
    // Only the control-step timeline: no wall-clock one that would differ between runs.
    assert!(rows.values().flat_map(|r| r.keys()).all(|k| k == "step" || k == "static"), "{rows:?}");
    let leftovers: Vec<_> =
        std::fs::read_dir(file.parent().unwrap()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(leftovers, ["mpc.rrd"], "no temporary file is left beside the recording");
}

#[test]
fn a_failed_run_leaves_no_recording_and_keeps_the_old_one() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("runs/old.rrd");
    std::fs::create_dir_all(target.parent().unwrap()).unwrap();
    std::fs::write(&target, b"previous recording").unwrap();
    let missing = dir.path().join("missing.xml");
    let out = mpc(dir.path(), &["--rrd", target.to_str().unwrap(), "--model", missing.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(std::fs::read(&target).unwrap(), b"previous recording");
    let names: Vec<_> = std::fs::read_dir(target.parent().unwrap()).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, ["old.rrd"], "no partial file");
    assert!(!dir.path().join("outputs").exists(), "--rrd moved the recording elsewhere");
}

#[test]
fn no_rrd_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = mpc(dir.path(), &["--no-rrd", "--steps", "5", "--samples", "4"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn a_viewer_that_is_not_there_is_a_clear_error_and_the_file_is_still_written() {
    let dir = tempfile::tempdir().unwrap();
    // a bad address fails before any work
    let out = mpc(dir.path(), &["--steps", "3", "--samples", "4", "--connect", "not-a-url"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot connect to the viewer at not-a-url"));
    assert!(!dir.path().join("outputs").exists(), "nothing was written");
    // nobody listening: the recording is still on disk, and the run says the viewer did not take it
    let t0 = std::time::Instant::now();
    let out = mpc(dir.path(), &["--steps", "3", "--samples", "4", "--connect", "rerun+http://127.0.0.1:1/proxy"]);
    assert!(t0.elapsed() < std::time::Duration::from_secs(30), "it gave up in bounded time");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("did not take the recording"), "{err}");
    assert!(dir.path().join("outputs/ch3.9-mpc/mpc.rrd").is_file(), "the file is not lost: {err}");
    // no viewer to start: one clear error before any work
    let out = Command::new(env!("CARGO_BIN_EXE_mpc"))
        .current_dir(dir.path())
        .env("PATH", "/nonexistent")
        .args(["--steps", "3", "--samples", "4", "--no-rrd", "--spawn"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("cannot start a viewer"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
