//! The `Agent` service: each call takes the one agent's lock on a blocking thread
//! (planning is work for the CPU, not for the async runtime), so many clients at once
//! are served one call at a time, and a client that goes away mid-call leaves the call
//! to finish and the server serving.

use std::sync::{Arc, Mutex};

use tonic::{Request, Response, Status};

use crate::blocking::{lock, on_blocking_thread};
use crate::error::AgentError;
use crate::model_source::ModelSource;
use crate::proto::{self, agent_server::Agent};
use crate::session::{Change, Parameter, Pose, Session, MODE};
use crate::state::{get_state, set_state};

/// The service's settings: the planner's threads and its seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AgentOptions {
    /// Threads the planner's rollouts run on (MJPC's `--mjpc_workers`).
    pub workers: usize,
    /// Seed of the planner's noise, again from the start at every `Init` and `Reset`.
    pub seed: u64,
}

/// The agent behind the service: none until the first `Init`.
#[derive(Debug, Clone)]
pub struct AgentService {
    agent: Arc<Mutex<Option<Session>>>,
    options: AgentOptions,
}

impl AgentService {
    /// A service with no agent yet.
    pub fn new(options: AgentOptions) -> AgentService {
        AgentService { agent: Arc::new(Mutex::new(None)), options }
    }

    /// Runs `f` on the agent's slot, on a blocking thread.
    async fn with_slot<R: Send + 'static>(
        &self,
        f: impl FnOnce(&mut Option<Session>, AgentOptions) -> Result<R, AgentError> + Send + 'static,
    ) -> Result<Response<R>, Status> {
        let (agent, options) = (self.agent.clone(), self.options);
        on_blocking_thread(move || f(&mut lock(&agent), options)).await
    }

    /// Runs `f` on the agent; `FAILED_PRECONDITION` before `Init`.
    async fn with_agent<R: Send + 'static>(
        &self,
        f: impl FnOnce(&mut Session) -> Result<R, AgentError> + Send + 'static,
    ) -> Result<Response<R>, Status> {
        self.with_slot(|slot, _| f(slot.as_mut().ok_or_else(AgentError::not_initialised)?)).await
    }
}

fn parameter(value: &proto::TaskParameterValue) -> Result<Parameter, AgentError> {
    match &value.value {
        Some(proto::task_parameter_value::Value::Numeric(v)) => Ok(Parameter::Numeric(*v)),
        Some(proto::task_parameter_value::Value::Selection(s)) => Ok(Parameter::Selection(s.clone())),
        None => Err(AgentError::InvalidArgument("a task parameter without a value".into())),
    }
}

fn parameters(
    sent: std::collections::HashMap<String, proto::TaskParameterValue>,
) -> Result<std::collections::HashMap<String, Parameter>, AgentError> {
    sent.into_iter().map(|(name, value)| Ok((name, parameter(&value)?))).collect()
}

#[tonic::async_trait]
impl Agent for AgentService {
    async fn init(&self, request: Request<proto::InitRequest>) -> Result<Response<proto::InitResponse>, Status> {
        let request = request.into_inner();
        let task_id = request.task_id.unwrap_or_default();
        let model = match request.model {
            Some(m) => ModelSource::of(m.mjb, m.xml)?,
            None => None,
        };
        self.with_slot(move |slot, options| {
            // the old agent serves on until the new one is whole
            *slot = Some(Session::init(&task_id, model, options.workers, options.seed)?);
            Ok(proto::InitResponse {})
        })
        .await
    }

    async fn get_state(&self, _: Request<proto::GetStateRequest>) -> Result<Response<proto::GetStateResponse>, Status> {
        self.with_agent(|agent| Ok(proto::GetStateResponse { state: Some(get_state(agent)) })).await
    }

    async fn set_state(
        &self,
        request: Request<proto::SetStateRequest>,
    ) -> Result<Response<proto::SetStateResponse>, Status> {
        let state = request.into_inner().state.unwrap_or_default();
        self.with_agent(move |agent| set_state(agent, &state).map(|_| proto::SetStateResponse {})).await
    }

    async fn get_action(
        &self,
        request: Request<proto::GetActionRequest>,
    ) -> Result<Response<proto::GetActionResponse>, Status> {
        let request = request.into_inner();
        let (time, averaging) = (request.time.map(f64::from), f64::from(request.averaging_duration.unwrap_or(0.0)));
        if time.is_some_and(|t| !t.is_finite()) {
            return Err(Status::invalid_argument("time must be finite"));
        }
        self.with_agent(move |agent| {
            let action = agent.action(time, averaging).into_iter().map(|a| a as f32).collect();
            Ok(proto::GetActionResponse { action })
        })
        .await
    }

    async fn planner_step(
        &self,
        _: Request<proto::PlannerStepRequest>,
    ) -> Result<Response<proto::PlannerStepResponse>, Status> {
        self.with_agent(|agent| agent.planner_step().map(|_| proto::PlannerStepResponse {})).await
    }

    async fn step(&self, request: Request<proto::StepRequest>) -> Result<Response<proto::StepResponse>, Status> {
        let previous = request.into_inner().use_previous_policy;
        self.with_agent(move |agent| agent.step(previous).map(|_| proto::StepResponse {})).await
    }

    async fn reset(&self, _: Request<proto::ResetRequest>) -> Result<Response<proto::ResetResponse>, Status> {
        self.with_agent(|agent| agent.reset().map(|_| proto::ResetResponse {})).await
    }

    async fn set_task_parameters(
        &self,
        request: Request<proto::SetTaskParametersRequest>,
    ) -> Result<Response<proto::SetTaskParametersResponse>, Status> {
        let change = Change { parameters: parameters(request.into_inner().parameters)?, ..Change::default() };
        self.with_agent(move |agent| agent.change(&change).map(|_| proto::SetTaskParametersResponse {})).await
    }

    async fn get_task_parameters(
        &self,
        _: Request<proto::GetTaskParametersRequest>,
    ) -> Result<Response<proto::GetTaskParametersResponse>, Status> {
        self.with_agent(|agent| {
            let parameters = agent
                .parameters()
                .into_iter()
                .map(|(name, v)| {
                    (name, proto::TaskParameterValue { value: Some(proto::task_parameter_value::Value::Numeric(v)) })
                })
                .collect();
            Ok(proto::GetTaskParametersResponse { parameters })
        })
        .await
    }

    async fn set_cost_weights(
        &self,
        request: Request<proto::SetCostWeightsRequest>,
    ) -> Result<Response<proto::SetCostWeightsResponse>, Status> {
        let request = request.into_inner();
        let change =
            Change { reset_weights: request.reset_to_defaults, weights: request.cost_weights, ..Change::default() };
        self.with_agent(move |agent| agent.change(&change).map(|_| proto::SetCostWeightsResponse {})).await
    }

    async fn get_residuals(
        &self,
        _: Request<proto::GetResidualsRequest>,
    ) -> Result<Response<proto::GetResidualsResponse>, Status> {
        self.with_agent(|agent| {
            let values =
                agent.cost_terms().into_iter().map(|t| (t.name, proto::Residual { values: t.residual })).collect();
            Ok(proto::GetResidualsResponse { values })
        })
        .await
    }

    async fn get_cost_values_and_weights(
        &self,
        _: Request<proto::GetCostValuesAndWeightsRequest>,
    ) -> Result<Response<proto::GetCostValuesAndWeightsResponse>, Status> {
        self.with_agent(|agent| {
            let values_weights = agent
                .cost_terms()
                .into_iter()
                .map(|t| (t.name, proto::ValueAndWeight { value: t.value, weight: t.weight }))
                .collect();
            Ok(proto::GetCostValuesAndWeightsResponse { values_weights })
        })
        .await
    }

    async fn set_mode(
        &self,
        request: Request<proto::SetModeRequest>,
    ) -> Result<Response<proto::SetModeResponse>, Status> {
        let mode = request.into_inner().mode;
        let change = Change { mode: if mode.is_empty() { "(empty)".into() } else { mode }, ..Change::default() };
        self.with_agent(move |agent| agent.change(&change).map(|_| proto::SetModeResponse {})).await
    }

    async fn get_mode(&self, _: Request<proto::GetModeRequest>) -> Result<Response<proto::GetModeResponse>, Status> {
        self.with_agent(|_| Ok(proto::GetModeResponse { mode: MODE.into() })).await
    }

    async fn get_all_modes(
        &self,
        _: Request<proto::GetAllModesRequest>,
    ) -> Result<Response<proto::GetAllModesResponse>, Status> {
        self.with_agent(|_| Ok(proto::GetAllModesResponse { mode_names: vec![MODE.into()] })).await
    }

    async fn get_best_trajectory(
        &self,
        _: Request<proto::GetBestTrajectoryRequest>,
    ) -> Result<Response<proto::GetBestTrajectoryResponse>, Status> {
        self.with_agent(|agent| {
            let t = agent.best_trajectory()?;
            let steps = i32::try_from(t.steps).map_err(|_| AgentError::Internal("a plan too long to send".into()))?;
            Ok(proto::GetBestTrajectoryResponse { states: t.states, actions: t.actions, times: t.times, steps })
        })
        .await
    }

    async fn set_anything(
        &self,
        request: Request<proto::SetAnythingRequest>,
    ) -> Result<Response<proto::SetAnythingResponse>, Status> {
        let request = request.into_inner();
        let change = Change {
            reset_weights: false,
            weights: request.cost_weights,
            parameters: parameters(request.parameters)?,
            mode: request.mode,
            mocap: request.mocap.into_iter().map(|(name, p)| (name, Pose { pos: p.pos, quat: p.quat })).collect(),
        };
        let state = request.state;
        self.with_agent(move |agent| {
            // the state first, then the rest, as MJPC; every part checked before any is set
            if let Some(state) = &state {
                crate::state::check(agent, state)?;
            }
            agent.check(&change)?;
            if let Some(state) = &state {
                set_state(agent, state)?;
            }
            agent.change(&change).map(|_| proto::SetAnythingResponse {})
        })
        .await
    }
}
