//! The `StateEstimation` service (MuJoCo MPC's `filter.proto`), on the same server as
//! the agent: mpc-core's [`Estimator`] over the model `Init` sends, one physics step an
//! `Update`. A robot sends its controls and sensor readings; the agent plans from the
//! `State` this gives back.
//!
//! - `Init`: the model (`xml`, or `mjb` of this release), whose `<sensor>`s and their
//!   `noise` the filter reads. The estimate starts at the model's default state.
//! - `Update(ctrl, sensor)`: the controls applied over one physics step, then the
//!   readings after it: predict, then correct. `mode` is accepted and not used.
//! - `State`, `Covariance`, `Noise`: each returns the filter's, and a part sent
//!   replaces it first. A state is `qpos, qvel, act`; the covariance is `(2 nv + na)`
//!   squared, in the tangent space; the noises are variances. `qfrc` stays empty: this
//!   filter estimates no forces.
//! - `Reset`: the estimate and covariance as `Init` left them.
//!
//! Bad input is `INVALID_ARGUMENT`; a call before `Init`, `FAILED_PRECONDITION`.

use std::sync::{Arc, Mutex};

use mpc_core::{Data, Estimator, EstimatorConfig, Model, State};
use nalgebra::{DMatrix, DVector};
use tonic::{Request, Response, Status};

use crate::blocking::{lock, on_blocking_thread};
use crate::error::AgentError;
use crate::model_source::ModelSource;
use crate::proto::filter::{self as wire, state_estimation_server::StateEstimation};

/// One filter and what `Reset` goes back to.
struct Filter {
    estimator: Estimator<Arc<Model>>,
    model: Arc<Model>,
    start: State,
}

impl Filter {
    fn new(model: Model) -> Result<Filter, AgentError> {
        let invalid = |e: mpc_core::Error| AgentError::InvalidArgument(e.to_string());
        let model = Arc::new(model);
        let mut data = Data::new(model.clone()).map_err(invalid)?;
        data.reset().map_err(invalid)?;
        let start = data.snapshot();
        let estimator = Estimator::new(model.clone(), &start, 1, EstimatorConfig::default()).map_err(invalid)?;
        Ok(Filter { estimator, model, start })
    }
}

/// The service, with no filter until the first `Init`.
#[derive(Clone, Default)]
pub struct FilterService {
    filter: Arc<Mutex<Option<Filter>>>,
}

impl std::fmt::Debug for FilterService {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FilterService").finish_non_exhaustive()
    }
}

impl FilterService {
    async fn with_filter<R: Send + 'static>(
        &self,
        f: impl FnOnce(&mut Filter) -> Result<R, AgentError> + Send + 'static,
    ) -> Result<Response<R>, Status> {
        let filter = self.filter.clone();
        on_blocking_thread(move || {
            let mut slot = lock(&filter);
            let filter =
                slot.as_mut().ok_or_else(|| AgentError::FailedPrecondition("no filter yet: call Init first".into()))?;
            f(filter)
        })
        .await
    }
}

fn invalid(e: mpc_core::Error) -> AgentError {
    AgentError::InvalidArgument(e.to_string())
}

#[tonic::async_trait]
impl StateEstimation for FilterService {
    async fn init(&self, request: Request<wire::InitRequest>) -> Result<Response<wire::InitResponse>, Status> {
        let model =
            request.into_inner().model.ok_or_else(|| Status::invalid_argument("Init needs a model (xml or mjb)"))?;
        let source = ModelSource::of(model.mjb, model.xml)?
            .ok_or_else(|| Status::invalid_argument("Init needs a model (xml or mjb)"))?;
        let slot = self.filter.clone();
        on_blocking_thread(move || {
            let filter = Filter::new(source.load()?)?; // the old filter serves on until the new one is whole
            *lock(&slot) = Some(filter);
            Ok(wire::InitResponse {})
        })
        .await
    }

    async fn reset(&self, _: Request<wire::ResetRequest>) -> Result<Response<wire::ResetResponse>, Status> {
        self.with_filter(|filter| {
            let fresh =
                Estimator::new(filter.model.clone(), &filter.start, 1, EstimatorConfig::default()).map_err(invalid)?;
            filter.estimator = fresh;
            Ok(wire::ResetResponse {})
        })
        .await
    }

    async fn update(&self, request: Request<wire::UpdateRequest>) -> Result<Response<wire::UpdateResponse>, Status> {
        let request = request.into_inner();
        self.with_filter(move |filter| {
            if request.ctrl.iter().chain(&request.sensor).any(|v| !v.is_finite()) {
                return Err(AgentError::InvalidArgument("controls and readings are finite numbers".into()));
            }
            filter.estimator.update(&request.ctrl, &request.sensor).map_err(|e| match e {
                mpc_core::Error::Shape(m) => AgentError::InvalidArgument(m),
                other => AgentError::Internal(other.to_string()),
            })?;
            Ok(wire::UpdateResponse {})
        })
        .await
    }

    async fn state(&self, request: Request<wire::StateRequest>) -> Result<Response<wire::StateResponse>, Status> {
        let sent = request.into_inner().state.unwrap_or_default();
        self.with_filter(move |filter| {
            let m = filter.estimator.model();
            let (nq, nv, na) = (m.nq(), m.nv(), m.na());
            let mut state = filter.estimator.state().clone();
            if !sent.state.is_empty() {
                if sent.state.len() != nq + nv + na || sent.state.iter().any(|v| !v.is_finite()) {
                    return Err(AgentError::InvalidArgument(format!(
                        "state has {} numbers; this model's is qpos, qvel, act: {}",
                        sent.state.len(),
                        nq + nv + na
                    )));
                }
                state.qpos.copy_from_slice(&sent.state[..nq]);
                state.qvel.copy_from_slice(&sent.state[nq..nq + nv]);
                state.act.copy_from_slice(&sent.state[nq + nv..]);
            }
            if let Some(time) = sent.time {
                state.time = time;
            }
            filter.estimator.set_state(state).map_err(invalid)?;
            let s = filter.estimator.state();
            let values = s.qpos.iter().chain(&s.qvel).chain(&s.act).copied().collect();
            Ok(wire::StateResponse { state: Some(wire::State { state: values, time: Some(s.time), qfrc: Vec::new() }) })
        })
        .await
    }

    async fn covariance(
        &self,
        request: Request<wire::CovarianceRequest>,
    ) -> Result<Response<wire::CovarianceResponse>, Status> {
        let sent = request.into_inner().covariance.unwrap_or_default();
        self.with_filter(move |filter| {
            let n = filter.estimator.covariance().nrows();
            if !sent.covariance.is_empty() {
                if sent.covariance.len() != n * n {
                    return Err(AgentError::InvalidArgument(format!(
                        "covariance has {} numbers; this model's is {n} x {n}",
                        sent.covariance.len()
                    )));
                }
                filter.estimator.set_covariance(DMatrix::from_row_slice(n, n, &sent.covariance)).map_err(invalid)?;
            }
            let p = filter.estimator.covariance();
            let values = (0..n).flat_map(|i| (0..n).map(move |j| p[(i, j)])).collect();
            Ok(wire::CovarianceResponse {
                covariance: Some(wire::Covariance { covariance: values, dimension: Some(n as i32) }),
            })
        })
        .await
    }

    async fn noise(&self, request: Request<wire::NoiseRequest>) -> Result<Response<wire::NoiseResponse>, Status> {
        let sent = request.into_inner().noise.unwrap_or_default();
        self.with_filter(move |filter| {
            let given = |v: Vec<f64>| (!v.is_empty()).then(|| DVector::from_vec(v));
            filter.estimator.set_noise(given(sent.process), given(sent.sensor)).map_err(invalid)?;
            let (process, sensor) = filter.estimator.noise();
            Ok(wire::NoiseResponse {
                noise: Some(wire::Noise {
                    process: process.iter().copied().collect(),
                    sensor: sensor.iter().copied().collect(),
                }),
            })
        })
        .await
    }
}
