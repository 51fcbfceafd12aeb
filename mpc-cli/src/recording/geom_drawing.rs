//! Logs a [`crate::model_scene`] to Rerun: each kind of primitive as one entity with
//! one instance per geom, under `scene3d/world/...` (static) or `scene3d/bodies/...`
//! (every step).

use rerun::components::FillMode;
use rerun::{Boxes3D, Capsules3D, Color, Cylinders3D, Ellipsoids3D, Quaternion, RecordingStream};

use crate::model_scene::{primitive, z_axis, Pose, Primitive};
use mpc_core::Geom;

#[derive(Default)]
struct Batch {
    centers: Vec<[f32; 3]>,
    half_sizes: Vec<[f32; 3]>,
    radii: Vec<f32>,
    lengths: Vec<f32>,
    quats: Vec<Quaternion>,
    colors: Vec<Color>,
}

impl Batch {
    fn push(&mut self, center: [f64; 3], quat: [f64; 4], rgba: [f32; 4]) {
        self.centers.push(center.map(|c| c as f32));
        let [w, x, y, z] = quat.map(|q| q as f32);
        self.quats.push(Quaternion::from_xyzw([x, y, z, w]));
        let [r, g, b, a] = rgba.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8);
        self.colors.push(Color::from_unmultiplied_rgba(r, g, b, a));
    }
}

/// Logs `geoms` at `base` (`scene3d/world` or `scene3d/bodies`), statically or at the
/// current step.
pub fn log_geoms<'a>(
    rec: &RecordingStream,
    base: &str,
    geoms: impl IntoIterator<Item = (&'a Geom, Pose)>,
    is_static: bool,
) -> anyhow::Result<()> {
    let (mut boxes, mut ellipsoids, mut capsules, mut cylinders) =
        (Batch::default(), Batch::default(), Batch::default(), Batch::default());
    for (geom, (pos, quat)) in geoms {
        let Some(shape) = primitive(geom) else { continue };
        match shape {
            Primitive::Box(half) => {
                let b = &mut boxes;
                b.push(pos, quat, geom.rgba);
                b.half_sizes.push(half.map(|h| h as f32));
            }
            Primitive::Ellipsoid(half) => {
                let e = &mut ellipsoids;
                e.push(pos, quat, geom.rgba);
                e.half_sizes.push(half.map(|h| h as f32));
            }
            Primitive::Capsule(radius, half) => {
                // Rerun's capsule runs from its origin along +z: start it at one end.
                let axis = z_axis(quat);
                let start = std::array::from_fn(|k| pos[k] - half * axis[k]);
                let c = &mut capsules;
                c.push(start, quat, geom.rgba);
                c.radii.push(radius as f32);
                c.lengths.push(2.0 * half as f32);
            }
            Primitive::Cylinder(radius, half) => {
                let c = &mut cylinders;
                c.push(pos, quat, geom.rgba);
                c.radii.push(radius as f32);
                c.lengths.push(2.0 * half as f32);
            }
        }
    }
    let log = |path: &str, archetype: &dyn rerun::AsComponents| {
        let path = format!("{base}/{path}");
        let logged = if is_static { rec.log_static(path, archetype) } else { rec.log(path, archetype) };
        logged.map_err(|e| anyhow::anyhow!("cannot write the recording: {e}"))
    };
    if !boxes.centers.is_empty() {
        log(
            "boxes",
            &Boxes3D::from_centers_and_half_sizes(boxes.centers, boxes.half_sizes)
                .with_quaternions(boxes.quats)
                .with_colors(boxes.colors)
                .with_fill_mode(FillMode::Solid),
        )?;
    }
    if !ellipsoids.centers.is_empty() {
        log(
            "ellipsoids",
            &Ellipsoids3D::from_centers_and_half_sizes(ellipsoids.centers, ellipsoids.half_sizes)
                .with_quaternions(ellipsoids.quats)
                .with_colors(ellipsoids.colors)
                .with_fill_mode(FillMode::Solid),
        )?;
    }
    if !capsules.centers.is_empty() {
        log(
            "capsules",
            &Capsules3D::from_lengths_and_radii(capsules.lengths, capsules.radii)
                .with_translations(capsules.centers)
                .with_quaternions(capsules.quats)
                .with_colors(capsules.colors)
                .with_fill_mode(FillMode::Solid),
        )?;
    }
    if !cylinders.centers.is_empty() {
        log(
            "cylinders",
            &Cylinders3D::from_lengths_and_radii(cylinders.lengths, cylinders.radii)
                .with_centers(cylinders.centers)
                .with_quaternions(cylinders.quats)
                .with_colors(cylinders.colors)
                .with_fill_mode(FillMode::Solid),
        )?;
    }
    Ok(())
}
