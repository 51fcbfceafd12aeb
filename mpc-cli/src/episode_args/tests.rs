//! The episode flags' help is honest about their defaults: a flag whose default is the
//! task's says so and names the cartpole's, and every other flag's printed default is
//! every task's.

use clap::{CommandFactory, FromArgMatches, Parser};
use mpc_core::{Interp, Method, NoiseKind, PlannerConfig, TaskName};

use super::EpisodeArgs;

#[derive(Debug, Parser)]
struct Flags {
    #[command(flatten)]
    episode: EpisodeArgs,
}

/// The episode flags as `mpc ARGS` parses them, the given ones noted.
fn parsed(args: &[&str]) -> EpisodeArgs {
    let matches = Flags::command().try_get_matches_from(std::iter::once("mpc").chain(args.iter().copied())).unwrap();
    let mut flags = Flags::from_arg_matches(&matches).unwrap();
    flags.episode.note_given(&matches);
    flags.episode
}

#[test]
fn a_flag_whose_default_is_the_tasks_says_so_and_names_the_cartpoles() {
    let chapter = TaskName::Cartpole.defaults();
    let c = &chapter.config;
    let flags = parsed(&[]);
    let cartpoles = [
        ("horizon", c.horizon.to_string(), flags.horizon.to_string()),
        ("samples", c.samples.to_string(), flags.samples.to_string()),
        ("iters", c.iters.to_string(), flags.iters.to_string()),
        ("init_std", c.init_std.to_string(), flags.init_std.to_string()),
        ("steps", chapter.steps.to_string(), flags.steps.to_string()),
        ("knots", c.knots.to_string(), flags.knots.to_string()),
        ("gradient_iters", c.gradient_iters.to_string(), flags.gradient_iters.to_string()),
    ];
    let command = Flags::command();
    for (id, cartpole, flag) in cartpoles {
        assert_eq!(cartpole, flag, "--{id}'s own default is the cartpole's");
        let arg = command.get_arguments().find(|a| a.get_id() == id).unwrap();
        let help = arg.get_help().unwrap().to_string();
        assert!(help.contains(&format!("[default: the task's; the cartpole's is {cartpole}")), "--{id}: {help}");
        assert!(arg.is_hide_default_value_set(), "--{id} prints no number of its own as every task's");
    }
}

#[test]
fn with_no_flag_given_every_task_plays_its_own_defaults_and_the_other_printed_defaults_are_every_tasks() {
    for task in TaskName::ALL {
        let flags = parsed(&["--task", task.name()]);
        let defaults = task.defaults();
        assert_eq!(flags.steps, defaults.steps, "{task}");
        let config = flags.planner_config(Method::Cem);
        assert_eq!(config, PlannerConfig { method: Method::Cem, ..defaults.config.clone() }, "{task}");
        let printed = (
            flags.elite_frac,
            flags.temperature,
            NoiseKind::from(flags.noise),
            flags.beta,
            flags.keep_elites,
            flags.nominal,
            Interp::from(flags.interp),
            flags.compensate_latency,
        );
        let tasks = (
            config.elite_frac,
            config.temperature,
            config.noise,
            config.beta,
            config.keep_elites,
            config.nominal,
            config.interp,
            config.compensate_latency,
        );
        assert_eq!(printed, tasks, "{task}: a flag printing its default as every task's must not vary by task");
    }
}
