//! Logs a [`crate::model_scene`]'s mesh geoms to Rerun: each one a `Mesh3D` from the
//! model's own vertices and triangles, logged once as static data at
//! `scene3d/world/meshes/K` (geoms on the world) or `scene3d/bodies/meshes/K` (geoms that
//! move, K counting them in the model's order), and placed by a `Transform3D` with the
//! geom's pose: once for the world's, every step for the bodies'.

use rerun::datatypes::Rgba32;
use rerun::{Mesh3D, Quaternion, RecordingStream, Transform3D};

use crate::model_scene::Pose;
use mpc_core::{Geom, GeomShape, Mesh};

/// The entity path of the `k`th mesh geom under `base`.
pub fn mesh_path(base: &str, k: usize) -> String {
    format!("{base}/meshes/{k}")
}

/// Logs the mesh geoms among `geoms` at `base` as static meshes; `meshes` are the model's,
/// indexed as [`GeomShape::Mesh`] names them.
pub fn log_meshes<'a>(
    rec: &RecordingStream,
    base: &str,
    geoms: impl IntoIterator<Item = &'a Geom>,
    meshes: &[Mesh],
) -> anyhow::Result<()> {
    let drawn = geoms.into_iter().filter_map(|g| mesh_of(g, meshes).map(|m| (g, m)));
    for (k, (geom, mesh)) in drawn.enumerate() {
        let [r, g, b, a] = geom.rgba.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8);
        let archetype = Mesh3D::new(mesh.vertices.iter().copied())
            .with_triangle_indices(mesh.triangles.iter().copied())
            .with_vertex_normals(vertex_normals(mesh))
            .with_albedo_factor(Rgba32::from_unmultiplied_rgba(r, g, b, a));
        rec.log_static(mesh_path(base, k), &archetype)
            .map_err(|e| anyhow::anyhow!("cannot write the recording: {e}"))?;
    }
    Ok(())
}

/// Places the mesh geoms among `geoms` at `base` at their poses, statically or at the
/// current step.
pub fn log_mesh_poses<'a>(
    rec: &RecordingStream,
    base: &str,
    geoms: impl IntoIterator<Item = (&'a Geom, Pose)>,
    is_static: bool,
) -> anyhow::Result<()> {
    let posed = geoms.into_iter().filter(|(g, _)| matches!(g.shape, GeomShape::Mesh(_)));
    for (k, (_, (pos, quat))) in posed.enumerate() {
        let [w, x, y, z] = quat.map(|q| q as f32);
        let transform =
            Transform3D::from_translation_rotation(pos.map(|p| p as f32), Quaternion::from_xyzw([x, y, z, w]));
        let path = mesh_path(base, k);
        let logged = if is_static { rec.log_static(path, &transform) } else { rec.log(path, &transform) };
        logged.map_err(|e| anyhow::anyhow!("cannot write the recording: {e}"))?;
    }
    Ok(())
}

fn mesh_of<'m>(geom: &Geom, meshes: &'m [Mesh]) -> Option<&'m Mesh> {
    match geom.shape {
        GeomShape::Mesh(id) => meshes.get(id),
        _ => None,
    }
}

/// Each vertex's normal: the area-weighted mean of its triangles' normals, so the viewer
/// shades the mesh (MuJoCo's own normals are laid out differently in 2.2.2 and 3.x).
fn vertex_normals(mesh: &Mesh) -> Vec<[f32; 3]> {
    let mut normals = vec![[0.0f32; 3]; mesh.vertices.len()];
    for triangle in &mesh.triangles {
        let [a, b, c] = triangle.map(|k| mesh.vertices[k as usize]);
        let (u, v) = (sub(b, a), sub(c, a));
        // The cross product's length is twice the triangle's area: the weight.
        let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        for &k in triangle {
            let sum = &mut normals[k as usize];
            *sum = std::array::from_fn(|d| sum[d] + n[d]);
        }
    }
    for n in &mut normals {
        let length = n.iter().map(|c| c * c).sum::<f32>().sqrt();
        if length > 0.0 {
            *n = n.map(|c| c / length);
        }
    }
    normals
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    std::array::from_fn(|d| a[d] - b[d])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tetrahedron_corner_s_normal_points_away_from_the_opposite_faces() {
        // The corner at the origin, with outward (counter-clockwise) faces.
        let mesh = Mesh {
            name: None,
            vertices: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        };
        let normals = vertex_normals(&mesh);
        let third = -(1.0f32 / 3.0).sqrt();
        for (got, want) in normals[0].iter().zip([third; 3]) {
            assert!((got - want).abs() < 1e-6, "{:?}", normals[0]);
        }
        for n in &normals {
            assert!((n.iter().map(|c| c * c).sum::<f32>() - 1.0).abs() < 1e-6, "{n:?}");
        }
    }
}
