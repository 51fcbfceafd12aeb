//! The model's geoms as pictures need them: each one's shape, size, colour and body, and
//! its pose in a state. A recording draws any model from these without knowing it.

use std::ops::Deref;

use mujoco_sys as sys;

use super::data::Data;
use super::ffi::slice_or_empty;
use super::model::Model;

/// A geom's shape, as MuJoCo names it (`size` means what MuJoCo says it means for each).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GeomShape {
    /// A plane: `size[0..2]` half-extents (0 means infinite), normal along local z.
    Plane,
    /// A sphere: `size[0]` radius.
    Sphere,
    /// A capsule along local z: `size[0]` radius, `size[1]` half-length of the cylinder part.
    Capsule,
    /// An ellipsoid: `size` the three semi-axes.
    Ellipsoid,
    /// A cylinder along local z: `size[0]` radius, `size[1]` half-length.
    Cylinder,
    /// A box: `size` the three half-sizes.
    Box,
    /// A mesh: the model's mesh with this index ([`Model::mesh`]), placed by the geom's pose.
    Mesh(usize),
    /// A height field or anything else (not drawn from its size).
    Other,
}

/// One geom of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Geom {
    /// Its name, if it has one.
    pub name: Option<String>,
    /// Its shape.
    pub shape: GeomShape,
    /// Its size parameters (see [`GeomShape`]).
    pub size: [f64; 3],
    /// Its colour, red, green, blue and alpha in [0, 1], as MuJoCo's own viewer picks it:
    /// its material's colour when it has a material and leaves its own `rgba` at the
    /// default (0.5, 0.5, 0.5, 1), else its own. Textures are not drawn, so a geom whose
    /// material has a texture (a checkered floor) keeps its own colour.
    pub rgba: [f32; 4],
    /// The body it is fixed to; 0 is the world (the geom never moves).
    pub body: usize,
    /// Its visual group (0 unless the model says; MuJoCo's viewer shows 0, 1 and 2).
    pub group: i32,
}

impl Model {
    /// Number of geoms.
    pub fn ngeom(&self) -> usize {
        self.raw().ngeom as usize
    }

    /// Every geom, in the model's order (the index is the one [`Data::geom_pose`] takes).
    pub fn geoms(&self) -> Vec<Geom> {
        let n = self.raw().ngeom;
        let kinds = self.int_slice(self.raw().geom_type, n);
        let bodies = self.int_slice(self.raw().geom_bodyid, n);
        let data_ids = self.int_slice(self.raw().geom_dataid, n);
        let groups = self.int_slice(self.raw().geom_group, n);
        let sizes = self.num_slice(self.raw().geom_size, 3 * n);
        let materials = self.int_slice(self.raw().geom_matid, n);
        let untextured = |m: usize| !self.material_has_texture(m);
        // SAFETY: geom_rgba holds 4 x ngeom floats and mat_rgba 4 x nmat, allocated with the model.
        let (rgba, material_rgba) = unsafe {
            (
                slice_or_empty(self.raw().geom_rgba, 4 * n as usize),
                slice_or_empty(self.raw().mat_rgba, 4 * self.raw().nmat as usize),
            )
        };
        (0..n as usize)
            .map(|i| Geom {
                name: self.id_to_name(sys::mjOBJ_GEOM, i),
                shape: shape_of(kinds[i], data_ids[i]),
                size: std::array::from_fn(|k| sizes[3 * i + k]),
                rgba: shown_rgba(&rgba[4 * i..4 * i + 4], materials[i], material_rgba, untextured),
                body: bodies[i] as usize,
                group: groups[i],
            })
            .collect()
    }

    /// Whether material `m` has a texture (of any role, on 3.x and 4.x).
    fn material_has_texture(&self, m: usize) -> bool {
        let n = self.raw().nmat as usize;
        assert!(m < n, "material {m} out of range ({n} of them)");
        // SAFETY: m is a material of this model, which outlives the call; the shim reads
        // only that material's texture ids.
        unsafe { sys::mjshim_material_has_texture(self.raw(), m as i32) != 0 }
    }
}

/// MuJoCo's viewer's rule (`setMaterial` in its visualizer): the geom's own colour when it
/// differs from the default or it has no material, else the material's; here also its own
/// when the material has a texture, which is not drawn.
fn shown_rgba(own: &[f32], material: i32, material_rgba: &[f32], untextured: impl Fn(usize) -> bool) -> [f32; 4] {
    let own: [f32; 4] = std::array::from_fn(|k| own[k]);
    match usize::try_from(material) {
        Ok(m) if own == DEFAULT_GEOM_RGBA && untextured(m) => std::array::from_fn(|k| material_rgba[4 * m + k]),
        _ => own,
    }
}

/// A geom's `rgba` when its MJCF sets none.
const DEFAULT_GEOM_RGBA: [f32; 4] = [0.5, 0.5, 0.5, 1.0];

fn shape_of(kind: i32, data_id: i32) -> GeomShape {
    match kind as sys::mjtGeom {
        sys::mjGEOM_MESH => usize::try_from(data_id).map_or(GeomShape::Other, GeomShape::Mesh),
        sys::mjGEOM_PLANE => GeomShape::Plane,
        sys::mjGEOM_SPHERE => GeomShape::Sphere,
        sys::mjGEOM_CAPSULE => GeomShape::Capsule,
        sys::mjGEOM_ELLIPSOID => GeomShape::Ellipsoid,
        sys::mjGEOM_CYLINDER => GeomShape::Cylinder,
        sys::mjGEOM_BOX => GeomShape::Box,
        _ => GeomShape::Other,
    }
}

impl<M: Deref<Target = Model>> Data<M> {
    /// Geom `i`'s world position and orientation (a unit quaternion w, x, y, z), as of
    /// the last step or forward.
    ///
    /// # Panics
    /// If `i` is not a geom of the model.
    pub fn geom_pose(&self, i: usize) -> ([f64; 3], [f64; 4]) {
        let n = self.model().ngeom();
        assert!(i < n, "geom {i} out of range ({n} of them)");
        // SAFETY: geom_xpos and geom_xmat hold 3 and 9 x ngeom numbers, allocated with the data.
        let (pos, mat) =
            unsafe { (slice_or_empty(self.raw().geom_xpos, 3 * n), slice_or_empty(self.raw().geom_xmat, 9 * n)) };
        let mut quat = [0.0; 4];
        // SAFETY: quat has room for 4 numbers and mat[9 i..] for the 9 MuJoCo reads.
        unsafe { sys::mju_mat2Quat(quat.as_mut_ptr(), mat[9 * i..9 * i + 9].as_ptr()) };
        (std::array::from_fn(|k| pos[3 * i + k]), quat)
    }
}
