//! The 3-D scene of any model, drawn from its own geoms (shape, size, colour, pose) and
//! its own meshes, so a task or a user's model shows up in the recording without code of
//! its own. The cartpole keeps its chapter scene ([`crate::scene`]).

use mpc_core::{AnyTask, Data, Episode, Geom, GeomShape, Mesh, Model, Task};

/// The last visual group drawn: MuJoCo's viewer shows groups 0 to 2 and hides the rest,
/// where robot models keep their collision shapes (Menagerie puts them in group 3).
const LAST_DRAWN_GROUP: i32 = 2;

/// A geom's world pose: position and unit quaternion (w, x, y, z).
pub type Pose = ([f64; 3], [f64; 4]);

/// The geoms to draw, split into those fixed to the world and those that move.
#[derive(Debug, Clone)]
pub struct ModelScene {
    /// Geoms on the world body, with their one pose.
    pub fixed: Vec<(Geom, Pose)>,
    /// Geoms on moving bodies, and their indices in the model.
    pub moving: Vec<(Geom, usize)>,
    /// The model's meshes, as [`GeomShape::Mesh`] indexes them (none for most models).
    pub meshes: Vec<Mesh>,
}

impl ModelScene {
    /// Every geom of `model` that has a shape to draw and a group MuJoCo's viewer shows,
    /// posed at the task's start.
    pub fn new(model: &Model, task: &AnyTask) -> mpc_core::Result<Self> {
        let mut data = Data::new(model)?;
        task.reset(&mut data)?;
        let (mut fixed, mut moving) = (Vec::new(), Vec::new());
        for (i, geom) in model.geoms().into_iter().enumerate() {
            if geom.shape == GeomShape::Other || geom.rgba[3] == 0.0 || geom.group > LAST_DRAWN_GROUP {
                continue;
            }
            if geom.body == 0 {
                fixed.push((geom, data.geom_pose(i)));
            } else {
                moving.push((geom, i));
            }
        }
        let meshes = (0..model.nmesh()).map(|i| model.mesh(i)).collect();
        Ok(ModelScene { fixed, moving, meshes })
    }

    /// The scene of `episode`, with the moving geoms' poses at every step ([`Self::poses`])
    /// and each infinite plane (MuJoCo's size 0) drawn as a square that holds every pose
    /// with the model's extent to spare: wide enough for where the robot goes, and small
    /// enough that the viewer's camera, which frames the whole scene, frames the robot.
    pub fn recorded(model: &Model, task: &AnyTask, episode: &Episode) -> mpc_core::Result<(Self, Vec<Vec<Pose>>)> {
        let mut scene = Self::new(model, task)?;
        let poses = scene.poses(model, task, episode)?;
        for (plane, ([px, py, _], _)) in scene.fixed.iter_mut() {
            if plane.shape != GeomShape::Plane {
                continue;
            }
            let (px, py) = (*px, *py);
            let reach = poses.iter().flatten().map(|([x, y, _], _)| (x - px).abs().max((y - py).abs()));
            let half = model.extent() + reach.fold(0.0, f64::max);
            plane.size[..2].iter_mut().filter(|h| **h <= 0.0).for_each(|h| *h = half);
        }
        Ok((scene, poses))
    }

    /// The moving geoms' poses in each realised state of `episode`: its positions and
    /// velocities at the time they were reached, with whatever the task moves itself
    /// (a mocap goal) where it is at that time.
    pub fn poses(&self, model: &Model, task: &AnyTask, episode: &Episode) -> mpc_core::Result<Vec<Vec<Pose>>> {
        let mut data = Data::new(model)?;
        task.reset(&mut data)?;
        let mut state = data.snapshot();
        let control_dt = model.timestep() * task.frame_skip() as f64;
        let mut all = Vec::with_capacity(episode.steps.len());
        for (t, step) in episode.steps.iter().enumerate() {
            state.time = (t + 1) as f64 * control_dt;
            state.qpos.clone_from(&step.qpos);
            state.qvel.clone_from(&step.qvel);
            data.restore(&state)?;
            task.before_step(&mut data);
            data.forward()?;
            all.push(self.moving.iter().map(|&(_, i)| data.geom_pose(i)).collect());
        }
        Ok(all)
    }
}

/// What a geom is drawn as: its shape's own primitive, sized from MuJoCo's `size`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Primitive {
    /// A box with these half-sizes (a plane is a thin box).
    Box([f64; 3]),
    /// An ellipsoid with these semi-axes (a sphere has three equal ones).
    Ellipsoid([f64; 3]),
    /// A capsule along local z: radius, half-length.
    Capsule(f64, f64),
    /// A cylinder along local z: radius, half-length.
    Cylinder(f64, f64),
}

/// `geom`'s primitive; `None` for a mesh (drawn from its vertices) or a shape that is not drawn.
pub fn primitive(geom: &Geom) -> Option<Primitive> {
    let [a, b, c] = geom.size;
    Some(match geom.shape {
        GeomShape::Plane => Primitive::Box([a, b, 0.001]),
        GeomShape::Box => Primitive::Box([a, b, c]),
        GeomShape::Sphere => Primitive::Ellipsoid([a, a, a]),
        GeomShape::Ellipsoid => Primitive::Ellipsoid([a, b, c]),
        GeomShape::Capsule => Primitive::Capsule(a, b),
        GeomShape::Cylinder => Primitive::Cylinder(a, b),
        GeomShape::Mesh(_) | GeomShape::Other => return None,
    })
}

/// The local z axis of a rotation given as a unit quaternion (w, x, y, z).
pub fn z_axis([w, x, y, z]: [f64; 4]) -> [f64; 3] {
    [2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn z_axis_of_the_identity_and_of_a_quarter_turn_about_y() {
        assert_eq!(z_axis([1.0, 0.0, 0.0, 0.0]), [0.0, 0.0, 1.0]);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let [x, y, z] = z_axis([h, 0.0, h, 0.0]); // z turned onto +x
        assert!((x - 1.0).abs() < 1e-12 && y.abs() < 1e-12 && z.abs() < 1e-12, "{x} {y} {z}");
    }
}
