//! `mpc sweep`: the chapter's claims as a grid, "seeds 0, 1, 2 all swing up, for both
//! CEM and MPPI", and its break experiments, one row per run. With `--shard`, `--out`
//! or `--resume` it plays a slice of the grid and writes shard lines ([`super::sweep_shard`]).

use std::path::PathBuf;

use clap::Args as ClapArgs;

use crate::batch::{parse_seeds, progress_bar};
use crate::episode_args::{EpisodeArgs, MethodArg};
use crate::grid::shard::{parse_shard, ShardArg};
use crate::grid::Grid;
use crate::play::{play, validated_config, Played, Setup};
use crate::report::Report;
use crate::sweep_table;

/// Run a grid of tasks x seeds x methods.
#[derive(Debug, ClapArgs)]
pub struct SweepArgs {
    /// Seeds: `0..=2`, `0..3` or `0,1,2`.
    #[arg(long, default_value = "0..=2", value_parser = parse_seeds)]
    pub seeds: std::vec::Vec<u64>,
    /// Methods, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "cem,mppi")]
    pub methods: Vec<MethodArg>,
    /// Tasks, comma-separated, as `--task` names them: one grid of tasks x methods x seeds,
    /// each task with its own defaults (the table gains a task column with more than one).
    #[arg(long, value_name = "TASK,...", value_delimiter = ',', conflicts_with_all = ["task", "task_file"])]
    pub tasks: Vec<String>,
    #[command(flatten)]
    pub episode: EpisodeArgs,
    /// Print one JSON object per run, one per line, instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Accepted as `mpc` takes it: this command writes no recording either way (run one
    /// episode with `mpc` for a recording).
    #[arg(long)]
    pub no_rrd: bool,
    /// Play only the I-th (from 0) of N slices of the grid, balanced by expected work, and
    /// write shard lines for `mpc merge`; `slurm` takes I and N from a job array's
    /// SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT (docs/cluster.md).
    #[arg(long, value_name = "I/N|slurm", value_parser = parse_shard)]
    pub shard: Option<ShardArg>,
    /// Write the shard lines to FILE, each on disk before the next cell starts (stdout without it).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Skip the cells this grid already has complete in DIR's `*.jsonl` files (a half-run
    /// grid is finished, not restarted); `--out` is then appended to.
    #[arg(long, value_name = "DIR")]
    pub resume: Option<PathBuf>,
}

impl SweepArgs {
    /// Whether this run writes shard lines instead of the table or the plain JSON lines.
    fn sharded(&self) -> bool {
        self.shard.is_some() || self.out.is_some() || self.resume.is_some()
    }
}

/// The grid and each task's loaded setup, every cell's settings checked first.
pub struct Prepared {
    pub grid: Grid,
    pub setups: Vec<Setup>,
}

impl Prepared {
    fn new(args: &SweepArgs) -> Result<Prepared, String> {
        let (names, runs): (Vec<String>, Vec<EpisodeArgs>) = if args.tasks.is_empty() {
            let name = match &args.episode.task_file {
                Some(path) => path.display().to_string(),
                None => args.episode.task.clone(),
            };
            (vec![name], vec![args.episode.clone()])
        } else {
            args.tasks.iter().map(|t| (t.clone(), args.episode.for_task(t))).unzip()
        };
        for run in &runs {
            for &m in &args.methods {
                validated_config(run, m.into())?;
            }
        }
        let setups = runs.iter().map(|run| Setup::load(run)?.with_plan_model(run)).collect::<Result<_, _>>()?;
        Ok(Prepared { grid: Grid::new(names, runs, &args.methods, &args.seeds), setups })
    }

    /// Plays cell `i`: its episode and report, and the table's row for it.
    pub fn play(&self, i: usize) -> Result<(Played, Report, String), String> {
        let (run, method, seed) = self.grid.cell(i);
        let task = self.grid.task_index(i);
        let setup = &self.setups[task];
        let played = play(setup, run, method.into(), seed, &mut ())?;
        let report = Report::new(run, seed, &setup.source, &played, &setup.task);
        let name = (self.grid.spec.tasks.len() > 1).then(|| self.grid.spec.tasks[task].as_str());
        let row = sweep_table::row(name, &report);
        Ok((played, report, row))
    }
}

pub fn run(args: &SweepArgs) -> Result<(), String> {
    let prepared = Prepared::new(args)?;
    if args.sharded() {
        return super::sweep_shard::run(args, &prepared);
    }
    let grid = &prepared.grid;
    let bar = progress_bar(grid.len());
    if !args.json {
        outln!("{}", sweep_table::header(grid.spec.tasks.len() > 1));
    }
    for (i, cell) in grid.spec.cells().iter().enumerate() {
        bar.set_message(cell.to_string());
        let (_, report, row) = prepared.play(i)?;
        if args.json {
            bar.suspend(|| outln!("{}", report.json()));
        } else {
            bar.suspend(|| outln!("{row}"));
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok(())
}
