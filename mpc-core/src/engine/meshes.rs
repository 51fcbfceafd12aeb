//! The model's meshes as pictures need them: each one's vertices and triangles as MuJoCo
//! compiled them (scaled, and in the frame of every geom that uses the mesh, so a geom's
//! pose places them). The fields read here have one layout in 2.2.2, 3.x and 4.x; the
//! normals do not (per vertex in 2.2.2, indexed per face corner from 3.0), so a picture
//! computes its own.

use mujoco_sys as sys;

use super::ffi::{count, slice_or_empty};
use super::model::Model;

/// One mesh of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Its name, if it has one.
    pub name: Option<String>,
    /// Its vertices, in the mesh's (the geom's) frame, metres.
    pub vertices: Vec<[f32; 3]>,
    /// Its triangles, three indices into `vertices` each, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

impl Model {
    /// Number of meshes.
    pub fn nmesh(&self) -> usize {
        count(self.raw().nmesh)
    }

    /// Mesh `i` (a geom's [`crate::GeomShape::Mesh`] names it).
    ///
    /// # Panics
    /// If `i` is not a mesh of the model.
    pub fn mesh(&self, i: usize) -> Mesh {
        let raw = self.raw();
        let n = raw.nmesh;
        assert!(i < self.nmesh(), "mesh {i} out of range ({} of them)", self.nmesh());
        let vert_start = count(self.int_slice(raw.mesh_vertadr, n)[i]);
        let vert_num = count(self.int_slice(raw.mesh_vertnum, n)[i]);
        let face_start = count(self.int_slice(raw.mesh_faceadr, n)[i]);
        let face_num = count(self.int_slice(raw.mesh_facenum, n)[i]);
        // SAFETY: mesh_vert holds 3 x nmeshvert floats, allocated with the model.
        let all_verts = unsafe { slice_or_empty(raw.mesh_vert, 3 * count(raw.nmeshvert)) };
        let all_faces = self.int_slice(raw.mesh_face, 3 * raw.nmeshface);
        let verts = &all_verts[3 * vert_start..3 * (vert_start + vert_num)];
        let faces = &all_faces[3 * face_start..3 * (face_start + face_num)];
        Mesh {
            name: self.id_to_name(sys::mjOBJ_MESH, i),
            vertices: verts.chunks_exact(3).map(|v| [v[0], v[1], v[2]]).collect(),
            // A face's indices count from the mesh's first vertex; the compiler checked
            // each against the mesh's vertex count.
            triangles: faces.chunks_exact(3).map(|f| [f[0], f[1], f[2]].map(|k| count(k) as u32)).collect(),
        }
    }
}
