//! `pendulum-swingup`: one episode of the torque-limited pendulum swing-up, planned by
//! `mpc-core`, against a random baseline from the same start.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use mpc_core::{run_random, Data, Method, Metrics, Model, PlannerConfig, Task};
use pendulum_swingup::{model_path, swing_up, Pendulum};

/// Swings a torque-limited pendulum up by sampling-based MPC through MuJoCo, and prints
/// mean cost, upright fraction (last quarter) and first upright step, against random actions.
#[derive(Debug, Parser)]
#[command(name = "pendulum-swingup", about)]
struct Args {
    /// Seed of the planner's noise (the baseline draws its own stream of the same seed).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// cem, mppi or ps.
    #[arg(long, default_value_t = Method::Cem)]
    method: Method,
    /// Look-ahead H, control steps.
    #[arg(long, default_value_t = PlannerConfig::default().horizon)]
    horizon: usize,
    /// Sampled sequences N per iteration.
    #[arg(long, default_value_t = PlannerConfig::default().samples)]
    samples: usize,
    /// Episode length, control steps (50 Hz).
    #[arg(long, default_value_t = 250)]
    steps: usize,
    /// Planner threads.
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// MJCF model [default: the workspace's assets/pendulum.xml].
    #[arg(long)]
    model: Option<PathBuf>,
}

fn row(name: &str, m: &Metrics) -> String {
    let first = m.first_upright_step.map_or("never".to_string(), |s| s.to_string());
    format!("{name:<8} {:>9.3} {:>13.2} {:>19}", m.mean_cost, m.upright_frac, first)
}

fn run(args: &Args) -> mpc_core::Result<()> {
    let model = Model::from_xml(args.model.clone().unwrap_or_else(model_path))?;
    let task = Pendulum::new(&model)?;
    let config =
        PlannerConfig { method: args.method, horizon: args.horizon, samples: args.samples, ..PlannerConfig::default() };
    let mpc = swing_up(&model, &task, &config, args.steps, args.seed, args.threads)?;
    let random = run_random(&mut Data::new(&model)?, &task, args.steps, args.seed)?;
    let threshold = task.success_threshold();
    println!(
        "pendulum swing-up, {} N={} H={} iters={}, {} steps, seed {}",
        config.method, config.samples, config.horizon, config.iters, args.steps, args.seed
    );
    println!("{:<8} {:>9} {:>13} {:>19}", "", "mean cost", "upright frac", "first upright step");
    println!("{}", row(config.method.name(), &mpc.metrics(threshold)));
    println!("{}", row("random", &random.metrics(threshold)));
    Ok(())
}

fn main() -> ExitCode {
    match run(&Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
