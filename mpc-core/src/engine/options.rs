//! The physics options of a [`Model`] that a planner's copy may change: the timestep,
//! the friction cone and the contact impedance ratio (MuJoCo's `mjOption`).
//!
//! A coarser timestep and a pyramidal cone at a low `impratio` make each rollout cheaper
//! at the price of a model further from the world's; MJPC's agent plans that way.

use mujoco_sys as sys;

use super::model::Model;
use crate::error::{Error, Result};

/// MuJoCo's friction cone (`opt.cone`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, strum::IntoStaticStr, strum::VariantArray)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[strum(serialize_all = "kebab-case")]
pub enum Cone {
    /// Pyramidal: cheaper, the contact forces a little less exact.
    Pyramidal,
    /// Elliptic: what Menagerie's robots use.
    Elliptic,
}

impl Cone {
    /// The name the CLI and task files use: `pyramidal` or `elliptic`.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

impl std::str::FromStr for Cone {
    type Err = Error;
    fn from_str(s: &str) -> Result<Cone> {
        crate::named::parse_named(s, "friction cone")
    }
}

impl Model {
    /// The friction cone its contacts use.
    pub fn cone(&self) -> Cone {
        if i64::from(self.raw().opt.cone) == i64::from(sys::mjCONE_ELLIPTIC) {
            Cone::Elliptic
        } else {
            Cone::Pyramidal
        }
    }

    /// The ratio of frictional to normal contact impedance.
    pub fn impratio(&self) -> f64 {
        self.raw().opt.impratio
    }

    /// Sets the physics timestep, seconds (finite and > 0). Exclusive access (`&mut
    /// self`) means no data is stepping meanwhile.
    pub fn set_timestep(&mut self, timestep: f64) -> Result<()> {
        if !(timestep.is_finite() && timestep > 0.0) {
            return Err(Error::InvalidConfig(format!("a timestep must be finite and > 0, got {timestep}")));
        }
        // SAFETY: the pointer is valid for the model's lifetime; `&mut self` makes this
        // the only access, and no data is mid-step.
        unsafe { (*self.ptr.as_ptr()).opt.timestep = timestep };
        Ok(())
    }

    /// Sets the friction cone.
    pub fn set_cone(&mut self, cone: Cone) {
        let value = match cone {
            Cone::Pyramidal => sys::mjCONE_PYRAMIDAL,
            Cone::Elliptic => sys::mjCONE_ELLIPTIC,
        };
        // SAFETY: as in set_timestep; the value is one of MuJoCo's own cone constants.
        unsafe { (*self.ptr.as_ptr()).opt.cone = value as _ };
    }

    /// Sets the ratio of frictional to normal contact impedance (finite and > 0).
    pub fn set_impratio(&mut self, impratio: f64) -> Result<()> {
        if !(impratio.is_finite() && impratio > 0.0) {
            return Err(Error::InvalidConfig(format!("impratio must be finite and > 0, got {impratio}")));
        }
        // SAFETY: as in set_timestep.
        unsafe { (*self.ptr.as_ptr()).opt.impratio = impratio };
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BOX: &str = r#"<mujoco><option timestep="0.002" cone="elliptic" impratio="100"/>
        <worldbody><geom type="plane" size="1 1 .1"/>
        <body pos="0 0 .2"><freejoint/><geom type="box" size=".1 .1 .1"/></body></worldbody></mujoco>"#;

    #[test]
    fn the_options_are_read_and_set_in_a_copy_only() {
        let world = Model::from_xml_str("box.xml", BOX).unwrap();
        assert_eq!((world.timestep(), world.cone(), world.impratio()), (0.002, Cone::Elliptic, 100.0));
        let mut plan = world.try_clone().unwrap();
        plan.set_timestep(0.01).unwrap();
        plan.set_cone(Cone::Pyramidal);
        plan.set_impratio(1.0).unwrap();
        assert_eq!((plan.timestep(), plan.cone(), plan.impratio()), (0.01, Cone::Pyramidal, 1.0));
        assert_eq!((world.timestep(), world.cone(), world.impratio()), (0.002, Cone::Elliptic, 100.0));
    }

    #[test]
    fn bad_options_are_refused() {
        let mut model = Model::from_xml_str("box.xml", BOX).unwrap();
        assert!(model.set_timestep(0.0).is_err());
        assert!(model.set_timestep(f64::NAN).is_err());
        assert!(model.set_impratio(0.0).is_err());
        assert!("round".parse::<Cone>().unwrap_err().to_string().contains("pyramidal or elliptic"));
        assert_eq!(model.timestep(), 0.002);
    }
}
