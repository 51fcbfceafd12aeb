//! docs/command.md against the command itself: every subcommand `mpc --help` lists and
//! every long flag of each one's `--help` is in the chapter, so a new flag cannot ship
//! without its line.

use std::path::Path;
use std::process::Command;

fn help(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_mpc")).args(args).arg("--help").output().unwrap();
    assert!(out.status.success(), "mpc {args:?} --help: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// The long flags an options list names, each as `--name`.
fn flags(help: &str) -> Vec<String> {
    let mut flags = Vec::new();
    for line in help.lines() {
        let line = line.trim_start();
        let line = line.strip_prefix('-').and_then(|l| l.split_once(", ")).map_or(line, |(_, rest)| rest);
        if let Some(name) = line.strip_prefix("--") {
            let name: String =
                name.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '-' || *c == '_').collect();
            if !name.is_empty() && name != "help" && name != "version" {
                flags.push(format!("--{name}"));
            }
        }
    }
    flags
}

/// The subcommands `mpc --help` lists.
fn subcommands(help: &str) -> Vec<String> {
    let list = help.split("Commands:\n").nth(1).expect("a list of commands").split("\n\n").next().unwrap();
    list.lines().filter_map(|l| l.split_whitespace().next()).filter(|&c| c != "help").map(String::from).collect()
}

#[test]
fn every_subcommand_and_flag_is_in_the_command_chapter() {
    let chapter = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/command.md")).unwrap();
    // a flag counts where the chapter writes it whole, not as the start of a longer one
    let written = |flag: &str| {
        chapter.match_indices(flag).any(|(at, _)| {
            let next = chapter[at + flag.len()..].chars().next();
            !next.is_some_and(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        })
    };
    let top = help(&[]);
    let commands = subcommands(&top);
    assert!(commands.len() >= 7 && commands.iter().any(|c| c == "sweep"), "{commands:?}");
    let mut missing = Vec::new();
    for flag in flags(&top) {
        if !written(&flag) {
            missing.push(format!("mpc {flag}"));
        }
    }
    assert!(flags(&top).iter().any(|f| f == "--task-file"), "the episode flags are read");
    for command in &commands {
        if !chapter.contains(&format!("mpc {command}")) {
            missing.push(format!("mpc {command}"));
        }
        for flag in flags(&help(&[command])) {
            if !written(&flag) {
                missing.push(format!("mpc {command} {flag}"));
            }
        }
    }
    assert!(missing.is_empty(), "docs/command.md does not name: {}", missing.join(", "));
}
