//! The grid `mpc sweep` plays, tasks x methods x seeds, as a thing of its own: its cells in
//! order, its identity (a hash of every flag and every cell), how it splits into shards
//! (`shard.rs`), the line a shard writes per cell (`line.rs`), and reading shards back
//! (`store.rs`) for `mpc sweep --resume` and `mpc merge`.

pub mod line;
pub mod merge;
pub mod shard;
pub mod store;
pub mod writer;

use clap::ValueEnum;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::episode_args::EpisodeArgs;
use mpc_core::Method;

/// What the grid spans; every shard line carries it, so `mpc merge` knows every cell.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct GridSpec {
    /// As `--tasks` (or `--task`, `--task-file`) named them.
    pub tasks: Vec<String>,
    /// As `--methods` names them (`cem`, `mppi`, `ps`).
    pub methods: Vec<String>,
    pub seeds: Vec<u64>,
}

/// One cell: one episode of one task, method and seed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Cell {
    pub task: String,
    pub method: String,
    pub seed: u64,
}

impl std::fmt::Display for Cell {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {} seed {}", self.task, self.method, self.seed)
    }
}

impl GridSpec {
    /// The cells in the grid's order: task by task, method by method, seed by seed (the
    /// order `mpc sweep` prints them in).
    pub fn cells(&self) -> Vec<Cell> {
        let mut cells = Vec::with_capacity(self.tasks.len() * self.methods.len() * self.seeds.len());
        for task in &self.tasks {
            for method in &self.methods {
                for &seed in &self.seeds {
                    cells.push(Cell { task: task.clone(), method: method.clone(), seed });
                }
            }
        }
        cells
    }
}

/// The flag's own name of a method, e.g. `ps`.
pub fn method_name(method: Method) -> String {
    method.to_possible_value().expect("no method is hidden").get_name().to_string()
}

/// The grid a sweep's flags describe: its span, the flags of each of its tasks, and its identity.
#[derive(Debug)]
pub struct Grid {
    pub spec: GridSpec,
    pub methods: Vec<Method>,
    /// The episode flags of each task, in `spec.tasks`' order.
    pub runs: Vec<EpisodeArgs>,
    /// sha256 over every flag of every task (threads aside), every cell, and each file
    /// task's text and compiled model.
    pub id: String,
}

impl Grid {
    /// The grid of `runs` (one per task, named `tasks`) x `methods` x `seeds`; an error
    /// only if MuJoCo cannot write a file task's model out to be hashed.
    pub fn new(
        tasks: Vec<String>,
        runs: Vec<EpisodeArgs>,
        methods: &[Method],
        seeds: &[u64],
    ) -> mpc_core::Result<Grid> {
        let spec =
            GridSpec { tasks, methods: methods.iter().map(|&m| method_name(m)).collect(), seeds: seeds.to_vec() };
        let mut hasher = Sha256::new();
        hasher.update(b"mpc sweep grid v1\n");
        hasher.update(serde_json::to_string(&spec).expect("names and numbers serialise"));
        for run in &runs {
            hasher.update(format!("\n{:?}", identity_of(run)));
            // a file task is what its file and its model say, not where they were loaded
            if let Some(loaded) = &run.loaded {
                hasher.update(b"\ntask file\n");
                hasher.update(loaded.file_text.as_deref().unwrap_or_default());
                hasher.update(b"\nmodel\n");
                hasher.update(loaded.model.to_mjb()?);
            }
        }
        let id = format!("{:x}", hasher.finalize());
        Ok(Grid { spec, methods: methods.to_vec(), runs, id })
    }

    /// Which task (in `spec.tasks`' order) the `i`-th cell plays.
    pub fn task_index(&self, i: usize) -> usize {
        i / (self.methods.len() * self.spec.seeds.len())
    }

    /// Which method (in `methods`' order) the `i`-th cell plays.
    pub fn method_index(&self, i: usize) -> usize {
        i / self.spec.seeds.len() % self.methods.len()
    }

    /// The `i`-th cell's task flags, method and seed.
    pub fn cell(&self, i: usize) -> (&EpisodeArgs, Method, u64) {
        (&self.runs[self.task_index(i)], self.methods[self.method_index(i)], self.spec.seeds[i % self.spec.seeds.len()])
    }

    /// The cells' count.
    pub fn len(&self) -> usize {
        self.runs.len() * self.methods.len() * self.spec.seeds.len()
    }
}

/// The flags that make a task's episodes what they are: all of them but the thread
/// count (any count gives the same bits), and without what was loaded (its model holds
/// an address: [`Grid::new`] hashes its bytes).
fn identity_of(run: &EpisodeArgs) -> EpisodeArgs {
    EpisodeArgs { threads: None, loaded: None, ..run.clone() }
}
