//! The receding-horizon handle for a real control loop: hand it the measured state, get
//! the action to apply now. It keeps the warm-started plan between calls.

use std::ops::Deref;

use ndarray::Array2;

use crate::engine::data::State;
use crate::engine::model::Model;
use crate::error::Result;
use crate::planner::config::PlannerConfig;
use crate::planner::noise::source::NoiseSource;
use crate::planner::observer::Observer;
use crate::planner::plan::plan;
use crate::planner::sim::Sim;
use crate::planner::warm::Plan;
use crate::planner::warm::WarmStart;
use crate::task::step::clipped;
use crate::task::task_trait::Task;

/// Model-predictive control over `sim` for `task`.
///
/// ```
/// use mpc_core::{Cartpole, Controller, Data, PlannerConfig, SeededNoise, Sim, Task, TaskName};
/// let model = TaskName::Cartpole.model()?;
/// let task = Cartpole::new(&model)?;
/// let mut sim = Sim::new(&model, 2)?;
/// let mut controller = Controller::new(&mut sim, &task, PlannerConfig::default(), SeededNoise::new(0))?;
/// let mut world = Data::new(&model)?; // stands in for the robot
/// task.reset(&mut world)?;
/// for _ in 0..120 {
///     let action = controller.act(&world.snapshot(), &mut ())?; // measured state in, action out
///     mpc_core::step_model(&mut world, &action, task.frame_skip())?;
/// }
/// assert!(task.upright_cos(&world) > 0.9);
/// # Ok::<(), mpc_core::Error>(())
/// ```
pub struct Controller<'a, M: Deref<Target = Model>, T, N> {
    sim: &'a mut Sim<M>,
    task: &'a T,
    config: PlannerConfig,
    noise: N,
    warm: WarmStart,
    last: Option<Plan>,
}

impl<M: Deref<Target = Model>, T, N> std::fmt::Debug for Controller<'_, M, T, N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Controller").field("config", &self.config).field("warm", &self.warm).finish()
    }
}

impl<'a, M, T, N> Controller<'a, M, T, N>
where
    M: Deref<Target = Model> + Send,
    T: Task + Sync,
    N: NoiseSource,
{
    /// A controller with an all-zero first plan; `Err` if the configuration is invalid.
    pub fn new(sim: &'a mut Sim<M>, task: &'a T, config: PlannerConfig, noise: N) -> Result<Self> {
        config.validate_for(sim.model().nu(), sim.model().nq())?;
        let warm = WarmStart::zeros(config.horizon, sim.model().nu());
        Ok(Controller { sim, task, config, noise, warm, last: None })
    }

    /// A controller that picks up where another left off: `warm` and `noise` from its
    /// [`Controller::into_parts`], planning now through `sim` (a re-estimated model, say).
    /// `Err` if the configuration is invalid or `warm` (its mean and any elites) is not `(H, nu)`.
    pub fn resume(sim: &'a mut Sim<M>, task: &'a T, config: PlannerConfig, noise: N, warm: WarmStart) -> Result<Self> {
        let mut controller = Controller::new(sim, task, config, noise)?;
        let (h, nu) = controller.warm.mean.dim();
        let (_, elite_h, elite_nu) = warm.elites.dim();
        if warm.mean.dim() != (h, nu) || (warm.elites.len_of(ndarray::Axis(0)) > 0 && (elite_h, elite_nu) != (h, nu)) {
            return Err(crate::error::Error::Shape(format!(
                "a warm start of {:?} (elites {:?}) for a controller of horizon {h} and {nu} actuators",
                warm.mean.dim(),
                warm.elites.dim()
            )));
        }
        controller.warm = warm;
        Ok(controller)
    }

    /// The warm start the next call would begin from, and the noise source, to carry
    /// into a [`Controller::resume`].
    pub fn into_parts(self) -> (WarmStart, N) {
        (self.warm, self.noise)
    }

    /// Plans from the measured `state` and returns the action to apply now (length nu,
    /// within the actuators' ranges). The plan, and any elites it kept, are then shifted
    /// one tick, with 0 appended, to warm-start the next call.
    pub fn act(&mut self, state: &State, observer: &mut dyn Observer) -> Result<Vec<f64>> {
        let planned = plan(self.sim, self.task, state, &self.warm, &self.config, &mut self.noise, observer)?;
        self.warm.mean.assign(&planned.mean);
        self.warm.elites = planned.elites.clone();
        let action = clipped(self.warm.mean.row(0), self.sim.model().ctrl_ranges());
        self.warm.shift();
        self.last = Some(planned);
        Ok(action)
    }

    /// The last plan call's result, before its shift.
    pub fn last_plan(&self) -> Option<&Plan> {
        self.last.as_ref()
    }

    /// The warm start the next call begins from, `(H, nu)`.
    pub fn mean(&self) -> &Array2<f64> {
        &self.warm.mean
    }

    /// The whole warm start of the next call: the mean and the kept elites, shifted.
    pub fn warm(&self) -> &WarmStart {
        &self.warm
    }

    /// `mj_step` calls made by the planner's model so far.
    pub fn mj_steps(&self) -> u64 {
        self.sim.mj_steps()
    }
}
