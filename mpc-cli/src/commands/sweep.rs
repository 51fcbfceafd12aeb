//! `mpc sweep`: the chapter's claims as a grid, "seeds 0, 1, 2 all swing up, for both
//! CEM and MPPI", and its break experiments, one row per run.

use clap::Args as ClapArgs;

use crate::batch::{parse_seeds, progress_bar};
use crate::episode_args::{EpisodeArgs, MethodArg};
use crate::play::{play, validated_config, Setup};
use crate::report::Report;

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
    pub episode: EpisodeArgs,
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
        validated_config(&args.episode, m.into())?;
    }
    let setup = Setup::load(&args.episode)?.with_plan_model(&args.episode)?;
    let runs: Vec<(MethodArg, u64)> =
        args.methods.iter().flat_map(|&m| args.seeds.iter().map(move |&s| (m, s))).collect();
    let bar = progress_bar(runs.len());
    let brk = args.episode.break_.map(|b| format!(" --break {}", b.name())).unwrap_or_default();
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
        let played = play(&setup, &args.episode, method.into(), seed, &mut ())?;
        let report = Report::new(&args.episode, seed, &setup.source, &played, &setup.task);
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
