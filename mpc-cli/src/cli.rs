//! The command line as clap parses it: the plain run's flags and the subcommands, each
//! subcommand's flags owned by its module in [`crate::commands`].

use clap::Parser;

use crate::commands::agent_server::AgentServerArgs;
use crate::commands::bench::BenchArgs;
use crate::commands::budget::BudgetArgs;
use crate::commands::merge::MergeArgs;
use crate::commands::run::RunArgs;
use crate::commands::serve::ServeArgs;
use crate::commands::sweep::SweepArgs;
use crate::commands::tasks::TasksArgs;

/// Sampling-based MPC (CEM, MPPI, predictive sampling) over real MuJoCo, for a suite of
/// tasks: the cartpole swing-up by default, plus acrobot, double-cartpole, particle and
/// walker, the task files shipped inside it (go1-stand, go1-walk: a Go1-class quadruped;
/// h1-balance: an H1-class humanoid), and your own task file over your own MJCF
/// (`--task-file`); `mpc tasks` lists them.
///
/// Every control step the planner samples action sequences, rolls them through the
/// task's MuJoCo model and acts on the best, with zero learning. A run prints a table
/// (or one JSON object): the planner against a no-plan random baseline from the same
/// start, and writes a Rerun recording. A task brings its own defaults; a flag given
/// explicitly wins.
#[derive(Debug, Parser)]
#[command(name = "mpc", version, args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    // The plain run's flags, when no subcommand is given.
    #[command(flatten)]
    pub run: RunArgs,
}

#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Time the floor, a rollout, a plan call and whole episodes; write outputs/bench/TASK.csv.
    Bench(BenchArgs),
    /// Run a grid of tasks x seeds x methods and print one table (or one JSON object per run), or one shard of it (`--shard`).
    Sweep(SweepArgs),
    /// Put the shards of a sweep (`mpc sweep --shard`) back together: the same table or JSON lines.
    Merge(MergeArgs),
    /// Find the fewest samples N that still do the task on every seed, per method and preset.
    Budget(BudgetArgs),
    /// List the tasks `--task` takes, one line each.
    Tasks(TasksArgs),
    /// Serve the planner to an outside world over TCP: state in, action out, one JSON line each.
    Serve(ServeArgs),
    /// Serve the planner over MuJoCo MPC's gRPC agent protocol, so MJPC's own clients drive it.
    AgentServer(AgentServerArgs),
}

/// Parses the command line, and resolves the task's own defaults (a task file is read
/// here once) under the episode flags.
pub fn parse() -> Cli {
    let mut cli = Cli::parse();
    cli.run.episode.resolve_defaults();
    match &mut cli.command {
        Some(Command::Sweep(sweep)) => sweep.episode.resolve_defaults(),
        Some(Command::Budget(budget)) => budget.episode.resolve_defaults(),
        Some(Command::Serve(serve)) => serve.episode.resolve_defaults(),
        _ => {}
    }
    cli
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;
    use mpc_core::TaskName;

    use super::Cli;

    #[test]
    fn the_command_line_is_well_formed() {
        Cli::command().debug_assert();
    }

    #[test]
    fn the_help_names_every_task_and_the_three_methods() {
        let about = Cli::command().get_about().unwrap().to_string();
        for task in TaskName::ALL {
            assert!(about.contains(task.name()), "{task} is missing from: {about}");
        }
        for shipped in mpc_core::SHIPPED.iter().filter(|s| s.name != "walker-file") {
            assert!(about.contains(shipped.name), "{} is missing from: {about}", shipped.name);
        }
        assert!(about.contains("--task-file"), "{about}");
        for method in ["CEM", "MPPI", "predictive sampling", "MuJoCo"] {
            assert!(about.contains(method), "{method} is missing from: {about}");
        }
    }
}
