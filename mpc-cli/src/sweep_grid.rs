//! A sweep's grid ready to play: its cells' settings checked and their planner's
//! configuration built, once for each task and method, each task's model loaded once, and
//! any cell played into its report and table row (`mpc sweep`, its shards).

use crate::episode_args::EpisodeArgs;
use crate::grid::Grid;
use crate::play::{play, validated_config, Setup};
use crate::report::Report;
use crate::sweep_table;
use mpc_core::run::Played;
use mpc_core::{Method, PlannerConfig};

/// The grid and each task's loaded setup, every cell's settings checked first.
pub struct SweepGrid {
    pub grid: Grid,
    pub setups: Vec<Setup>,
    /// The planner's configuration of each task and method, task by task.
    configs: Vec<PlannerConfig>,
}

impl SweepGrid {
    /// The grid of `tasks` (`--tasks`; empty: the one task of `episode`) x `methods` x
    /// `seeds`, every cell's settings checked and every task's model loaded.
    pub fn prepare(
        tasks: &[String],
        episode: &EpisodeArgs,
        methods: &[Method],
        seeds: &[u64],
    ) -> anyhow::Result<SweepGrid> {
        let (names, runs): (Vec<String>, Vec<EpisodeArgs>) = if tasks.is_empty() {
            let name = match &episode.task_file {
                Some(path) => path.display().to_string(),
                None => episode.task.clone(),
            };
            (vec![name], vec![episode.clone()])
        } else {
            tasks.iter().map(|t| (t.clone(), episode.for_task(t))).unzip()
        };
        let configs: Vec<PlannerConfig> = (runs.iter())
            .flat_map(|run| methods.iter().map(move |&m| validated_config(run, m)))
            .collect::<Result<_, _>>()?;
        let setups = runs.iter().map(|run| Setup::load(run)?.with_plan_model(run)).collect::<Result<_, _>>()?;
        let grid = Grid::new(names, runs, methods, seeds)?;
        Ok(SweepGrid { grid, setups, configs })
    }

    /// The `i`-th cell's planner configuration.
    pub fn config(&self, i: usize) -> &PlannerConfig {
        &self.configs[self.grid.task_index(i) * self.grid.methods.len() + self.grid.method_index(i)]
    }

    /// The expected work of the `i`-th cell: control steps x samples x horizon x the plan
    /// call's passes (iterations, gradient iterations) x ensemble members. A proxy for its
    /// time that needs no run; the split balances it.
    pub fn cost(&self, i: usize) -> u128 {
        let (run, _, _) = self.grid.cell(i);
        let config = self.config(i);
        let passes = (config.iters + config.gradient_iters).max(1);
        let members = if run.ensemble.is_empty() { 1 } else { run.members.max(1) };
        [run.steps(), config.samples, config.horizon, passes, members]
            .iter()
            .fold(1u128, |c, &x| c.saturating_mul(x as u128))
    }

    /// Plays cell `i`: its episode and report, and the table's row for it.
    pub fn play(&self, i: usize) -> anyhow::Result<(Played, Report, String)> {
        let (run, _, seed) = self.grid.cell(i);
        let task = self.grid.task_index(i);
        let setup = &self.setups[task];
        let played = play(setup, run, self.config(i), seed, &mut ())?;
        let report = crate::report::of(run, seed, &setup.source, &played, &setup.task);
        let name = (self.grid.spec.tasks.len() > 1).then(|| self.grid.spec.tasks[task].as_str());
        let row = sweep_table::row(name, &report);
        Ok((played, report, row))
    }
}
