//! The command line as clap parses it: the plain run's flags and the subcommands, each
//! subcommand's flags owned by its module in [`crate::commands`].

use clap::{CommandFactory, FromArgMatches, Parser};

use crate::commands::bench::BenchArgs;
use crate::commands::budget::BudgetArgs;
use crate::commands::run::RunArgs;
use crate::commands::serve::ServeArgs;
use crate::commands::sweep::SweepArgs;
use crate::commands::tasks::TasksArgs;

/// Sampling-based MPC (CEM / MPPI) swings a cartpole up by planning through MuJoCo,
/// with zero learning. Prints the chapter's table: the planner against a no-plan
/// random baseline from the same start.
#[derive(Debug, Parser)]
#[command(name = "mpc", version, about, args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    // The plain run's flags, when no subcommand is given.
    #[command(flatten)]
    pub run: RunArgs,
}

#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Time the floor, a rollout, a plan call and whole episodes; write wallclock.csv.
    Bench(BenchArgs),
    /// Run a grid of seeds x methods and print one table (or one JSON object per run).
    Sweep(SweepArgs),
    /// Find the fewest samples N that still swing up and hold on every seed, per method and preset.
    Budget(BudgetArgs),
    /// List the tasks `--task` takes, one line each.
    Tasks(TasksArgs),
    /// Serve the planner to an outside world over TCP: state in, action out, one JSON line each.
    Serve(ServeArgs),
}

/// Parses the command line, noting which episode flags were given explicitly so that a
/// `--preset` (and the task's own defaults) yield to them.
pub fn parse() -> Cli {
    let matches = Cli::command().get_matches();
    let mut cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    cli.run.episode.note_given(&matches);
    match (&mut cli.command, matches.subcommand()) {
        (Some(Command::Sweep(sweep)), Some((_, m))) => sweep.episode.note_given(m),
        (Some(Command::Budget(budget)), Some((_, m))) => budget.episode.note_given(m),
        (Some(Command::Serve(serve)), Some((_, m))) => serve.episode.note_given(m),
        _ => {}
    }
    cli
}
