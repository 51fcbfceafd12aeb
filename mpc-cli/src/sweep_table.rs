//! The table `mpc sweep` prints, one row per cell, and `mpc merge` prints again from the
//! shards' rows: a column of the task in front when the grid has more than one, and the
//! progress columns in the cartpole's words only where the grid has the cartpole.

use crate::report::Report;

/// The heading line of a grid of `tasks`: with a column of the task in front when there
/// are several, and the cartpole's words (`upright frac`, `first upright`) where the grid
/// has the cartpole, else the words of any task's own threshold (`settled frac`, the share
/// of the last quarter at or above it, and `first reached`).
pub fn header(tasks: &[String]) -> String {
    let task = if tasks.len() > 1 { format!("{:<19} ", "task") } else { String::new() };
    let cartpole = tasks.iter().any(|t| t == mpc_core::TaskName::Cartpole.name());
    let (share, first) = if cartpole { ("upright frac", "first upright") } else { ("settled frac", "first reached") };
    format!("{task}{:<22}{:>6}{:>11}{:>14}{:>15}{:>15}", "method", "seed", "mean cost", share, first, "random cost")
}

/// The row of one run (`task`: the grid's name of its task, when the table has the column).
pub fn row(task: Option<&str>, report: &Report) -> String {
    let task = task.map(|t| format!("{t:<19} ")).unwrap_or_default();
    let brk = report.break_.map(|b| format!(" --break {b}")).unwrap_or_default();
    let name = format!("{}{brk}", report.method.to_uppercase());
    let first = report.mpc.first_upright_step.map_or("never".into(), |t| t.to_string());
    format!(
        "{task}{name:<22}{:>6}{:>11.3}{:>14.2}{first:>15}{:>15.3}",
        report.seed, report.mpc.mean_cost, report.mpc.upright_frac, report.random.mean_cost
    )
}
