//! The line a shard writes for each cell: the grid's identity and span, the cell, its
//! provenance and trajectory fingerprint, the table row and the very JSON line the
//! one-machine sweep prints for it (carried verbatim, so a merge prints it back byte for byte).

use super::{Cell, GridSpec};
use crate::provenance::Provenance;
use serde::{Deserialize, Serialize};

#[derive(Debug, Serialize, Deserialize)]
pub struct ShardLine {
    /// The grid's identity ([`super::Grid::id`]).
    pub grid: String,
    pub spec: GridSpec,
    /// The cell's place in the grid's order, and what it is.
    pub cell: usize,
    pub task: String,
    pub method: String,
    pub seed: u64,
    /// sha256 of the MPC episode's and the baseline's trajectories ([`crate::provenance::trajectory_sha256`]).
    pub trajectory_sha256: String,
    pub provenance: Provenance,
    /// The sweep table's row for the cell, as `mpc sweep` prints it.
    pub row: String,
    /// `mpc sweep --json`'s line for the cell, as a string: carried verbatim, so that
    /// `mpc merge --json` prints the very bytes.
    pub report: String,
}

impl ShardLine {
    /// The cell this line names.
    pub fn named_cell(&self) -> Cell {
        Cell { task: self.task.clone(), method: self.method.clone(), seed: self.seed }
    }

    /// The report without what differs between two honest runs of the same cell: the wall
    /// time and the thread count. Two lines of one cell agree when these and the
    /// trajectories' hashes are equal.
    pub fn result(&self) -> serde_json::Value {
        let mut value: serde_json::Value = serde_json::from_str(&self.report).unwrap_or_default();
        if let Some(map) = value.as_object_mut() {
            map.remove("wall_s");
            map.remove("threads");
        }
        value
    }

    pub fn to_line(&self) -> String {
        serde_json::to_string(self).expect("a shard line of plain numbers and strings serialises")
    }
}
