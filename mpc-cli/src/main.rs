//! `mpc`: sampling-based MPC over real MuJoCo, from the command line. This file parses
//! the command line ([`cli`]) and hands it to the command it names ([`commands`]).

/// `print!` for the command's own output on stdout: a reader that has gone away
/// (`mpc sweep | head`) ends the process quietly ([`output::print_out`]), no panic.
macro_rules! out {
    ($($arg:tt)*) => { $crate::output::print_out(format_args!($($arg)*)) };
}

/// [`out!`] with a newline, as `println!` is to `print!`.
macro_rules! outln {
    ($($arg:tt)*) => { $crate::output::print_out(format_args!("{}\n", format_args!($($arg)*))) };
}

mod batch;
mod capture;
mod cli;
mod commands;
mod episode_args;
mod grid;
#[cfg(feature = "rerun")]
mod model_scene;
mod output;
mod play;
mod plot;
mod provenance;
#[cfg(feature = "rerun")]
mod recording;
mod report;
#[cfg(feature = "rerun")]
mod scene;
mod sweep_grid;
mod sweep_table;
mod trajectory;

use std::process::ExitCode;

use crate::cli::Command;

fn main() -> ExitCode {
    let cli = cli::parse();
    if let Err(message) = output::clean_up_on_interrupt() {
        eprintln!("error: {message}");
        return ExitCode::FAILURE;
    }
    let result = match &cli.command {
        Some(Command::Bench(bench)) => commands::bench::run(bench),
        Some(Command::Sweep(sweep)) => commands::sweep::run(sweep),
        Some(Command::Merge(merge)) => commands::merge::run(merge),
        Some(Command::Budget(budget)) => commands::budget::run(budget),
        Some(Command::Serve(serve)) => {
            output::stop_gracefully();
            commands::serve::run(serve)
        }
        Some(Command::AgentServer(agent)) => {
            output::stop_gracefully();
            commands::agent_server::run(agent)
        }
        Some(Command::Tasks(tasks)) => commands::tasks::run(tasks),
        None => commands::run::run(&cli.run),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            if output::shutting_down() {
                ExitCode::from(130) // a graceful command stopped by Ctrl-C
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
