//! `mpc`: the chapter's receding-horizon loop on the cartpole, from the command line.

mod args;
mod bench;
mod capture;
mod output;
mod plot;
#[cfg(feature = "rerun")]
mod recording;
mod report;
mod scene;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::Parser;
use mpc_core::{run_mpc, run_random, Cartpole, Data, Model, Observer, Sim, Task};

use crate::capture::FanOutCapture;
use crate::scene::Scene;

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

/// The recording to write, reserved before the episode runs.
fn reserve_recording(args: &Args) -> Result<Option<PendingFile>, String> {
    if args.no_rrd {
        return Ok(None);
    }
    if cfg!(feature = "rerun") {
        PendingFile::reserve(&args.rrd).map(Some)
    } else if args.rrd != Path::new(args::DEFAULT_RRD) {
        Err("this mpc was built without the `rerun` feature: --rrd is not available".into())
    } else {
        Ok(None)
    }
}

fn run(args: &Args) -> Result<(), String> {
    let config = args.planner_config();
    config.validate().map_err(|e| e.to_string())?;
    if args.steps == 0 {
        return Err("invalid configuration: steps must be at least 1".into());
    }
    if args.plot.is_some() && args.plot_step >= args.steps {
        return Err(format!("--plot-step {} is past the episode's last step ({})", args.plot_step, args.steps - 1));
    }
    // Reserve every output before the episode, so a bad path fails in milliseconds.
    let trajectory = args.trajectory.as_deref().map(PendingFile::reserve).transpose()?;
    let recording = reserve_recording(args)?;
    let poster = args.plot.as_deref().map(PendingFile::reserve).transpose()?;

    let model_path = args.model.clone().unwrap_or_else(default_model);
    let model = Model::from_xml(&model_path).map_err(|e| e.to_string())?;
    let task = Cartpole::new(&model).map_err(|e| e.to_string())?;
    // Two separate handles: `env` is the real world, `sim` the model the planner rolls through.
    let mut env = Data::new(&model).map_err(|e| e.to_string())?;
    let mut sim = Sim::new(&model, args.threads()).map_err(|e| e.to_string())?;

    let pictures = recording.is_some() || poster.is_some();
    let mut capture = FanOutCapture::new(args.fan_out);
    let observer: &mut dyn Observer = if pictures { &mut capture } else { &mut () };
    let t0 = Instant::now();
    let mpc =
        run_mpc(&mut env, &mut sim, &task, &config, args.steps, args.seed, observer).map_err(|e| e.to_string())?;
    let wall_s = t0.elapsed().as_secs_f64();
    let random = run_random(&mut env, &task, args.steps, args.seed).map_err(|e| e.to_string())?;

    let report = Report::new(args, &config, &model_path, &mpc, &random, task.success_threshold(), wall_s);
    if let Some(file) = trajectory {
        file.commit_bytes(trajectory_csv(&task, &mpc).as_bytes())?;
    }
    let scene = Scene::new(&model, task).map_err(|e| e.to_string())?;
    if let Some(file) = poster {
        plot::poster(file, &scene, &mpc, &random, &capture.steps[args.plot_step], args.plot_step, &report)?;
    }
    #[cfg(feature = "rerun")]
    if let Some(file) = recording {
        let threshold = task.success_threshold();
        let data = recording::RunData {
            scene,
            mpc: &mpc,
            random: &random,
            fans: &capture.steps,
            threshold,
            summary: report.table(),
        };
        recording::write(file, "mpc-swingup", &data)?;
    }
    #[cfg(not(feature = "rerun"))]
    let _ = recording;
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
