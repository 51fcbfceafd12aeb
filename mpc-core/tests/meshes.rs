//! A model's meshes read through the engine, on whichever MuJoCo the suite runs on (2.2.2,
//! 3.17.0, 4.0.1): the vertices and triangles MuJoCo compiled, and the geoms that use them.

use mpc_core::{GeomShape, Model};

const CART: &str = include_str!("../../mpc-cli/tests/data/mesh_cart.xml");

#[test]
fn an_inline_mesh_reads_back_with_its_vertices_and_triangles() {
    let model = Model::from_xml_str("mesh_cart.xml", CART).unwrap();
    assert_eq!(model.nmesh(), 2);
    let (hull, wedge) = (model.mesh(0), model.mesh(1));
    assert_eq!((hull.name.as_deref(), hull.vertices.len(), hull.triangles.len()), (Some("hull"), 8, 12));
    assert_eq!((wedge.name.as_deref(), wedge.vertices.len(), wedge.triangles.len()), (Some("wedge"), 6, 8));
    for mesh in [&hull, &wedge] {
        assert!(mesh.triangles.iter().flatten().all(|&k| (k as usize) < mesh.vertices.len()), "{mesh:?}");
    }
    // MuJoCo moves a mesh to its own frame (centred, maybe turned onto its principal
    // axes): the hull's extents are the box's 0.2 x 0.1 x 0.06 m in some order.
    let mut extents: Vec<f32> = (0..3)
        .map(|d| {
            let along = hull.vertices.iter().map(|v| v[d]);
            along.clone().fold(f32::MIN, f32::max) - along.fold(f32::MAX, f32::min)
        })
        .collect();
    extents.sort_by(f32::total_cmp);
    for (got, want) in extents.iter().zip([0.06, 0.1, 0.2]) {
        assert!((got - want).abs() < 1e-5, "{extents:?}");
    }
}

#[test]
fn a_mesh_geom_names_its_mesh_and_a_geom_its_group() {
    let model = Model::from_xml_str("mesh_cart.xml", CART).unwrap();
    let geoms = model.geoms();
    let shape = |name: &str| geoms.iter().find(|g| g.name.as_deref() == Some(name)).unwrap();
    assert_eq!(shape("hull").shape, GeomShape::Mesh(0));
    assert_eq!(shape("ramp").shape, GeomShape::Mesh(1));
    assert_eq!((shape("floor").shape, shape("floor").group), (GeomShape::Plane, 0));
    assert_eq!((shape("collision").shape, shape("collision").group), (GeomShape::Box, 3));
}

#[test]
#[should_panic(expected = "mesh 2 out of range")]
fn a_mesh_the_model_does_not_have_is_a_panic() {
    Model::from_xml_str("mesh_cart.xml", CART).unwrap().mesh(2);
}

/// Materials colour geoms as MuJoCo's own viewer colours them: Menagerie's robots give
/// their visual meshes a material and no `rgba` of their own. Checked on every MuJoCo the
/// suite runs, whose materials keep their texture ids in two layouts.
#[test]
fn a_geom_takes_its_materials_colour_unless_it_sets_its_own() {
    let xml = r#"<mujoco>
      <asset>
        <material name="dark" rgba="0.2 0.2 0.2 1"/>
        <texture name="grid" type="2d" builtin="checker" rgb1="1 1 1" rgb2="0 0 0" width="8" height="8"/>
        <material name="gridded" texture="grid" rgba="0.9 0.8 0.7 1"/>
      </asset>
      <worldbody>
        <geom name="plain" type="sphere" size="0.1"/>
        <geom name="own" type="sphere" size="0.1" rgba="1 0 0 1"/>
        <geom name="dressed" type="sphere" size="0.1" material="dark"/>
        <geom name="dressed but red" type="sphere" size="0.1" material="dark" rgba="1 0 0 1"/>
        <geom name="textured" type="sphere" size="0.1" material="gridded"/>
      </worldbody>
    </mujoco>"#;
    let model = Model::from_xml_str("materials.xml", xml).unwrap();
    let geoms = model.geoms();
    let rgba = |name: &str| geoms.iter().find(|g| g.name.as_deref() == Some(name)).unwrap().rgba;
    assert_eq!(rgba("plain"), [0.5, 0.5, 0.5, 1.0]);
    assert_eq!(rgba("own"), [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(rgba("dressed"), [0.2, 0.2, 0.2, 1.0]);
    assert_eq!(rgba("dressed but red"), [1.0, 0.0, 0.0, 1.0]);
    // Textures are not drawn: a textured material's geom keeps its own colour.
    assert_eq!(rgba("textured"), [0.5, 0.5, 0.5, 1.0]);
}
