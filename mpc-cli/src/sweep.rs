//! `mpc sweep`: the chapter's claims as a grid, "seeds 0, 1, 2 all swing up, for both
//! CEM and MPPI", and its break experiments, one row per run.

use std::io::IsTerminal;

use clap::Args as ClapArgs;
use indicatif::{ProgressBar, ProgressStyle};

use crate::args::{MethodArg, RunArgs};
use crate::play::{play, validated_config, Setup};
use crate::report::Report;

/// Seeds as `A..=B`, `A..B` or a comma list.
pub fn parse_seeds(s: &str) -> Result<Vec<u64>, String> {
    let num = |t: &str| t.trim().parse::<u64>().map_err(|e| format!("`{t}` is not a seed: {e}"));
    let seeds: Vec<u64> = if let Some((a, b)) = s.split_once("..=") {
        (num(a)?..=num(b)?).collect()
    } else if let Some((a, b)) = s.split_once("..") {
        (num(a)?..num(b)?).collect()
    } else {
        s.split(',').map(num).collect::<Result<_, _>>()?
    };
    match seeds.len() {
        0 => Err(format!("`{s}` names no seed")),
        n if n > 100_000 => Err(format!("`{s}` names {n} seeds; at most 100000")),
        _ => Ok(seeds),
    }
}

/// A bar on stderr for `len` runs when stderr is a terminal; a hidden one otherwise, so
/// logs and pipes get no control characters.
pub fn progress_bar(len: usize) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    bar.set_style(ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}").expect("a valid template"));
    bar
}

/// Run a grid of seeds x methods.
#[derive(Debug, ClapArgs)]
pub struct SweepArgs {
    /// Seeds: `0..=2`, `0..3` or `0,1,2`.
    #[arg(long, default_value = "0..=2", value_parser = parse_seeds)]
    pub seeds: std::vec::Vec<u64>,
    /// Methods, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "cem,mppi")]
    pub methods: Vec<MethodArg>,
    #[command(flatten)]
    pub run: RunArgs,
    /// Print one JSON object per run, one per line, instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Accepted as `mpc` takes it: this command writes no recording either way (run one
    /// episode with `mpc` for a recording).
    #[arg(long)]
    pub no_rrd: bool,
}

pub fn run(args: &SweepArgs) -> Result<(), String> {
    for &m in &args.methods {
        validated_config(&args.run, m.into())?;
    }
    let setup = Setup::load(&args.run)?.with_plan_model(&args.run)?;
    let runs: Vec<(MethodArg, u64)> =
        args.methods.iter().flat_map(|&m| args.seeds.iter().map(move |&s| (m, s))).collect();
    let bar = progress_bar(runs.len());
    let brk = args.run.break_.map(|b| format!(" --break {}", b.name())).unwrap_or_default();
    if !args.json {
        outln!(
            "{:<22}{:>6}{:>11}{:>14}{:>15}{:>15}",
            "method",
            "seed",
            "mean cost",
            "upright frac",
            "first upright",
            "random cost"
        );
    }
    for (method, seed) in runs {
        bar.set_message(format!("{:?} seed {seed}", method));
        let played = play(&setup, &args.run, method.into(), seed, &mut ())?;
        let report = Report::new(&args.run, seed, &setup.source, &played, &setup.task);
        if args.json {
            bar.suspend(|| outln!("{}", report.json()));
        } else {
            let first = report.mpc.first_upright_step.map_or("never".into(), |t| t.to_string());
            let name = format!("{}{brk}", report.method.to_uppercase());
            bar.suspend(|| {
                outln!(
                    "{name:<22}{seed:>6}{:>11.3}{:>14.2}{first:>15}{:>15.3}",
                    report.mpc.mean_cost,
                    report.mpc.upright_frac,
                    report.random.mean_cost
                )
            });
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(())
}
