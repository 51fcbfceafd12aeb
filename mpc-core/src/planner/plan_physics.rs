//! The planner's physics, when it is cheaper than the world's: a coarser timestep, a
//! pyramidal friction cone, a lower `impratio`, set in the planner's copy of the model
//! only, as MJPC's agent plans (its `agent_timestep`). The world keeps its own model.
//!
//! A coarser timestep keeps the control period: each control step of a rollout takes
//! fewer, longer physics steps ([`PlanPhysics::frame_skip`], which [`Sim::with_frame_skip`]
//! takes). None of it is set by default, and then nothing changes.
//!
//! [`Sim::with_frame_skip`]: crate::planner::sim::Sim::with_frame_skip

use std::ops::Deref;

use crate::engine::model::Model;
use crate::engine::options::Cone;
use crate::error::{Error, Result};
use crate::planner::settings::read::{self, ReadSettings};
use crate::planner::sim::Sim;

/// What the planner's copy of the model changes from the world's; `None` keeps the world's.
/// A task file's `plan-*` keys, and the CLI's `--plan-*` flags, as [`PlannerSettings`] is.
///
/// [`PlannerSettings`]: crate::planner::settings::PlannerSettings
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(deny_unknown_fields)]
pub struct PlanPhysics {
    /// The planner's own timestep, seconds, coarser than the world's, as MJPC's agent plans: a rollout's control step takes fewer, longer physics steps (it must divide the control period) [default: the task's; the world's].
    #[cfg_attr(
        feature = "clap",
        arg(id = "plan_timestep", long = "plan-timestep", value_name = "SECONDS", allow_negative_numbers = true)
    )]
    #[serde(rename = "plan-timestep", default, deserialize_with = "read::positive")]
    pub timestep: Option<f64>,
    /// The planner's friction cone (pyramidal is cheaper than the elliptic cone of Menagerie's robots) [default: the task's; the world's].
    #[cfg_attr(feature = "clap", arg(id = "plan_cone", long = "plan-cone", value_name = "PLAN_CONE", value_enum))]
    #[serde(rename = "plan-cone", default, deserialize_with = "read::named")]
    pub cone: Option<Cone>,
    /// The planner's ratio of frictional to normal contact impedance, > 0 (lower is cheaper; Menagerie's Go1 has 100) [default: the task's; the world's].
    #[cfg_attr(
        feature = "clap",
        arg(id = "plan_impratio", long = "plan-impratio", value_name = "RATIO", allow_negative_numbers = true)
    )]
    #[serde(rename = "plan-impratio", default, deserialize_with = "read::positive")]
    pub impratio: Option<f64>,
}

impl ReadSettings for PlanPhysics {}

impl PlanPhysics {
    /// These changes over `base`'s (a task's own): each one given here wins.
    pub fn or(self, base: PlanPhysics) -> PlanPhysics {
        PlanPhysics {
            timestep: self.timestep.or(base.timestep),
            cone: self.cone.or(base.cone),
            impratio: self.impratio.or(base.impratio),
        }
    }

    /// Whether it changes nothing.
    pub fn is_none(&self) -> bool {
        *self == PlanPhysics::default()
    }

    /// Applies it to `model`, the planner's copy.
    pub fn apply(&self, model: &mut Model) -> Result<()> {
        if let Some(timestep) = self.timestep {
            model.set_timestep(timestep)?;
        }
        if let Some(cone) = self.cone {
            model.set_cone(cone);
        }
        if let Some(impratio) = self.impratio {
            model.set_impratio(impratio)?;
        }
        Ok(())
    }

    /// The planner's copy of `world` with it set, or none where it changes nothing (the
    /// planner then rolls through `world` itself).
    pub fn planner_copy(&self, world: &Model) -> Result<Option<Model>> {
        if self.is_none() {
            return Ok(None);
        }
        let mut copy = world.try_clone()?;
        self.apply(&mut copy)?;
        Ok(Some(copy))
    }

    /// The physics steps a control step takes in the planner's model: the world's
    /// control period (`world_timestep` x `frame_skip`) over the planner's timestep, a
    /// whole number; `frame_skip` itself without a timestep of its own.
    pub fn frame_skip(&self, world_timestep: f64, frame_skip: usize) -> Result<usize> {
        let Some(timestep) = self.timestep else { return Ok(frame_skip) };
        let period = world_timestep * frame_skip as f64;
        let steps = (period / timestep).round();
        if !(timestep.is_finite() && timestep > 0.0) || steps < 1.0 || (steps * timestep - period).abs() > 1e-9 * period
        {
            return Err(Error::InvalidConfig(format!(
                "the planning timestep {timestep} s does not divide the control period {period} s \
                 ({frame_skip} steps of {world_timestep} s)"
            )));
        }
        Ok(steps as usize)
    }

    /// `sim`, rolling through the planner's model, stepping this physics' control step:
    /// [`PlanPhysics::frame_skip`] physics steps where it sets a timestep of its own,
    /// else the task's `frame_skip` as it is. What both front ends plan through.
    pub fn retime<M: Deref<Target = Model>>(
        &self,
        sim: Sim<M>,
        world_timestep: f64,
        frame_skip: usize,
    ) -> Result<Sim<M>> {
        match self.timestep {
            None => Ok(sim),
            Some(_) => sim.with_frame_skip(self.frame_skip(world_timestep, frame_skip)?),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_coarser_timestep_takes_fewer_steps_of_the_same_period() {
        let coarse = PlanPhysics { timestep: Some(0.01), ..PlanPhysics::default() };
        assert_eq!(coarse.frame_skip(0.002, 10).unwrap(), 2);
        assert_eq!(coarse.frame_skip(0.01, 2).unwrap(), 2);
        assert_eq!(PlanPhysics::default().frame_skip(0.002, 10).unwrap(), 10);
        let err = PlanPhysics { timestep: Some(0.003), ..coarse }.frame_skip(0.002, 10).unwrap_err().to_string();
        assert!(err.contains("does not divide the control period 0.02 s"), "{err}");
        assert!(PlanPhysics { timestep: Some(0.05), ..coarse }.frame_skip(0.002, 10).is_err());
        assert!(PlanPhysics { timestep: Some(-0.01), ..coarse }.frame_skip(0.002, 10).is_err());
    }
}
