//! `mpc sweep`: the chapter's claims as a grid, "seeds 0, 1, 2 all swing up, for both
//! CEM and MPPI", and its break experiments, one row per run. With `--shard`, `--out`
//! or `--resume` it plays a slice of the grid and writes shard lines ([`super::sweep_shard`]).

use std::path::PathBuf;

use clap::Args as ClapArgs;

use super::sweep_shard::ShardOutput;
use crate::batch::{parse_seeds, progress_bar};
use crate::episode_args::EpisodeArgs;
use crate::grid::shard::{parse_shard, ShardArg};
use crate::sweep_grid::SweepGrid;
use crate::sweep_table;
use mpc_core::Method;

/// Run a grid of tasks x seeds x methods.
#[derive(Debug, ClapArgs)]
pub struct SweepArgs {
    /// Seeds: `0..=2`, `0..3` or `0,1,2`.
    #[arg(long, default_value = "0..=2", value_parser = parse_seeds)]
    pub seeds: std::vec::Vec<u64>,
    /// Methods, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "cem,mppi")]
    pub methods: Vec<Method>,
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

pub fn run(args: &SweepArgs) -> anyhow::Result<()> {
    let prepared = SweepGrid::prepare(&args.tasks, &args.episode, &args.methods, &args.seeds)?;
    if args.sharded() {
        let shard = args.shard.unwrap_or(ShardArg::Fixed { index: 0, count: 1 });
        let out = ShardOutput { shard, out: args.out.as_deref(), resume: args.resume.as_deref() };
        return super::sweep_shard::run(&out, args.episode.realtime, &prepared);
    }
    let grid = &prepared.grid;
    let bar = progress_bar(grid.len());
    if !args.json {
        outln!("{}", sweep_table::header(&grid.spec.tasks));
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
