//! The episode flags' help is honest about their defaults: a flag whose default is the
//! task's says so and names the cartpole's, every other flag's printed default is every
//! task's; and a flag given wins over the task's defaults and the preset.

use clap::{CommandFactory, Parser};
use mpc_core::{Method, NoiseKind, PlanPhysics, PlannerConfig, PlannerSettings, ReadSettings, Shown, TaskName};

use super::EpisodeArgs;

#[derive(Debug, Parser)]
struct Flags {
    #[command(flatten)]
    episode: EpisodeArgs,
}

/// The episode flags as `mpc ARGS` parses them, the task's defaults resolved.
fn parsed(args: &[&str]) -> EpisodeArgs {
    let mut flags = Flags::try_parse_from(std::iter::once("mpc").chain(args.iter().copied())).unwrap();
    flags.episode.resolve_defaults();
    flags.episode
}

/// Each planner flag's id, and the default its help prints: `Ok(cartpole's)` where it
/// is the task's, `Err(every task's)` where it is the same for all.
fn printed_defaults() -> Vec<(String, Result<String, String>)> {
    let command = Flags::command();
    let chapter = PlannerConfig::default().shown(None);
    let mut out = Vec::new();
    for arg in command.get_arguments() {
        let id = arg.get_id().to_string();
        let Some(value) = chapter.get(&id).filter(|_| id != "preset") else { continue };
        let help = arg.get_help().unwrap().to_string();
        let printed = if help.contains(&format!("[default: the task's; the cartpole's is {value}]"))
            || help.contains(&format!("[default: the task's; {value}]"))
        {
            Ok(value.to_string())
        } else {
            assert!(help.contains(&format!("[default: {value}]")), "--{id}'s help names no default of {value}: {help}");
            Err(value.to_string())
        };
        out.push((id, printed));
    }
    out
}

#[test]
fn every_planner_flag_prints_the_chapters_default() {
    let printed = printed_defaults();
    let chapter = PlannerConfig::default().shown(None);
    // every setting the report shows but the preset is a flag
    let settings = chapter.0.iter().filter(|s| s.key != "preset").count();
    assert_eq!(printed.len(), settings, "{printed:?}");
    let steps =
        Flags::command().get_arguments().find(|a| a.get_id() == "steps").unwrap().get_help().unwrap().to_string();
    let cartpole = TaskName::Cartpole.defaults().steps;
    assert!(steps.contains(&format!("[default: the task's; the cartpole's is {cartpole}")), "{steps}");
}

#[test]
fn with_no_flag_given_every_task_plays_its_own_defaults_and_the_other_printed_defaults_are_every_tasks() {
    let printed = printed_defaults();
    for task in TaskName::ALL {
        let flags = parsed(&["--task", task.name()]);
        let defaults = task.defaults();
        assert_eq!(flags.steps(), defaults.steps, "{task}");
        let config = flags.planner_config(Method::Cem);
        assert_eq!(config, PlannerConfig { method: Method::Cem, ..defaults.config.clone() }, "{task}");
        let shown = config.shown(None);
        for (id, every) in printed.iter().filter_map(|(id, p)| p.as_ref().err().map(|v| (id, v))) {
            let theirs = shown.get(id).unwrap().to_string();
            assert_eq!(&theirs, every, "{task}: --{id} prints its default as every task's, and this task's differs");
        }
    }
}

#[test]
fn a_flag_given_wins_over_the_preset_and_a_preset_over_the_tasks() {
    let icem = parsed(&["--task", "walker", "--preset", "icem"]).planner_config(Method::Cem);
    let walker = TaskName::Walker.defaults().config;
    assert_eq!((icem.samples, icem.horizon, icem.noise), (3, walker.horizon, NoiseKind::Colored));
    let mine = parsed(&["--task", "walker", "--preset", "icem", "--samples", "9", "--nominal"]);
    let config = mine.planner_config(Method::Ps);
    assert_eq!((config.samples, config.nominal, config.method), (9, true, Method::Ps));
    assert_eq!(parsed(&["--steps", "7"]).steps(), 7);
}

/// A value for every planner setting that is not the chapter's, as a flag writes it and
/// as a task file does, and how the report shows it: a count 3 more, a number half plus
/// a quarter, a flag on, a name its last other choice (clap lists them).
fn off_default_values() -> Vec<(String, String, String, Shown)> {
    let command = Flags::command();
    let chapter = PlannerConfig::default().shown(None);
    let mut out = Vec::new();
    for name in PlannerSettings::names().iter().chain(PlanPhysics::names()) {
        let arg = command.get_arguments().find(|a| a.get_long() == Some(name));
        let Some(arg) = arg else {
            assert_eq!(*name, "method", "--{name}: a setting without a flag");
            continue;
        };
        let key = name.replace('-', "_");
        let (flag, file, shown) = match chapter.get(&key) {
            Some(Shown::Count(n)) => ((n + 3).to_string(), (n + 3).to_string(), Shown::Count(n + 3)),
            Some(Shown::Number(x)) => {
                let y = x / 2.0 + 0.25;
                (y.to_string(), format!("{y:?}"), Shown::Number(y))
            }
            Some(Shown::Flag(b)) => ((!b).to_string(), (!b).to_string(), Shown::Flag(!b)),
            Some(Shown::Name(now)) => {
                let other = arg.get_possible_values().into_iter().rev().find(|v| v.get_name() != now).unwrap();
                let other = other.get_name().to_string();
                (other.clone(), format!("{other:?}"), Shown::Nothing)
            }
            // the planner's physics: not in the report's settings (the walker's control
            // period is 4 steps of 5 ms: 0.01 s divides it)
            _ if arg.get_possible_values().is_empty() => ("0.01".into(), "0.01".into(), Shown::Nothing),
            _ => ("pyramidal".into(), "\"pyramidal\"".into(), Shown::Nothing),
        };
        out.push((name.to_string(), flag, file, shown));
    }
    out
}

#[test]
fn every_setting_is_a_flag_and_a_task_file_key_and_both_change_the_plan() {
    let dir = tempfile::tempdir().unwrap();
    let walker =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../mpc-core/tasks/walker.toml")).unwrap();
    let model = concat!(env!("CARGO_MANIFEST_DIR"), "/../mpc-core/models/walker.xml");
    let values = off_default_values();
    assert!(values.len() >= 20, "{values:?}");
    for (name, flag, file, shown) in values {
        let by_flag = parsed(&[&format!("--{name}"), &flag]);
        // the walker's own file, its model by its full path, the setting first in its
        // `[planner]` (a setting it gives already is commented out)
        let text = walker.replace("model = \"../models/walker.xml\"", &format!("model = {model:?}"));
        let text = text.replace(&format!("\n{name} = "), &format!("\n# {name} = "));
        let text = text.replace("[planner]\n", &format!("[planner]\n{name} = {file}\n"));
        let path = dir.path().join(format!("{name}.toml"));
        std::fs::write(&path, text).unwrap();
        let by_file = parsed(&["--task-file", path.to_str().unwrap()]);
        let key = name.replace('-', "_");
        for (how, run) in [("flag", &by_flag), ("task file", &by_file)] {
            let physics = run.plan_physics().unwrap_or_else(|e| panic!("{name} by {how}: {e}"));
            let config = run.planner_config(Method::Cem);
            match shown {
                Shown::Nothing if name.starts_with("plan-") => assert!(!physics.is_none(), "{name} by {how}"),
                Shown::Nothing => {
                    let now = config.shown(None).get(&key).unwrap().to_string();
                    assert_eq!(now, flag, "{name} by {how}");
                }
                _ => assert_eq!(config.shown(None).get(&key), Some(shown), "{name} by {how}"),
            }
        }
    }
}
