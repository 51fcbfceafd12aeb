//! `mpc merge DIR...`: the shards of a grid (`mpc sweep --shard`) put back together, the
//! same table (or, with `--json`, the same lines in the grid's order) that `mpc sweep`
//! prints on one machine; where the shards came from goes to stderr.

use std::path::PathBuf;

use clap::Args as ClapArgs;

use crate::grid::{merge::merge, store};
use crate::sweep_table;

/// Put the shards of a sweep back together.
#[derive(Debug, ClapArgs)]
pub struct MergeArgs {
    /// Folders of shard files (`*.jsonl`), or shard files.
    #[arg(required = true, value_name = "DIR")]
    pub paths: Vec<PathBuf>,
    /// Print the sweep's JSON lines (as `mpc sweep --json` does) instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Merge shards of different builds or MuJoCo libraries anyway; the table is then not one build's.
    #[arg(long)]
    pub mixed_builds: bool,
}

pub fn run(args: &MergeArgs) -> anyhow::Result<()> {
    let files = store::shard_files(&args.paths)?;
    if files.is_empty() {
        let named: Vec<String> = args.paths.iter().map(|p| p.display().to_string()).collect();
        return Err(anyhow::anyhow!("no shard files (*.jsonl) in {}", named.join(" ")));
    }
    let store = store::read(&files)?;
    let merged = merge(&store, args.mixed_builds)?;
    if args.json {
        merged.cells.iter().for_each(|f| outln!("{}", f.line.report));
    } else {
        outln!("{}", sweep_table::header(&merged.spec.tasks));
        merged.cells.iter().for_each(|f| outln!("{}", f.line.row));
    }
    let count = |m: &std::collections::BTreeMap<String, usize>| {
        m.iter().map(|(k, n)| format!("{k} ({n} cells)")).collect::<Vec<_>>().join("; ")
    };
    eprintln!(
        "merged {} cells of grid {}... from {} files; CPUs: {}",
        merged.cells.len(),
        &merged.grid[..merged.grid.len().min(12)],
        files.len(),
        count(&merged.cpus)
    );
    if merged.builds.len() == 1 {
        eprintln!("one build: {}", count(&merged.builds));
    } else {
        eprintln!(
            "warning: {} different builds or MuJoCo libraries: {}; this table is NOT one build's",
            merged.builds.len(),
            count(&merged.builds)
        );
    }
    Ok(())
}
