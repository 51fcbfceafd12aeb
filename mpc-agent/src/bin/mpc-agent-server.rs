//! `mpc-agent-server`: the agent server under the flags of MJPC's `agent_server`
//! binary, so a client that starts "the server binary" with `--mjpc_port=P` starts this.

use clap::Parser;
use mpc_agent::AgentOptions;

/// Serve this library's planner over MuJoCo MPC's gRPC agent protocol, on loopback.
#[derive(Debug, Parser)]
#[command(name = "mpc-agent-server", version)]
struct Args {
    /// Port to listen on (0 picks a free one; the bound address is printed first).
    #[arg(long = "mjpc_port", default_value_t = 0)]
    port: u16,
    /// Threads the planner's rollouts run on [default: the machine's cores].
    #[arg(long = "mjpc_workers")]
    workers: Option<usize>,
    /// Seed of the planner's noise, from the start again at every Init and Reset.
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

fn main() {
    let args = Args::parse();
    let workers = args.workers.unwrap_or_else(mpc_agent::default_workers);
    if workers == 0 {
        eprintln!("error: --mjpc_workers must be at least 1");
        std::process::exit(2);
    }
    if let Err(e) = mpc_agent::run(args.port, AgentOptions { workers, seed: args.seed }, mpc_agent::Stop::CtrlC) {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
