//! `mpc agent-server`: the planner behind MuJoCo MPC's gRPC agent protocol, on loopback
//! (the `mpc-agent` crate; `mpc-agent-server` is the same server under MJPC's flags).

use clap::Args as ClapArgs;

use crate::output::shutting_down;

/// Serve the planner over MuJoCo MPC's gRPC agent protocol.
#[derive(Debug, ClapArgs)]
pub struct AgentServerArgs {
    /// Port to listen on, on 127.0.0.1 and ::1 (0 picks a free one; the bound address is printed first).
    #[arg(long = "mjpc_port", visible_alias = "port", default_value_t = 0)]
    pub port: u16,
    /// Threads the planner's rollouts run on [default: the machine's cores].
    #[arg(long = "mjpc_workers", visible_alias = "threads")]
    pub workers: Option<usize>,
    /// Seed of the planner's noise, from the start again at every Init and Reset.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

pub fn run(args: &AgentServerArgs) -> anyhow::Result<()> {
    let workers = args.workers.unwrap_or_else(mpc_agent::default_workers);
    if workers == 0 {
        return Err(anyhow::anyhow!("invalid configuration: --mjpc_workers must be at least 1"));
    }
    let options = mpc_agent::AgentOptions { workers, seed: args.seed };
    mpc_agent::run(args.port, options, mpc_agent::Stop::When(shutting_down)).map_err(anyhow::Error::msg)?;
    Err(anyhow::anyhow!("interrupted; the agent server stopped"))
}
