//! `mpc`: the chapter's receding-horizon loop on the cartpole, from the command line.

mod args;
mod bench;
mod output;
mod report;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::Parser;
use mpc_core::{run_mpc, run_random, Cartpole, Data, Model, Sim, Task};

use crate::args::Args;
use crate::output::PendingFile;
use crate::report::{trajectory_csv, Report};

/// The cartpole shipped in `assets/`, looked for from the current directory upward,
/// then in the checkout this binary was built from.
fn default_model() -> PathBuf {
    const ASSET: &str = "assets/cartpole.xml";
    if let Ok(cwd) = std::env::current_dir() {
        if let Some(found) = cwd.ancestors().map(|dir| dir.join(ASSET)).find(|p| p.is_file()) {
            return found;
        }
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(ASSET)
}

fn run(args: &Args) -> Result<(), String> {
    let config = args.planner_config();
    config.validate().map_err(|e| e.to_string())?;
    if args.steps == 0 {
        return Err("invalid configuration: steps must be at least 1".into());
    }
    // Reserve every output before the episode, so a bad path fails in milliseconds.
    let trajectory = args.trajectory.as_deref().map(PendingFile::reserve).transpose()?;

    let model_path = args.model.clone().unwrap_or_else(default_model);
    let model = Model::from_xml(&model_path).map_err(|e| e.to_string())?;
    let task = Cartpole::new(&model).map_err(|e| e.to_string())?;
    // Two separate data: `env` is the real world, `sim` the model the planner rolls through.
    let mut env = Data::new(&model).map_err(|e| e.to_string())?;
    let mut sim = Sim::new(&model, args.threads()).map_err(|e| e.to_string())?;

    let t0 = Instant::now();
    let mpc = run_mpc(&mut env, &mut sim, &task, &config, args.steps, args.seed, &mut ()).map_err(|e| e.to_string())?;
    let wall_s = t0.elapsed().as_secs_f64();
    let random = run_random(&mut env, &task, args.steps, args.seed).map_err(|e| e.to_string())?;

    let report = Report::new(args, &config, &model_path, &mpc, &random, task.success_threshold(), wall_s);
    if let Some(file) = trajectory {
        file.commit_bytes(trajectory_csv(&task, &mpc).as_bytes())?;
    }
    if args.json {
        println!("{}", report.json());
    } else {
        print!("{}", report.table());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    let result = match &args.command {
        Some(args::Subcommand::Bench(bench)) => bench::run(bench, &bench.model.clone().unwrap_or_else(default_model)),
        None => run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
