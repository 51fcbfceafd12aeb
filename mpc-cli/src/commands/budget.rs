//! `mpc budget`: how few rollouts still do the chapter's task. For each method and
//! preset, and each iteration count, the smallest N on a grid that swings up and holds
//! (upright_frac 1.00) on every seed. A benchmark: it reports, it judges nothing.

use clap::Args as ClapArgs;
use indicatif::ProgressBar;
use mpc_core::{Method, Preset, Task};
use serde::Serialize;

use crate::batch::{parse_seeds, progress_bar};
use crate::episode_args::EpisodeArgs;
use crate::play::{play, validated_config, Setup};

/// Find the fewest samples N that still do the task on every seed.
#[derive(Debug, ClapArgs)]
pub struct BudgetArgs {
    /// Seeds every N must pass: `0..=9`, `0..10` or `0,1,2`.
    #[arg(long, default_value = "0..=9", value_parser = parse_seeds)]
    pub seeds: std::vec::Vec<u64>,
    /// Methods, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "cem,mppi,ps")]
    pub methods: Vec<Method>,
    /// Presets, comma-separated: each row is a method with one preset's settings.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "chapter,spline,icem")]
    pub presets: Vec<Preset>,
    /// Sample counts N to try, smallest first.
    #[arg(long, value_delimiter = ',', default_value = "2,3,4,6,8,12,16,24,32,64")]
    pub sample_grid: Vec<usize>,
    /// Iteration counts to search at.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    pub iter_grid: Vec<usize>,
    /// Leave out the first rows: each method at the chapter's default (N 64, iters 2),
    /// the reference that the shares and the mean costs are read against.
    #[arg(long)]
    pub no_default: bool,
    #[command(flatten)]
    pub episode: EpisodeArgs,
    /// Print one JSON object per row, one per line, instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Accepted as `mpc` takes it: this command writes no recording either way (run one
    /// episode with `mpc` for a recording).
    #[arg(long)]
    pub no_rrd: bool,
}

/// One search's answer: the smallest passing N, or none on the grid.
#[derive(Debug, Serialize)]
pub struct Row {
    pub method: &'static str,
    /// The preset searched, or `default` for the chapter's own N and iters.
    pub preset: &'static str,
    pub iters: usize,
    /// The smallest N that held on every seed; `None` when no N on the grid did.
    pub samples: Option<usize>,
    /// Model (planner) `mj_step`s of one episode at that N, the mean over the seeds
    /// (they differ only when a gradient step's line search takes more tries on some).
    pub model_mj_steps: Option<u64>,
    /// `model_mj_steps` over the task's default episode's: what the first default row
    /// that held measured, else N x H x iters rollouts of every control step.
    pub share_of_default: Option<f64>,
    /// Means over the seeds at that N.
    pub mean_cost: Option<f64>,
    pub first_upright_mean: Option<f64>,
    pub wall_ms_mean: Option<f64>,
    /// The seeds every N had to pass.
    pub seeds: usize,
}

/// What all seeds gave at one N: `None` as soon as one seed did not hold.
struct Passed {
    model_mj_steps: u64,
    mean_cost: f64,
    first_upright_mean: f64,
    wall_ms_mean: f64,
}

/// One row to find: `method` with `preset`'s settings at `iters`, over N in `grid`.
struct Search {
    label: &'static str,
    preset: Preset,
    method: Method,
    iters: usize,
    grid: Vec<usize>,
}

/// The episode flags of one try: `preset` with N and iters as given on the command line.
fn run_for(args: &BudgetArgs, preset: Preset, samples: usize, iters: usize) -> EpisodeArgs {
    let mut run = args.episode.clone();
    (run.preset, run.planner.samples, run.planner.iters) = (Some(preset), Some(samples), Some(iters));
    run
}

fn try_samples(
    run: &EpisodeArgs,
    method: Method,
    seeds: &[u64],
    setup: &Setup,
    bar: &ProgressBar,
) -> anyhow::Result<Option<Passed>> {
    let (mut cost, mut first, mut wall, mut model_mj_steps) = (0.0, 0.0, 0.0, 0);
    let config = validated_config(run, method)?;
    for &seed in seeds {
        bar.set_message(format!(
            "{method} N {} iters {} seed {seed}",
            run.planner.samples.unwrap_or(0),
            run.planner.iters.unwrap_or(0)
        ));
        let played = play(setup, run, &config, seed, &mut ())?;
        let metrics = played.mpc.metrics(setup.task.success_threshold());
        if !setup.task.succeeded(&played.mpc.steps) {
            return Ok(None);
        }
        let up = metrics.first_upright_step.unwrap_or(0);
        (cost, first, wall) = (cost + metrics.mean_cost, first + up as f64, wall + played.wall_s);
        model_mj_steps += played.mpc.sim_mj_steps;
    }
    let n = seeds.len() as f64;
    Ok(Some(Passed {
        model_mj_steps: (model_mj_steps as f64 / n).round() as u64,
        mean_cost: cost / n,
        first_upright_mean: first / n,
        wall_ms_mean: 1e3 * wall / n,
    }))
}

pub fn run(args: &BudgetArgs) -> anyhow::Result<()> {
    let (planner, preset) = (&args.episode.planner, args.episode.preset);
    let given =
        [("samples", planner.samples.is_some()), ("iters", planner.iters.is_some()), ("preset", preset.is_some())];
    if let Some((flag, _)) = given.iter().find(|(_, given)| *given) {
        return Err(anyhow::anyhow!("budget sets --{flag} itself: use --sample-grid, --iter-grid and --presets"));
    }
    if args.sample_grid.is_empty() || args.iter_grid.is_empty() {
        return Err(anyhow::anyhow!("--sample-grid and --iter-grid need at least one value each"));
    }
    let default = args.episode.task_defaults()?.config;
    let defaults = (!args.no_default).then(|| args.methods.iter()).into_iter().flatten().map(|&method| Search {
        label: "default",
        preset: Preset::Chapter,
        method,
        iters: default.iters,
        grid: vec![default.samples],
    });
    let searches: Vec<Search> = (defaults)
        .chain(args.presets.iter().flat_map(|&preset| {
            args.methods.iter().flat_map(move |&method| {
                let label = preset.name();
                args.iter_grid.iter().map(move |&iters| Search {
                    label,
                    preset,
                    method,
                    iters,
                    grid: args.sample_grid.clone(),
                })
            })
        }))
        .collect();
    for search in &searches {
        for &samples in &search.grid {
            validated_config(&run_for(args, search.preset, samples, search.iters), search.method)?;
        }
    }
    let setup = Setup::load(&args.episode)?.with_plan_model(&args.episode)?;
    // The shares' reference: the default's model work, N x H rollouts of every control
    // step's iterations; the first default row that passes replaces it with what it
    // measured, which is the same number unless a gradient step adds its own.
    // (in the planner's physics steps: fewer at a coarser --plan-timestep)
    let mut default_steps =
        (args.episode.steps() * setup.plan_frame_skip()? * default.horizon * default.samples * default.iters) as f64;
    let mut measured_default = false;

    let bar = progress_bar(searches.len());
    if !args.json {
        outln!(
            "{:<10}{:<9}{:>6}{:>6}{:>17}{:>9}{:>11}{:>15}{:>12}",
            "method",
            "preset",
            "iters",
            "N",
            "model mj_steps",
            "share",
            "mean cost",
            "first upright",
            "wall ms"
        );
    }
    for search in searches {
        let mut found = None;
        for &samples in &search.grid {
            let run = run_for(args, search.preset, samples, search.iters);
            if let Some(passed) = try_samples(&run, search.method, &args.seeds, &setup, &bar)? {
                found = Some((samples, passed));
                break;
            }
        }
        if let (false, "default", Some((_, passed))) = (measured_default, search.label, &found) {
            (default_steps, measured_default) = (passed.model_mj_steps as f64, true);
        }
        let row = row(&search, found, default_steps, args.seeds.len());
        if args.json {
            bar.suspend(|| outln!("{}", serde_json::to_string(&row).expect("plain numbers serialise")));
        } else {
            bar.suspend(|| outln!("{}", table_line(&row, search.grid.iter().max().copied().unwrap_or(0))));
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(())
}

fn row(search: &Search, found: Option<(usize, Passed)>, default_steps: f64, seeds: usize) -> Row {
    let (samples, passed) = match found {
        Some((n, p)) => (Some(n), Some(p)),
        None => (None, None),
    };
    Row {
        method: search.method.name(),
        preset: search.label,
        iters: search.iters,
        samples,
        model_mj_steps: passed.as_ref().map(|p| p.model_mj_steps),
        share_of_default: passed.as_ref().map(|p| p.model_mj_steps as f64 / default_steps),
        mean_cost: passed.as_ref().map(|p| p.mean_cost),
        first_upright_mean: passed.as_ref().map(|p| p.first_upright_mean),
        wall_ms_mean: passed.as_ref().map(|p| p.wall_ms_mean),
        seeds,
    }
}

fn table_line(row: &Row, largest: usize) -> String {
    let head = format!("{:<10}{:<9}{:>6}", row.method.to_uppercase(), row.preset, row.iters);
    match (
        row.samples,
        row.model_mj_steps,
        row.share_of_default,
        row.mean_cost,
        row.first_upright_mean,
        row.wall_ms_mean,
    ) {
        (Some(n), Some(steps), Some(share), Some(cost), Some(first), Some(wall)) => {
            format!("{head}{n:>6}{steps:>17}{:>8.1}%{cost:>11.3}{first:>15.1}{wall:>12.1}", 100.0 * share)
        }
        _ => format!("{head}{:>6}   no N up to {largest} held all {} seeds", "-", row.seeds),
    }
}
