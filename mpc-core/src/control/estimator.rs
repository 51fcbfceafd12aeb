//! A state from the model's own sensors: a robot gives readings, not `qpos` and `qvel`.
//! The [`Estimator`] is an extended Kalman filter over the model. Every control step it
//! **predicts** by stepping its belief through the model under the action applied, the
//! covariance carried by MuJoCo's own transition derivatives (`mjd_transitionFD`,
//! chained over the step's physics steps), then **corrects** with the readings, through
//! the sensors' Jacobian from the same call. The sensors are the MJCF's `<sensor>`s and
//! their `noise` attributes are the readings' standard deviations. The state is
//! `qpos` (moved in the tangent space, so a free joint's quaternion stays one), `qvel` and
//! `act`, as the planner takes it.

use std::ops::Deref;

use nalgebra::{DMatrix, DVector};
use ndarray_rand::rand_distr::{Distribution, StandardNormal};

use crate::engine::data::{Data, State};
use crate::engine::model::Model;
use crate::error::{Error, Result};

/// How uncertain the filter starts, and how much the world may stray from its model
/// each control step: standard deviations, positions in m or rad, velocities per s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EstimatorConfig {
    /// Of the first state's positions and activations.
    pub initial_position_std: f64,
    /// Of the first state's velocities.
    pub initial_velocity_std: f64,
    /// The world's positions and activations straying from the model's, a control step.
    pub process_position_std: f64,
    /// The world's velocities straying from the model's, a control step.
    pub process_velocity_std: f64,
    /// The least a reading's standard deviation is taken to be (a sensor without `noise`).
    pub min_sensor_std: f64,
    /// The finite-difference step of the derivatives.
    pub eps: f64,
}

impl Default for EstimatorConfig {
    fn default() -> Self {
        EstimatorConfig {
            initial_position_std: 0.01,
            initial_velocity_std: 0.1,
            process_position_std: 1e-3,
            process_velocity_std: 0.05,
            min_sensor_std: 1e-4,
            eps: 1e-6,
        }
    }
}

/// An extended Kalman filter over `M`'s model and its sensors.
pub struct Estimator<M: Deref<Target = Model>> {
    data: Data<M>,
    estimate: State,
    covariance: DMatrix<f64>,
    process: DVector<f64>,
    sensor_variance: DVector<f64>,
    frame_skip: usize,
    eps: f64,
}

impl<M: Deref<Target = Model>> std::fmt::Debug for Estimator<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Estimator").field("estimate", &self.estimate).field("frame_skip", &self.frame_skip).finish()
    }
}

impl<M: Deref<Target = Model>> Estimator<M> {
    /// A filter whose belief starts at `start`, for a world stepped `frame_skip` physics
    /// steps a control step. `Err` for a model without sensors or a start of another size.
    pub fn new(model: M, start: &State, frame_skip: usize, config: EstimatorConfig) -> Result<Self> {
        let (nv, na) = (model.nv(), model.na());
        let sensors = model.sensors();
        if sensors.is_empty() {
            return Err(Error::Estimation(
                "the model has no sensors to estimate its state from: its MJCF needs <sensor>s (with `noise`)".into(),
            ));
        }
        let mut sensor_variance = DVector::zeros(model.nsensordata());
        for s in &sensors {
            let std = s.noise.max(config.min_sensor_std);
            sensor_variance.rows_mut(s.sensor.adr, s.sensor.dim).fill(std * std);
        }
        let stds = |position: f64, velocity: f64| {
            let mut v = DVector::from_element(2 * nv + na, position * position);
            v.rows_mut(nv, nv).fill(velocity * velocity);
            v
        };
        let covariance = DMatrix::from_diagonal(&stds(config.initial_position_std, config.initial_velocity_std));
        let process = stds(config.process_position_std, config.process_velocity_std);
        let mut data = Data::new(model)?;
        data.restore(start)?;
        Ok(Estimator {
            data,
            estimate: start.clone(),
            covariance,
            process,
            sensor_variance,
            frame_skip: frame_skip.max(1),
            eps: config.eps,
        })
    }

    /// The current estimate.
    pub fn state(&self) -> &State {
        &self.estimate
    }

    /// Its covariance, `nx x nx` (nx = 2 nv + na), positions in the tangent space.
    pub fn covariance(&self) -> &DMatrix<f64> {
        &self.covariance
    }

    /// The model it filters over.
    pub fn model(&self) -> &Model {
        self.data.model()
    }

    /// Replaces the estimate (a robot placed by hand, say); `Err` for one of another size.
    pub fn set_state(&mut self, state: State) -> Result<()> {
        self.data.restore(&state)?; // checks the sizes
        self.estimate = state;
        Ok(())
    }

    /// Replaces the covariance; `Err` unless it is `nx x nx` and finite.
    pub fn set_covariance(&mut self, covariance: DMatrix<f64>) -> Result<()> {
        let nx = self.covariance.nrows();
        if covariance.shape() != (nx, nx) || covariance.iter().any(|v| !v.is_finite()) {
            return Err(Error::Estimation(format!("a covariance is {nx} x {nx} finite numbers")));
        }
        self.covariance = covariance;
        Ok(())
    }

    /// The variances it assumes: the process's a control step (`nx`) and the readings'
    /// (`nsensordata`).
    pub fn noise(&self) -> (&DVector<f64>, &DVector<f64>) {
        (&self.process, &self.sensor_variance)
    }

    /// Replaces the process's or the readings' variances (each `None` kept); `Err` unless
    /// each is of its size, finite and non-negative (the readings' above zero).
    pub fn set_noise(&mut self, process: Option<DVector<f64>>, sensors: Option<DVector<f64>>) -> Result<()> {
        let bad = |v: &DVector<f64>, n: usize, floor_ok: bool| {
            v.len() != n || v.iter().any(|x| !x.is_finite() || *x < 0.0 || (!floor_ok && *x == 0.0))
        };
        if process.as_ref().is_some_and(|p| bad(p, self.process.len(), true)) {
            return Err(Error::Estimation(format!("process noise is {} variances >= 0", self.process.len())));
        }
        if sensors.as_ref().is_some_and(|s| bad(s, self.sensor_variance.len(), false)) {
            return Err(Error::Estimation(format!("sensor noise is {} variances > 0", self.sensor_variance.len())));
        }
        if let Some(p) = process {
            self.process = p;
        }
        if let Some(s) = sensors {
            self.sensor_variance = s;
        }
        Ok(())
    }

    /// One control step: `action` was applied (clipped as the world clips it), and then
    /// the world's sensors read `readings` (its `sensordata`, noise and all). Returns
    /// the new estimate.
    pub fn update(&mut self, action: &[f64], readings: &[f64]) -> Result<&State> {
        let m = self.data.model();
        let (nv, na, nu, ns) = (m.nv(), m.na(), m.nu(), m.nsensordata());
        let nx = 2 * nv + na;
        if action.len() != nu || readings.len() != ns {
            return Err(Error::Shape(format!(
                "an update of {} actions and {} readings for a model of {nu} and {ns}",
                action.len(),
                readings.len()
            )));
        }
        let eps = self.eps;
        let (mut a, mut b) = (vec![0.0; nx * nx], vec![0.0; nx * nu]);
        // predict: the belief stepped through the model, its covariance through A
        self.data.restore(&self.estimate)?;
        self.data.set_ctrl_clipped(action);
        let mut transition = DMatrix::<f64>::identity(nx, nx);
        for _ in 0..self.frame_skip {
            self.data.transition_derivatives(eps, false, &mut a, &mut b)?;
            transition = DMatrix::from_row_slice(nx, nx, &a) * transition;
            self.data.step(1)?;
        }
        let mut p = &transition * &self.covariance * transition.transpose();
        p = (&p + p.transpose()) * 0.5; // symmetric to the last bit: rounding leaves it a hair off
        p += DMatrix::from_diagonal(&self.process);
        // correct: the readings against the sensors at the predicted state
        self.data.forward()?;
        let predicted = DVector::from_column_slice(self.data.sensordata());
        let mut c = vec![0.0; ns * nx];
        self.data.transition_and_sensor_derivatives(eps, &mut a, &mut b, &mut c)?;
        let c = DMatrix::from_row_slice(ns, nx, &c);
        let s = &c * &p * c.transpose() + DMatrix::from_diagonal(&self.sensor_variance);
        let cholesky = ((&s + s.transpose()) * 0.5)
            .cholesky()
            .ok_or_else(|| Error::Estimation("the innovation's covariance is not positive definite".into()))?;
        // K = P C^T S^-1, as the solution of S K^T = C P (S and P symmetric)
        let gain = cholesky.solve(&(&c * &p)).transpose();
        let innovation = DVector::from_column_slice(readings) - predicted;
        let dx = &gain * innovation;
        let keep = DMatrix::<f64>::identity(nx, nx) - &gain * &c;
        let covariance =
            &keep * p * keep.transpose() + &gain * DMatrix::from_diagonal(&self.sensor_variance) * gain.transpose();
        self.covariance = (&covariance + covariance.transpose()) * 0.5;
        let mut estimate = self.data.snapshot();
        let model = self.data.model();
        model.integrate_pos(&mut estimate.qpos, &dx.as_slice()[..nv], 1.0)?;
        estimate.qvel.iter_mut().zip(&dx.as_slice()[nv..2 * nv]).for_each(|(v, d)| *v += d);
        estimate.act.iter_mut().zip(&dx.as_slice()[2 * nv..]).for_each(|(v, d)| *v += d);
        if estimate.qpos.iter().chain(&estimate.qvel).any(|v| !v.is_finite()) {
            return Err(Error::Estimation("the estimate is not finite".into()));
        }
        self.estimate = estimate;
        Ok(&self.estimate)
    }
}

/// A world's sensor readings as a robot gives them: `sensordata` at the world's state
/// (after an `mj_forward`), each value plus Gaussian noise of its sensor's `noise`
/// (times `scale`), drawn from `rng`.
pub fn noisy_readings<M: Deref<Target = Model>>(
    world: &mut Data<M>,
    scale: f64,
    rng: &mut impl rand::Rng,
) -> Result<Vec<f64>> {
    world.forward()?;
    let mut readings = world.sensordata().to_vec();
    for s in world.model().sensors() {
        for r in &mut readings[s.sensor.adr..s.sensor.adr + s.sensor.dim] {
            let normal: f64 = StandardNormal.sample(rng);
            *r += scale * s.noise * normal;
        }
    }
    Ok(readings)
}
