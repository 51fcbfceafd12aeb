//! MuJoCo's own derivatives of a step: `mjd_transitionFD`, the finite-differenced
//! transition `dx' = A dx + B du` of one `mj_step` from a data's state and controls,
//! positions in the tangent space (nx = 2 nv + na). It perturbs inside the engine and
//! skips the stages a perturbation leaves unchanged, and it leaves the data as it found it.

use std::ops::Deref;
use std::time::Instant;

use mujoco_sys as sys;

use super::data::Data;
use super::ffi::last_error;
use super::model::Model;
use crate::error::{Error, Result};

impl<M: Deref<Target = Model>> Data<M> {
    /// `A` (`nx x nx`) and `B` (`nx x nu`) of one `mj_step` from this data's state under
    /// its current controls, row-major into `a` and `b`; forward differences of step
    /// `eps`, or central ones with `centered`. The state (time too) is unchanged afterwards. The
    /// steps MuJoCo takes inside count as this data's `mj_step`s: 1 + (nx + nu), twice
    /// that with `centered`.
    pub fn transition_derivatives(&mut self, eps: f64, centered: bool, a: &mut [f64], b: &mut [f64]) -> Result<()> {
        self.transition_fd(eps, centered, a, b, None)
    }

    /// As [`Data::transition_derivatives`], and `C` (`nsensordata x nx`, row-major into
    /// `c`): how the sensors MuJoCo computes at this state move with it, the sensor
    /// Jacobian a state estimator corrects with.
    pub fn transition_and_sensor_derivatives(
        &mut self,
        eps: f64,
        a: &mut [f64],
        b: &mut [f64],
        c: &mut [f64],
    ) -> Result<()> {
        let (nx, ns) = (2 * self.model.nv() + self.model.na(), self.model.nsensordata());
        if c.len() != ns * nx {
            return Err(Error::Shape(format!(
                "a sensor Jacobian of {} values for {ns} sensor values and nx {nx}",
                c.len()
            )));
        }
        self.transition_fd(eps, false, a, b, Some(c))
    }

    fn transition_fd(
        &mut self,
        eps: f64,
        centered: bool,
        a: &mut [f64],
        b: &mut [f64],
        c: Option<&mut [f64]>,
    ) -> Result<()> {
        let (nx, nu) = (2 * self.model.nv() + self.model.na(), self.model.nu());
        if a.len() != nx * nx || b.len() != nx * nu {
            return Err(Error::Shape(format!(
                "transition matrices of {} and {} values for nx {nx} and nu {nu}",
                a.len(),
                b.len()
            )));
        }
        let c = c.map_or(std::ptr::null_mut(), |c| c.as_mut_ptr());
        let time = self.time();
        let t0 = self.engine_time.map(|_| Instant::now());
        // SAFETY: the model and data are valid and this data's own; a and b hold nx x nx
        // and nx x nu numbers, c (when not null) nsensordata x nx, as checked above, and
        // MuJoCo writes no more; D is null (not asked for); the guard catches a MuJoCo error.
        let rc = unsafe {
            sys::mjshim_transition_fd(
                self.model.ptr.as_ptr(),
                self.ptr.as_ptr(),
                eps,
                i32::from(centered),
                a.as_mut_ptr(),
                b.as_mut_ptr(),
                c,
                std::ptr::null_mut(),
            )
        };
        if let (Some(t0), Some(time)) = (t0, &mut self.engine_time) {
            time.step += t0.elapsed();
        }
        self.mj_steps += (1 + (nx + nu) * if centered { 2 } else { 1 }) as u64;
        self.set_time(time);
        if rc == 0 {
            Ok(())
        } else {
            Err(Error::Mujoco(last_error()))
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::{Data, TaskName};

    /// A column of `A` is where a small push of one state coordinate lands after a step,
    /// and the data is left where it was.
    #[test]
    fn the_transition_matches_a_step_from_a_pushed_state_and_leaves_the_data_alone() {
        let model = TaskName::Acrobot.model().unwrap();
        let mut data = Data::new(&model).unwrap();
        data.qpos_mut().copy_from_slice(&[0.4, -0.3]);
        data.qvel_mut().copy_from_slice(&[0.2, 0.5]);
        data.ctrl_mut()[0] = 0.3;
        data.forward().unwrap();
        let before = data.snapshot();
        let (mut a, mut b) = (vec![0.0; 16], vec![0.0; 4]);
        data.transition_derivatives(1e-6, false, &mut a, &mut b).unwrap();
        assert_eq!(data.snapshot(), before, "the state is as it was");
        assert_eq!(data.mj_steps(), 1 + 4 + 1);
        let step_from = |data: &mut Data<&crate::Model>, qvel0: f64, ctrl: f64| {
            data.restore(&before).unwrap();
            data.qvel_mut()[0] += qvel0;
            data.ctrl_mut()[0] = ctrl;
            data.step(1).unwrap();
            data.snapshot()
        };
        let (centre, pushed) = (step_from(&mut data, 0.0, 0.3), step_from(&mut data, 1e-5, 0.3));
        // column 2 of A: d(state') / d(qvel[0]); rows 2, 3 are the velocities
        for row in [2, 3] {
            let moved = (pushed.qvel[row - 2] - centre.qvel[row - 2]) / 1e-5;
            assert!(
                (a[row * 4 + 2] - moved).abs() < 1e-3 * (1.0 + moved.abs()),
                "row {row}: {} vs {moved}",
                a[row * 4 + 2]
            );
        }
        let motor = step_from(&mut data, 0.0, 0.3 + 1e-5);
        let moved = (motor.qvel[1] - centre.qvel[1]) / 1e-5;
        assert!(moved.abs() > 1e-3 && (b[3] - moved).abs() < 1e-3 * moved.abs(), "B: {} vs {moved}", b[3]);
        assert!(data.transition_derivatives(1e-6, false, &mut a[..3], &mut b).is_err(), "a wrong size is refused");
    }
}
