//! `mpc`: the chapter's receding-horizon loop on the cartpole, from the command line.

/// `print!` for the command's own output on stdout: a reader that has gone away
/// (`mpc sweep | head`) ends the process quietly ([`output::print_out`]), no panic.
macro_rules! out {
    ($($arg:tt)*) => { $crate::output::print_out(format_args!($($arg)*)) };
}

/// [`out!`] with a newline, as `println!` is to `print!`.
macro_rules! outln {
    ($($arg:tt)*) => { $crate::output::print_out(format_args!("{}\n", format_args!($($arg)*))) };
}

mod args;
mod bench;
#[cfg(feature = "rerun")]
mod blueprint;
mod budget;
mod capture;
#[cfg(feature = "rerun")]
mod geom_drawing;
#[cfg(feature = "rerun")]
mod live;
#[cfg(feature = "rerun")]
mod model_scene;
mod output;
mod play;
mod plot;
#[cfg(feature = "rerun")]
mod recording;
mod report;
#[cfg(feature = "rerun")]
mod scene;
mod serve;
mod sweep;
mod trajectory;

use std::path::Path;
use std::process::ExitCode;

use mpc_core::Observer;
#[cfg(feature = "rerun")]
use mpc_core::Task;

use crate::args::Args;
use crate::capture::FanOutCapture;
use crate::output::PendingFile;
use crate::play::{play, validated_config, Setup};
use crate::report::Report;
#[cfg(feature = "rerun")]
use crate::scene::Scene;
use crate::trajectory::trajectory_csv;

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
    let run = &args.run;
    validated_config(run, args.method.into())?;
    if args.plot.is_some() && run.realtime {
        return Err("--plot draws the planner's fan-out, which a --realtime run does not record".into());
    }
    if args.plot.is_some() && args.plot_step >= run.steps {
        return Err(format!("--plot-step {} is past the episode's last step ({})", args.plot_step, run.steps - 1));
    }
    // A bad viewer address fails first, before any output is reserved.
    #[cfg(feature = "rerun")]
    let viewer = recording::viewer("mpc-swingup", args.connect.as_deref(), args.spawn)?;
    #[cfg(not(feature = "rerun"))]
    if args.connect.is_some() || args.spawn {
        return Err("this mpc was built without the `rerun` feature: --connect and --spawn are not available".into());
    }
    // Reserve every output before the episode, so a bad path fails in milliseconds.
    let trajectory = args.trajectory.as_deref().map(PendingFile::reserve).transpose()?;
    let recording = reserve_recording(args)?;
    let poster = args.plot.as_deref().map(PendingFile::reserve).transpose()?;

    let setup = Setup::load(run)?.with_plan_model(run)?;
    let task = setup.task;
    #[cfg(feature = "rerun")]
    let pictures = recording.is_some() || poster.is_some() || viewer.is_some();
    #[cfg(not(feature = "rerun"))]
    let pictures = recording.is_some() || poster.is_some();
    let mut capture = FanOutCapture::new(args.fan_out);
    #[cfg(feature = "rerun")]
    let scene = Scene::of(&setup.model, &task).map_err(|e| e.to_string())?;
    #[cfg(feature = "rerun")]
    let mut live = match &viewer {
        Some(rec) => Some(live::LiveView::start(rec, task.name(), task.success_threshold(), setup.model.nu(), scene)?),
        None => None,
    };
    #[cfg(feature = "rerun")]
    let mut both;
    let observer: &mut dyn Observer = if pictures { &mut capture } else { &mut () };
    #[cfg(feature = "rerun")]
    let observer: &mut dyn Observer = match live.as_mut() {
        Some(live) => {
            both = mpc_core::Both(observer, live);
            &mut both
        }
        None => observer,
    };
    let played = play(&setup, run, args.method.into(), args.seed, observer)?;
    #[cfg(feature = "rerun")]
    let sent = live.map(|live| {
        let (sent, error) = live.finish();
        if let Some(error) = error {
            eprintln!("warning: the live view stopped: {error}");
        }
        sent
    });
    let (mpc, random) = (&played.mpc, &played.random);

    let report = Report::new(run, args.seed, &setup.source, &played, &task);
    if let Some(file) = trajectory {
        let mut csv = trajectory_csv(&task, mpc);
        if let Some(identified) = &played.identified {
            let names: Vec<&str> = run.identify.iter().map(|e| e.name()).collect();
            csv = trajectory::with_estimates(csv, &names, &identified.estimates);
        }
        file.commit_bytes(csv.as_bytes())?;
    }
    if let Some(file) = poster {
        let readout =
            plot::Readout::of(&setup.model, &task, &capture.steps[args.plot_step]).map_err(|e| e.to_string())?;
        plot::poster(file, &readout, mpc, random, args.plot_step, &report)?;
    }
    #[cfg(feature = "rerun")]
    if recording.is_some() || viewer.is_some() {
        let threshold = task.success_threshold();
        let task = task.name();
        let model_scene = match scene {
            Some(_) => None,
            None => {
                let geoms = model_scene::ModelScene::new(&setup.model, &setup.task).map_err(|e| e.to_string())?;
                let poses = geoms.poses(&setup.model, &setup.task, mpc).map_err(|e| e.to_string())?;
                Some((geoms, poses))
            }
        };
        let fans = &capture.steps;
        let summary = report.table();
        let estimates = played.identified.as_ref().map(|identified| {
            let names = run.identify.iter().map(|e| e.name()).collect();
            (names, trajectory::estimates_per_step(&identified.estimates, mpc.steps.len()))
        });
        let data = recording::RunData { task, scene, model_scene, mpc, random, fans, threshold, summary, estimates };
        if let Some(file) = recording {
            recording::write(file, "mpc-swingup", &data)?;
            // On stderr, so `--json` output stays one clean object.
            eprintln!("wrote the recording {0}; open it with: rerun {0}", args.rrd.display());
        }
        if let Some(rec) = viewer {
            let to = args.connect.as_deref().unwrap_or("the spawned viewer");
            recording::send(rec, &data, sent.as_ref(), to)?;
            eprintln!("sent the recording to {to}");
        }
    }
    #[cfg(not(feature = "rerun"))]
    let _ = recording;
    if args.json {
        outln!("{}", report.json());
    } else {
        out!("{}", report.table());
    }
    Ok(())
}

/// `mpc tasks`: each task's name, its defaults and what success means.
fn list_tasks() {
    let width = mpc_core::TaskName::ALL.iter().map(|t| t.name().len()).max().unwrap_or(0);
    for task in mpc_core::TaskName::ALL {
        let d = task.defaults();
        let knots = if d.config.knots > 0 { format!(" knots {}", d.config.knots) } else { String::new() };
        let gradient =
            if d.config.gradient_iters > 0 { format!(" iLQR {}", d.config.gradient_iters) } else { String::new() };
        let (steps, h) = (d.steps, d.config.horizon);
        outln!("{:width$}  steps {steps:3}  H {h:3}{knots:9}{gradient:7}  {}", task.name(), task.summary());
    }
}

fn main() -> ExitCode {
    let args = args::parse();
    if let Err(message) = output::clean_up_on_interrupt() {
        eprintln!("error: {message}");
        return ExitCode::FAILURE;
    }
    let result = match &args.command {
        Some(args::Subcommand::Bench(bench)) => bench::run(bench),
        Some(args::Subcommand::Sweep(sweep)) => sweep::run(sweep),
        Some(args::Subcommand::Budget(budget)) => budget::run(budget),
        Some(args::Subcommand::Serve(serve)) => {
            output::stop_gracefully();
            serve::run(serve)
        }
        Some(args::Subcommand::Tasks) => {
            list_tasks();
            Ok(())
        }
        None => run(&args),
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
