//! The cartpole's geometry for pictures: where the cart and the pole tip are.

use mpc_core::{AnyTask, BuiltinTask, Cartpole, Data, Model};

/// Maps `qpos` to the cart and pole-tip positions in the x-z plane (z up).
#[derive(Debug, Clone, Copy)]
pub struct Scene {
    pub task: Cartpole,
    /// Hinge to tip, m: the `tip` site's height with the pole upright, else 1 m.
    pub pole_length: f64,
}

impl Scene {
    /// The cartpole's scene; the other tasks have none yet (their recordings carry the plots).
    pub fn of(model: &Model, task: &AnyTask) -> mpc_core::Result<Option<Self>> {
        match task {
            AnyTask::Builtin(BuiltinTask::Cartpole(cartpole)) => Scene::new(model, *cartpole).map(Some),
            _ => Ok(None),
        }
    }

    pub fn new(model: &Model, task: Cartpole) -> mpc_core::Result<Self> {
        let mut data = Data::new(model)?;
        data.forward()?; // qpos0: cart centred, pole straight up
        let pole_length = model.site_index("tip").and_then(|i| data.site_xpos(i)).map_or(1.0, |p| p[2]);
        Ok(Scene { task, pole_length })
    }

    /// Cart position along the rail.
    pub fn cart_x(&self, qpos: &[f64]) -> f64 {
        qpos[self.task.slider]
    }

    /// Pole tip `(x, z)`: the hinge turns the pole about y, so angle 0 points up (+z)
    /// and a positive angle leans it toward +x.
    pub fn tip(&self, qpos: &[f64]) -> [f64; 2] {
        let (x, theta) = (qpos[self.task.slider], qpos[self.task.hinge]);
        [x + self.pole_length * theta.sin(), self.pole_length * theta.cos()]
    }
}
