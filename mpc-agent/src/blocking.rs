//! A call's work, off the async runtime: planning and filtering are work for the CPU,
//! so each call runs on a blocking thread, under its service's lock.

use std::sync::{Mutex, MutexGuard};

use tonic::{Response, Status};

use crate::error::AgentError;

/// Runs `f` on a blocking thread: its value as the reply, its error as the status.
pub(crate) async fn on_blocking_thread<R: Send + 'static>(
    f: impl FnOnce() -> Result<R, AgentError> + Send + 'static,
) -> Result<Response<R>, Status> {
    let done = tokio::task::spawn_blocking(f).await.map_err(|e| Status::internal(format!("the call failed: {e}")))?;
    done.map(Response::new).map_err(Status::from)
}

/// `slot`'s lock. A call that panicked holding it left nothing half-made behind: an
/// `Init` builds the new agent or filter before it replaces the old, and the other calls
/// change theirs in one assignment.
pub(crate) fn lock<T>(slot: &Mutex<T>) -> MutexGuard<'_, T> {
    slot.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}
