//! The table `mpc sweep` prints, one row per cell, and `mpc merge` prints again from the
//! shards' rows: a column of the task in front when the grid has more than one.

use crate::report::Report;

/// The heading line.
pub fn header(with_task: bool) -> String {
    let task = if with_task { format!("{:<19} ", "task") } else { String::new() };
    format!(
        "{task}{:<22}{:>6}{:>11}{:>14}{:>15}{:>15}",
        "method", "seed", "mean cost", "upright frac", "first upright", "random cost"
    )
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
