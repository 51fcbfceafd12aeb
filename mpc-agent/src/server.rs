//! Listening: the agent and the state estimator on loopback (127.0.0.1 and ::1 where the machine has it), one
//! port, until Ctrl-C or a shutdown signal.

use std::future::Future;
use std::net::{Ipv4Addr, Ipv6Addr, SocketAddr};

use tokio::net::TcpListener;
use tokio_stream::wrappers::TcpListenerStream;
use tokio_stream::StreamExt;

use crate::filter_service::FilterService;
use crate::proto::agent_server::AgentServer;
use crate::proto::filter::state_estimation_server::StateEstimationServer;
use crate::service::{AgentOptions, AgentService};

/// Largest message taken or sent: a humanoid's MJB is a few MiB.
const MAX_MESSAGE: usize = 256 << 20;

/// Binds `port` (0 picks a free one) on 127.0.0.1, and on ::1 too where it can, and
/// returns the listeners and the port bound.
pub async fn bind(port: u16) -> std::io::Result<(Vec<TcpListener>, u16)> {
    let v4 = TcpListener::bind(SocketAddr::from((Ipv4Addr::LOCALHOST, port))).await?;
    let port = v4.local_addr()?.port();
    let mut listeners = vec![v4];
    // MJPC's client dials `localhost`, which may resolve to ::1 first
    if let Ok(v6) = TcpListener::bind(SocketAddr::from((Ipv6Addr::LOCALHOST, port))).await {
        listeners.push(v6);
    }
    Ok((listeners, port))
}

/// Serves the agent on `listeners` until `shutdown` completes.
pub async fn serve(
    listeners: Vec<TcpListener>,
    options: AgentOptions,
    shutdown: impl Future<Output = ()> + Send,
) -> Result<(), tonic::transport::Error> {
    let mut incoming: std::pin::Pin<
        Box<dyn tokio_stream::Stream<Item = std::io::Result<tokio::net::TcpStream>> + Send>,
    > = Box::pin(tokio_stream::empty());
    for listener in listeners {
        incoming = Box::pin(incoming.merge(TcpListenerStream::new(listener)));
    }
    let service = AgentServer::new(AgentService::new(options))
        .max_decoding_message_size(MAX_MESSAGE)
        .max_encoding_message_size(MAX_MESSAGE);
    let filter = StateEstimationServer::new(FilterService::default())
        .max_decoding_message_size(MAX_MESSAGE)
        .max_encoding_message_size(MAX_MESSAGE);
    tonic::transport::Server::builder()
        .tcp_nodelay(true)
        .add_service(service)
        .add_service(filter)
        .serve_with_incoming_shutdown(incoming, shutdown)
        .await
}

/// How a blocking [`run`] learns to stop.
#[derive(Debug, Clone, Copy)]
pub enum Stop {
    /// At Ctrl-C (SIGINT), caught here.
    CtrlC,
    /// When this returns true, looked at every 50 ms (a program that catches Ctrl-C
    /// itself, as `mpc` does).
    When(fn() -> bool),
}

/// The agent server as a blocking call, what `mpc-agent-server` and `mpc agent-server`
/// run: binds `port`, prints `listening on 127.0.0.1:PORT`, serves until `stop`.
pub fn run(port: u16, options: AgentOptions, stop: Stop) -> Result<(), String> {
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .map_err(|e| format!("cannot start the server's runtime: {e}"))?;
    runtime.block_on(async {
        let (listeners, port) = bind(port).await.map_err(|e| format!("cannot listen on port {port}: {e}"))?;
        println!("listening on 127.0.0.1:{port}");
        use std::io::Write;
        let _ = std::io::stdout().flush();
        let stopped = async move {
            match stop {
                Stop::CtrlC => {
                    let _ = tokio::signal::ctrl_c().await;
                }
                Stop::When(asked) => {
                    while !asked() {
                        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
                    }
                }
            }
        };
        serve(listeners, options, stopped).await.map_err(|e| format!("the server stopped: {e}"))
    })
}
