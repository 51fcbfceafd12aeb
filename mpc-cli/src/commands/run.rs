//! The plain `mpc` run: one episode of the task against the no-plan baseline, printed
//! as a table or one JSON object, with its optional outputs (the trajectory, the
//! recording, a live viewer, the poster).

use std::path::{Path, PathBuf};

use clap::Args as ClapArgs;
#[cfg(feature = "rerun")]
use mpc_core::Task;
use mpc_core::{Method, Observer};

use crate::capture::FanOutCapture;
use crate::episode_args::EpisodeArgs;
#[cfg(feature = "rerun")]
use crate::model_scene::ModelScene;
use crate::output::PendingFile;
use crate::play::{play, validated_config, Setup};
use crate::plot;
#[cfg(feature = "rerun")]
use crate::recording;
use crate::report;
#[cfg(feature = "rerun")]
use crate::scene::Scene;
#[cfg(feature = "rerun")]
use crate::trajectory::estimates_per_step;
use crate::trajectory::{trajectory_csv, with_estimates};

/// Where every run writes its recording unless told otherwise, as the chapter does.
pub const DEFAULT_RRD: &str = "outputs/ch3.9-mpc/mpc.rrd";

/// The address `--connect` streams to when it names none: a viewer started with `rerun`.
pub const DEFAULT_VIEWER: &str = "rerun+http://127.0.0.1:9876/proxy";

/// The plain run's flags: the seed and method, the episode flags, and the outputs.
#[derive(Debug, ClapArgs)]
pub struct RunArgs {
    /// Seed of the planner's noise (the baseline uses its own stream of the same seed).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// How scores update the sampling mean: CEM refits to the elites, MPPI takes a softmax-weighted mean, PS keeps the best [default: the task's; cem].
    #[arg(long, value_enum)]
    pub method: Option<Method>,
    #[command(flatten)]
    pub episode: EpisodeArgs,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Where the Rerun recording goes (open it with `rerun FILE`).
    #[arg(long, value_name = "FILE.rrd", default_value = DEFAULT_RRD, conflicts_with = "no_rrd")]
    pub rrd: PathBuf,
    /// Write no recording.
    #[arg(long)]
    pub no_rrd: bool,
    /// Also send the recording to a running Rerun viewer (default address: one started with `rerun`), when the episode ends.
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = DEFAULT_VIEWER)]
    pub connect: Option<String>,
    /// Also start a Rerun viewer (`rerun` on PATH) and send it the recording when the episode ends.
    #[arg(long, conflicts_with = "connect")]
    pub spawn: bool,
    /// Sampled plans shown per control step in the recording and the poster.
    #[arg(long, default_value_t = 18)]
    pub fan_out: usize,
    /// Draw the chapter's "see it work" poster as SVG: the fan-out at one plan step and the realised swing-up.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// The control step whose fan-out the poster shows.
    #[arg(long, default_value_t = 0)]
    pub plot_step: usize,
    /// Write the realised MPC episode as CSV (step,action,x,theta,xdot,thetadot,cost,upright_cos).
    #[arg(long, value_name = "FILE.csv")]
    pub trajectory: Option<PathBuf>,
}

/// The recording to write, reserved before the episode runs.
fn reserve_recording(args: &RunArgs) -> anyhow::Result<Option<PendingFile>> {
    if args.no_rrd {
        return Ok(None);
    }
    if cfg!(feature = "rerun") {
        PendingFile::reserve(&args.rrd).map(Some)
    } else if args.rrd != Path::new(DEFAULT_RRD) {
        Err(anyhow::anyhow!("this mpc was built without the `rerun` feature: --rrd is not available"))
    } else {
        Ok(None)
    }
}

pub fn run(args: &RunArgs) -> anyhow::Result<()> {
    let episode = &args.episode;
    let method = episode.method(args.method)?;
    let config = validated_config(episode, method)?;
    if args.plot.is_some() && episode.realtime {
        return Err(anyhow::anyhow!("--plot draws the planner's fan-out, which a --realtime run does not record"));
    }
    if args.plot.is_some() && args.plot_step >= episode.steps() {
        return Err(anyhow::anyhow!(
            "--plot-step {} is past the episode's last step ({})",
            args.plot_step,
            episode.steps() - 1
        ));
    }
    // A bad viewer address fails first, before any output is reserved.
    #[cfg(feature = "rerun")]
    let viewer = recording::viewer("mpc-swingup", args.connect.as_deref(), args.spawn)?;
    #[cfg(not(feature = "rerun"))]
    if args.connect.is_some() || args.spawn {
        return Err(anyhow::anyhow!(
            "this mpc was built without the `rerun` feature: --connect and --spawn are not available"
        ));
    }
    // Reserve every output before the episode, so a bad path fails in milliseconds.
    let trajectory = args.trajectory.as_deref().map(PendingFile::reserve).transpose()?;
    let recording = reserve_recording(args)?;
    let poster = args.plot.as_deref().map(PendingFile::reserve).transpose()?;

    let setup = Setup::load(episode)?.with_plan_model(episode)?;
    let task = setup.task.clone();
    #[cfg(feature = "rerun")]
    let pictures = recording.is_some() || poster.is_some() || viewer.is_some();
    #[cfg(not(feature = "rerun"))]
    let pictures = recording.is_some() || poster.is_some();
    let mut capture = FanOutCapture::new(args.fan_out);
    #[cfg(feature = "rerun")]
    let scene = Scene::of(&setup.model, &task)?;
    #[cfg(feature = "rerun")]
    let mut live = match &viewer {
        Some(rec) => {
            Some(recording::LiveView::start(rec, task.builtin(), task.success_threshold(), setup.model.nu(), scene)?)
        }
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
    let played = play(&setup, episode, &config, args.seed, observer)?;
    #[cfg(feature = "rerun")]
    let sent = live.map(|live| {
        let (sent, error) = live.finish();
        if let Some(error) = error {
            eprintln!("warning: the live view stopped: {error}");
        }
        sent
    });
    let (mpc, random) = (&played.mpc, &played.random);

    let report = report::of(episode, args.seed, &setup.source, &played, &task);
    if let Some(file) = trajectory {
        let mut csv = trajectory_csv(&task, mpc);
        if let Some(identified) = &played.identified {
            let names: Vec<&str> = episode.identify.iter().map(|e| e.name()).collect();
            csv = with_estimates(csv, &names, &identified.estimates);
        }
        file.commit_bytes(csv.as_bytes())?;
    }
    if let Some(file) = poster {
        let readout = plot::Readout::of(&setup.model, &task, &capture.steps[args.plot_step])?;
        plot::poster(file, &readout, mpc, random, args.plot_step, &report)?;
    }
    #[cfg(feature = "rerun")]
    if recording.is_some() || viewer.is_some() {
        let threshold = task.success_threshold();
        let task = task.builtin();
        let model_scene = match scene {
            Some(_) => None,
            None => Some(ModelScene::recorded(&setup.model, &setup.task, mpc)?),
        };
        let fans = &capture.steps;
        let summary = report::table(&report);
        let estimates = played.identified.as_ref().map(|identified| {
            let names = episode.identify.iter().map(|e| e.name()).collect();
            (names, estimates_per_step(&identified.estimates, mpc.steps.len()))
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
        out!("{}", report::table(&report));
    }
    Ok(())
}
