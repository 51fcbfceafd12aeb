//! A sweep's grid ready to play: its cells' settings checked, each task's model loaded
//! once, and any cell played into its report and table row (`mpc sweep`, its shards).

use crate::episode_args::EpisodeArgs;
use crate::grid::Grid;
use crate::play::{play, validated_config, Setup};
use crate::report::Report;
use crate::sweep_table;
use mpc_core::run::Played;
use mpc_core::Method;

/// The grid and each task's loaded setup, every cell's settings checked first.
pub struct SweepGrid {
    pub grid: Grid,
    pub setups: Vec<Setup>,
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
        for run in &runs {
            for &m in methods {
                validated_config(run, m)?;
            }
        }
        let setups = runs.iter().map(|run| Setup::load(run)?.with_plan_model(run)).collect::<Result<_, _>>()?;
        let grid = Grid::new(names, runs, methods, seeds)?;
        Ok(SweepGrid { grid, setups })
    }

    /// Plays cell `i`: its episode and report, and the table's row for it.
    pub fn play(&self, i: usize) -> anyhow::Result<(Played, Report, String)> {
        let (run, method, seed) = self.grid.cell(i);
        let task = self.grid.task_index(i);
        let setup = &self.setups[task];
        let played = play(setup, run, method, seed, &mut ())?;
        let report = crate::report::of(run, seed, &setup.source, &played, &setup.task);
        let name = (self.grid.spec.tasks.len() > 1).then(|| self.grid.spec.tasks[task].as_str());
        let row = sweep_table::row(name, &report);
        Ok((played, report, row))
    }
}
