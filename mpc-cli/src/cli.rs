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
    use clap::{Args, CommandFactory};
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

    /// Every `--flag` in `text`.
    fn flags_in(text: &str) -> std::collections::BTreeSet<String> {
        let mut out = std::collections::BTreeSet::new();
        for (i, _) in text.match_indices("--") {
            let name: String =
                text[i + 2..].chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '-' || *c == '_').collect();
            if !name.is_empty() {
                out.insert(name);
            }
        }
        out
    }

    /// The long flags of `command` (without `--help` and `--version`).
    fn flags_of(command: &clap::Command) -> std::collections::BTreeSet<String> {
        let flags = command.get_arguments().filter_map(|a| a.get_long()).map(str::to_string);
        flags.filter(|f| f != "help" && f != "version").collect()
    }

    #[test]
    fn docs_command_md_names_every_flag_and_no_other() {
        let docs = include_str!("../../docs/command.md");
        let synopsis = docs.split("```").nth(1).expect("docs/command.md opens with the synopsis");
        let mut commands: Vec<String> = Vec::new();
        for line in synopsis.lines().filter(|l| !l.trim().is_empty()) {
            match line.starts_with("mpc ") {
                true => commands.push(line.to_string()),
                false => commands.last_mut().expect("a synopsis line under a command").push_str(line),
            }
        }
        let cli = Cli::command();
        let episode = flags_of(&crate::episode_args::EpisodeArgs::augment_args(clap::Command::new("episode")));
        assert!(episode.contains("derivative-skip") && episode.contains("plan-cone"), "{episode:?}");
        let mut seen = Vec::new();
        for text in &commands {
            let word = text.split_whitespace().nth(1).unwrap_or_default();
            let (name, command) = match cli.find_subcommand(word) {
                Some(sub) => (word.to_string(), sub.clone()),
                None => ("mpc".to_string(), cli.clone()),
            };
            let mut documented = flags_in(text);
            if text.contains("[any episode flag") {
                documented.extend(episode.iter().cloned());
            }
            let flags = flags_of(&command);
            let undocumented: Vec<_> = flags.difference(&documented).collect();
            let unknown: Vec<_> = documented.difference(&flags).collect();
            assert!(undocumented.is_empty(), "`{name}` has flags docs/command.md leaves out: {undocumented:?}");
            assert!(unknown.is_empty(), "docs/command.md gives `{name}` flags it does not take: {unknown:?}");
            seen.push(name);
        }
        for sub in cli.get_subcommands().map(|s| s.get_name().to_string()).filter(|s| s != "help") {
            assert!(seen.contains(&sub), "docs/command.md has no synopsis of `mpc {sub}`");
        }
    }
}
