//! The planner's own physics flags (`--plan-timestep`, `--plan-cone`, `--plan-impratio`),
//! shared by every command that plays an episode and by `mpc bench`.

use mpc_core::PlanPhysics;

use super::ConeArg;

/// What the planner's copy of the model steps with, when it differs from the world's.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct PlanPhysicsArgs {
    /// The planner's own timestep, seconds, coarser than the world's, as MJPC's agent plans: a rollout's control step takes fewer, longer physics steps (it must divide the control period) [default: the task's; the world's].
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub plan_timestep: Option<f64>,
    /// The planner's friction cone (pyramidal is cheaper than the elliptic cone of Menagerie's robots) [default: the task's; the world's].
    #[arg(long, value_enum)]
    pub plan_cone: Option<ConeArg>,
    /// The planner's ratio of frictional to normal contact impedance, > 0 (lower is cheaper; Menagerie's Go1 has 100) [default: the task's; the world's].
    #[arg(long, value_name = "RATIO", allow_negative_numbers = true)]
    pub plan_impratio: Option<f64>,
}

impl PlanPhysicsArgs {
    /// The task's planning physics (a task file's `plan-*` keys) with the flags given over it.
    pub fn over(&self, task: PlanPhysics) -> PlanPhysics {
        PlanPhysics {
            timestep: self.plan_timestep.or(task.timestep),
            cone: self.plan_cone.map(Into::into).or(task.cone),
            impratio: self.plan_impratio.or(task.impratio),
        }
    }
}
