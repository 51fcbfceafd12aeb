//! What can go wrong in a call, as a typed enum; each kind is one gRPC status code.

/// An agent call's error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AgentError {
    /// A malformed request: a state of the wrong size, an unknown cost term, a model
    /// that does not load. `INVALID_ARGUMENT`.
    #[error("{0}")]
    InvalidArgument(String),
    /// An unknown task. `NOT_FOUND`.
    #[error("{0}")]
    NotFound(String),
    /// A call before `Init`, or a trajectory before any plan. `FAILED_PRECONDITION`.
    #[error("{0}")]
    FailedPrecondition(String),
    /// MuJoCo failed inside a call that was well formed. `INTERNAL`.
    #[error("{0}")]
    Internal(String),
}

impl AgentError {
    /// A call that needs an agent, made before `Init`.
    pub fn not_initialised() -> AgentError {
        AgentError::FailedPrecondition("no agent yet: call Init first".into())
    }
}

impl From<AgentError> for tonic::Status {
    fn from(e: AgentError) -> tonic::Status {
        match e {
            AgentError::InvalidArgument(m) => tonic::Status::invalid_argument(m),
            AgentError::NotFound(m) => tonic::Status::not_found(m),
            AgentError::FailedPrecondition(m) => tonic::Status::failed_precondition(m),
            AgentError::Internal(m) => tonic::Status::internal(m),
        }
    }
}
