//! Positions live on a manifold: a ball or free joint keeps a unit quaternion, four
//! numbers for three degrees of freedom. Small moves and differences of `qpos` go
//! through MuJoCo's own maps between positions and velocities, so code that
//! differentiates through the model (the gradient step) works for any joint.

use mujoco_sys as sys;

use super::model::Model;
use crate::error::{Error, Result};

impl Model {
    /// Moves `qpos` (length nq) along `qvel` (length nv) for `dt` seconds, on the
    /// manifold (`mj_integratePos`): quaternions stay unit quaternions.
    pub fn integrate_pos(&self, qpos: &mut [f64], qvel: &[f64], dt: f64) -> Result<()> {
        self.check_lengths(qpos.len(), qvel.len())?;
        // SAFETY: the model is valid; qpos has nq and qvel nv elements (checked), which
        // is all mj_integratePos reads and writes; it raises no errors.
        unsafe { sys::mj_integratePos(self.ptr.as_ptr(), qpos.as_mut_ptr(), qvel.as_ptr(), dt) };
        Ok(())
    }

    /// Writes into `qvel` (length nv) the velocity that takes `from` to `to` (each
    /// length nq) in `dt` seconds (`mj_differentiatePos`): the tangent-space difference.
    pub fn differentiate_pos(&self, qvel: &mut [f64], dt: f64, from: &[f64], to: &[f64]) -> Result<()> {
        self.check_lengths(from.len(), qvel.len())?;
        self.check_lengths(to.len(), qvel.len())?;
        // SAFETY: the model is valid; from and to have nq elements and qvel nv (checked),
        // which is all mj_differentiatePos touches; it only reads from and to.
        unsafe { sys::mj_differentiatePos(self.ptr.as_ptr(), qvel.as_mut_ptr(), dt, from.as_ptr(), to.as_ptr()) };
        Ok(())
    }

    fn check_lengths(&self, nq: usize, nv: usize) -> Result<()> {
        if nq == self.nq() && nv == self.nv() {
            Ok(())
        } else {
            Err(Error::Shape(format!(
                "{nq} positions and {nv} velocities for a model of nq {} and nv {}",
                self.nq(),
                self.nv()
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::TaskName;

    #[test]
    fn differentiating_undoes_integrating_on_a_free_joint() {
        let model = TaskName::Walker.model().unwrap();
        let xml = r#"<mujoco><worldbody><body><freejoint/><geom size="0.1"/></body></worldbody></mujoco>"#;
        let free = crate::Model::from_xml_str("free.xml", xml).unwrap();
        for m in [&model, &free] {
            let start: Vec<f64> = (0..m.nq()).map(|i| if m.nq() == 7 && i == 3 { 1.0 } else { 0.0 }).collect();
            let velocity: Vec<f64> = (0..m.nv()).map(|i| 0.1 * (i as f64 + 1.0)).collect();
            let mut moved = start.clone();
            m.integrate_pos(&mut moved, &velocity, 0.5).unwrap();
            assert_ne!(moved, start);
            let mut back = vec![0.0; m.nv()];
            m.differentiate_pos(&mut back, 0.5, &start, &moved).unwrap();
            for (b, v) in back.iter().zip(&velocity) {
                assert!((b - v).abs() < 1e-12, "{back:?} vs {velocity:?}");
            }
        }
        assert!(free.integrate_pos(&mut [0.0; 6], &[0.0; 6], 1.0).is_err(), "a quaternion has 4 numbers");
    }
}
