//! `mpc sweep --shard I/N [--out FILE] [--resume DIR]`: one slice of the grid, written as
//! shard lines (the sweep's own JSON line of each cell, wrapped with the grid's identity,
//! the cell, its provenance and trajectory hash) for `mpc merge` to put back together.

use std::collections::HashSet;
use std::path::Path;

use crate::grid::line::ShardLine;
use crate::grid::shard::{partition, ShardArg};
use crate::grid::writer::ShardOut;
use crate::grid::{store, Grid};
use crate::provenance::{trajectory_sha256, Provenance};
use crate::sweep_grid::SweepGrid;

/// Which slice to play and where its lines go.
pub struct ShardOutput<'a> {
    pub shard: ShardArg,
    /// `--out FILE`; stdout without it.
    pub out: Option<&'a Path>,
    /// `--resume DIR`.
    pub resume: Option<&'a Path>,
}

pub fn run(args: &ShardOutput<'_>, realtime: bool, prepared: &SweepGrid) -> anyhow::Result<()> {
    if realtime {
        return Err(anyhow::anyhow!(
            "--realtime episodes are not bitwise repeatable: they cannot be sharded or merged"
        ));
    }
    let grid = &prepared.grid;
    let (index, count) = args.shard.resolve(|name| std::env::var(name).ok())?;
    let costs: Vec<u128> = (0..grid.len()).map(|i| prepared.cost(i)).collect();
    let slice = partition(&costs, count);
    let done = match &args.resume {
        Some(dir) => complete_cells(dir, grid)?,
        None => HashSet::new(),
    };
    let mine: Vec<usize> = (0..grid.len()).filter(|&i| slice[i] == index).collect();
    let todo: Vec<usize> = mine.iter().copied().filter(|i| !done.contains(i)).collect();
    eprintln!(
        "shard {index}/{count} of grid {}: {} of {} cells, {} already complete",
        &grid.id[..12],
        mine.len(),
        grid.len(),
        mine.len() - todo.len()
    );
    let mut out = ShardOut::open(args.out, args.resume.is_some())?;
    let provenance = Provenance::here();
    let cells = grid.spec.cells();
    for i in todo {
        let (played, report, row) = prepared.play(i)?;
        let cell = &cells[i];
        let line = ShardLine {
            grid: grid.id.clone(),
            spec: grid.spec.clone(),
            cell: i,
            task: cell.task.clone(),
            method: cell.method.clone(),
            seed: cell.seed,
            trajectory_sha256: trajectory_sha256(&played),
            provenance: provenance.clone(),
            row,
            report: report.json(),
        };
        out.write_line(&line.to_line())?;
    }
    Ok(())
}

/// The cells of `grid` that `dir`'s shard files already hold whole lines of. Lines of
/// another grid there are an error: the folder belongs to another sweep.
fn complete_cells(dir: &Path, grid: &Grid) -> anyhow::Result<HashSet<usize>> {
    if !dir.is_dir() {
        return Err(anyhow::anyhow!("--resume {}: no such folder", dir.display()));
    }
    let found = store::read(&store::shard_files(&[dir.to_path_buf()])?)?.found;
    let cells = grid.spec.cells();
    let mut done = HashSet::new();
    for f in &found {
        if f.line.grid != grid.id || cells.get(f.line.cell) != Some(&f.line.named_cell()) {
            return Err(anyhow::anyhow!(
                "--resume {}: {} is a line of another grid ({}...); resume with the flags that made it, or into another folder",
                dir.display(),
                f.place(),
                f.line.grid.get(..12).unwrap_or(&f.line.grid)
            ));
        }
        done.insert(f.line.cell);
    }
    Ok(done)
}
