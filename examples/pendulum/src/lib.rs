//! A user's own task over `mpc-core`: a pendulum swing-up on a torque-limited hinge.
//!
//! Nothing here is part of the core. The crate brings its own model
//! (`assets/pendulum.xml`: one hinge, one motor too weak to lift the pendulum directly),
//! its own [`Task`] with its own cost ([`Pendulum`]), and its own control loop
//! ([`swing_up`]), which drives [`mpc_core::Controller`] by hand: measure the world's
//! state, ask for an action, apply it, score the step.
//!
//! ```no_run
//! use mpc_core::{Model, PlannerConfig, Task};
//! use pendulum_swingup::{model_path, swing_up, Pendulum};
//! let model = Model::from_xml(model_path())?;
//! let task = Pendulum::new(&model)?;
//! let episode = swing_up(&model, &task, &PlannerConfig::default(), 200, 0, 1)?;
//! println!("{:?}", episode.metrics(task.success_threshold()));
//! # Ok::<(), mpc_core::Error>(())
//! ```
#![warn(missing_docs)]

use std::f64::consts::PI;
use std::ops::Deref;
use std::path::PathBuf;

use mpc_core::{
    advance_world, wrap_angle, Controller, Data, Episode, Error, Model, PlannerConfig, Result, SeededNoise, Sim, Task,
};

/// Physics steps per control step: 2 x 10 ms = 50 Hz control.
pub const FRAME_SKIP: usize = 2;

/// `cos` of the angle from upright at and above which the pendulum counts as up (~25.8 deg).
pub const UPRIGHT_COS: f64 = 0.9;

/// The name of the joint the task drives.
pub const HINGE: &str = "hinge";

/// The shipped model, `assets/pendulum.xml` of this workspace.
pub fn model_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/pendulum.xml")
}

/// Pendulum swing-up on a model with a hinge `hinge` (0 = hanging down, +-pi = upright),
/// driven by its first actuator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pendulum {
    /// The hinge angle's index in `qpos`.
    pub hinge: usize,
    /// The hinge's index in `qvel`.
    pub hinge_dof: usize,
}

impl Pendulum {
    /// Finds the hinge by name: [`Error::MissingJoint`] if the model has none,
    /// [`Error::NoActuator`] if nothing drives it.
    pub fn new(model: &Model) -> Result<Self> {
        let hinge = model.joint_qpos_index(HINGE)?;
        let hinge_dof = model.joint_dof_index(HINGE)?;
        if model.nu() == 0 {
            return Err(Error::NoActuator);
        }
        Ok(Pendulum { hinge, hinge_dof })
    }

    /// The angle from upright, wrapped to (-pi, pi]: 0 up, +-pi hanging down.
    pub fn angle_from_upright<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        wrap_angle(data.qpos()[self.hinge] - PI)
    }

    /// cos(angle from upright): +1 straight up, -1 hanging down.
    pub fn upright_cos<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        self.angle_from_upright(data).cos()
    }

    /// The hinge's angular velocity, rad/s.
    pub fn angular_velocity<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        data.qvel()[self.hinge_dof]
    }
}

impl Task for Pendulum {
    fn frame_skip(&self) -> usize {
        FRAME_SKIP
    }

    /// The model's rest pose: hanging straight down, at rest, motor off.
    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        data.reset()?;
        data.qpos_mut()[self.hinge] = 0.0;
        data.qvel_mut().fill(0.0);
        data.ctrl_mut().fill(0.0);
        data.forward()
    }

    /// Height first, then calm, then effort. The velocity weight is small because every
    /// pump needs speed: at 0.01 the swing-up comes 15-30 steps later, at 0 it still holds.
    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        let omega = self.angular_velocity(data);
        let effort: f64 = action.iter().map(|a| a * a).sum();
        (1.0 - self.upright_cos(data)) // 0 up, 2 down: the goal, and the only term that pays for height
            + 0.001 * omega * omega // prefer arriving at the top slowly to whirling through it
            + 0.001 * effort // mild: the torque limit, not this term, is what makes the task hard
    }

    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        self.upright_cos(data)
    }

    fn success_threshold(&self) -> f64 {
        UPRIGHT_COS
    }
}

/// One receding-horizon episode of `steps` control steps, with the loop written out:
/// reset a world, then at every step hand the controller the world's measured state,
/// apply the action it returns for one control period, and score the realised step.
/// The planner rolls through its own model (`threads` data of `model`); the noise is
/// seeded by `seed`.
pub fn swing_up(
    model: &Model,
    task: &Pendulum,
    config: &PlannerConfig,
    steps: usize,
    seed: u64,
    threads: usize,
) -> Result<Episode> {
    let mut world = Data::new(model)?; // stands in for the robot
    let mut sim = Sim::new(model, threads)?; // what the planner imagines with
    let mut controller = Controller::new(&mut sim, task, config.clone(), SeededNoise::new(seed))?;
    task.reset(&mut world)?;
    let mut records = Vec::with_capacity(steps);
    let mut diverged_rollouts = 0;
    for step in 0..steps {
        let action = controller.act(&world.snapshot(), &mut ())?; // measured state in, action out
        diverged_rollouts += controller.last_plan().map_or(0, |p| p.diverged);
        records.push(advance_world(&mut world, task, &action, step)?); // apply it, score it
    }
    Ok(Episode {
        steps: records,
        sim_mj_steps: controller.mj_steps(),
        env_mj_steps: world.mj_steps(),
        diverged_rollouts,
    })
}
