//! A model's meshes read through the engine, on whichever MuJoCo the suite runs on (2.2.2,
//! 3.17.0, 4.0.1): the vertices and triangles MuJoCo compiled, and the geoms that use them.

use mpc_core::{GeomShape, Model};

const CART: &str = include_str!("../mpc-cli/tests/data/mesh_cart.xml");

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
