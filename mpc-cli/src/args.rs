//! The command line: the chapter's flags, with its defaults.

use std::path::PathBuf;

use clap::{Parser, ValueEnum};
use mpc_core::{Method, PlannerConfig};

/// Where every run writes its recording unless told otherwise, as the chapter does.
pub const DEFAULT_RRD: &str = "outputs/ch3.9-mpc/mpc.rrd";

/// Sampling-based MPC (CEM / MPPI) swings a cartpole up by planning through MuJoCo,
/// with zero learning. Prints the chapter's table: the planner against a no-plan
/// random baseline from the same start.
#[derive(Debug, Parser)]
#[command(name = "mpc", version, about, args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<Subcommand>,
    /// Seed of the planner's noise (the baseline uses its own stream of the same seed).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// How scores update the sampling mean: CEM refits to the elites, MPPI takes a softmax-weighted mean, PS keeps the best.
    #[arg(long, value_enum, default_value_t = MethodArg::Cem)]
    pub method: MethodArg,
    #[command(flatten)]
    pub run: RunArgs,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Where the Rerun recording goes (open it with `rerun FILE`).
    #[arg(long, value_name = "FILE.rrd", default_value = DEFAULT_RRD, conflicts_with = "no_rrd")]
    pub rrd: PathBuf,
    /// Write no recording.
    #[arg(long)]
    pub no_rrd: bool,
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

/// The flags every episode takes, whichever command plays it.
#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    /// Look-ahead H, control steps.
    #[arg(long, default_value_t = 25)]
    pub horizon: usize,
    /// Sampled sequences N per iteration.
    #[arg(long, default_value_t = 64)]
    pub samples: usize,
    /// Refinement iterations per control step.
    #[arg(long, default_value_t = 2)]
    pub iters: usize,
    /// Sampling std at the start of every plan call.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub init_std: f64,
    /// CEM elite fraction, in (0, 1].
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    pub elite_frac: f64,
    /// MPPI softmax temperature, > 0.
    #[arg(long, default_value_t = 0.25, allow_negative_numbers = true)]
    pub temperature: f64,
    /// Episode length, control steps (50 Hz).
    #[arg(long, default_value_t = 120)]
    pub steps: usize,
    /// Cripple the planner: `horizon` sets H = 3, `samples` sets N = 3.
    #[arg(long = "break", value_enum)]
    pub break_: Option<Break>,
    /// MJCF model [default: assets/cartpole.xml, found from the current directory upward].
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Where the physics runs. Only the CPU is bitwise deterministic, and the only one here.
    #[arg(long, value_enum, default_value_t = Device::Cpu)]
    pub device: Device,
    /// Rollout threads [default: the machine's available parallelism]. Any count gives the same bits.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub threads: Option<u32>,
}

#[derive(Debug, clap::Subcommand)]
pub enum Subcommand {
    /// Time the floor, a rollout, a plan call and whole episodes; write wallclock.csv.
    Bench(crate::bench::BenchArgs),
    /// Run a grid of seeds x methods and print one table (or one JSON object per run).
    Sweep(crate::sweep::SweepArgs),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    Cem,
    Mppi,
    /// Predictive sampling, MJPC's default: the nominal is a candidate, the best wins.
    Ps,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Method {
        match m {
            MethodArg::Cem => Method::Cem,
            MethodArg::Mppi => Method::Mppi,
            MethodArg::Ps => Method::Ps,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Break {
    Horizon,
    Samples,
}

impl Break {
    pub fn name(self) -> &'static str {
        match self {
            Break::Horizon => "horizon",
            Break::Samples => "samples",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Device {
    Cpu,
}

impl RunArgs {
    /// The rollout thread count: `--threads`, or the machine's available parallelism.
    pub fn threads(&self) -> usize {
        match self.threads {
            Some(n) => n as usize,
            None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        }
    }

    /// The planner configuration these flags ask for with `method`, `--break` applied.
    pub fn planner_config(&self, method: Method) -> PlannerConfig {
        let mut config = PlannerConfig {
            method,
            horizon: self.horizon,
            samples: self.samples,
            iters: self.iters,
            init_std: self.init_std,
            elite_frac: self.elite_frac,
            temperature: self.temperature,
            ..PlannerConfig::default()
        };
        match self.break_ {
            Some(Break::Horizon) => config.horizon = 3,
            Some(Break::Samples) => config.samples = 3,
            None => {}
        }
        config
    }
}
