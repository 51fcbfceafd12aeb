//! The latency layout of a results table: one row per latency the runs were given (a
//! fixed `--latency-steps L`, or a `--latency-from-work US` rate), one column per task
//! and method (a preset named in the method's place), each cell `upright frac
//! (successes/seeds) / mean cost` over the seeds, and, where the latency came from the
//! work, the most control steps any of its plans took. A block `<!-- results by latency:
//! FILES -->` is rendered so, as docs/realtime.md reads; its files are `mpc sweep --json`
//! lines of runs with a latency. All lines of a block are of one kind of latency and
//! either all compensated (`--compensate-latency`) or none, so a row cannot mix them.

use serde_json::Value;

/// How a run's latency was set: the row a line belongs to.
#[derive(Clone, Copy, PartialEq)]
enum Given {
    /// `--latency-steps L`.
    Steps(f64),
    /// `--latency-from-work US`.
    FromWork(f64),
}

impl Given {
    fn of(at: &str, line: &Value) -> Result<Given, String> {
        let latency = line.get("latency").filter(|l| !l.is_null()).ok_or_else(|| format!("{at}: no `latency`"))?;
        match (latency["fixed_steps"].as_f64(), latency["us_per_mj_step"].as_f64()) {
            (Some(steps), None) => Ok(Given::Steps(steps)),
            (None, Some(us)) => Ok(Given::FromWork(us)),
            _ => Err(format!("{at}: `latency` has neither `fixed_steps` nor `us_per_mj_step`")),
        }
    }

    fn value(self) -> f64 {
        match self {
            Given::Steps(v) | Given::FromWork(v) => v,
        }
    }

    fn same_kind(self, other: Given) -> bool {
        matches!((self, other), (Given::Steps(_), Given::Steps(_)) | (Given::FromWork(_), Given::FromWork(_)))
    }
}

/// One run: where it stands, its row, its column and its line.
struct Run<'a> {
    at: &'a str,
    given: Given,
    column: String,
    line: &'a Value,
}

/// The table of the lines in `files` (each a name and its text).
pub fn latency_table(files: &[(&str, String)]) -> Result<String, String> {
    let mut lines: Vec<(String, Value)> = Vec::new();
    for (name, text) in files {
        lines.extend(crate::results::json_lines(name, text)?);
    }
    if lines.is_empty() {
        return Err("no results".to_string());
    }
    let mut runs = Vec::new();
    for (at, line) in &lines {
        let text = |key: &str| line[key].as_str().ok_or_else(|| format!("{at}: no `{key}`"));
        let column = match line["preset"].as_str() {
            Some(preset) => format!("{} {preset}", text("task")?),
            None => format!("{} {}", text("task")?, text("method")?.to_uppercase()),
        };
        runs.push(Run { at, given: Given::of(at, line)?, column, line });
    }
    let (first, compensated) = (&runs[0], runs[0].line["compensate_latency"].as_bool());
    if let Some(other) = runs.iter().find(|r| !r.given.same_kind(first.given)) {
        return Err(format!("{}: another kind of latency than {}'s", other.at, first.at));
    }
    if let Some(other) = runs.iter().find(|r| r.line["compensate_latency"].as_bool() != compensated) {
        return Err(format!("{}: compensated otherwise than {}", other.at, first.at));
    }
    let mut columns: Vec<&str> = Vec::new();
    for run in &runs {
        if !columns.contains(&run.column.as_str()) {
            columns.push(&run.column);
        }
    }
    let mut rows: Vec<f64> = runs.iter().map(|r| r.given.value()).collect();
    rows.sort_by(f64::total_cmp);
    rows.dedup();
    let from_work = matches!(first.given, Given::FromWork(_));
    let heading = if from_work { "us per `mj_step`" } else { "L (control steps)" };
    let mut out = format!("| {heading} | {} |\n|---|{}\n", columns.join(" | "), "---|".repeat(columns.len()));
    for row in rows {
        let mut cells = Vec::new();
        for column in &columns {
            let of: Vec<&Run> = runs.iter().filter(|r| r.given.value() == row && r.column == *column).collect();
            cells.push(if of.is_empty() { "not run".to_string() } else { cell(&of, from_work)? });
        }
        out += &format!("| {row} | {} |\n", cells.join(" | "));
    }
    Ok(out)
}

/// `upright frac (successes/seeds) / mean cost`, and `, L n` (the most steps a plan
/// took) where the latency came from the work.
fn cell(runs: &[&Run], from_work: bool) -> Result<String, String> {
    let number = |run: &Run, path: [&str; 2]| {
        run.line[path[0]][path[1]].as_f64().ok_or_else(|| format!("{}: no number at `{}`", run.at, path.join(".")))
    };
    let mean = |path: [&str; 2]| -> Result<f64, String> {
        let values: Vec<f64> = runs.iter().map(|r| number(r, path)).collect::<Result<_, _>>()?;
        Ok(values.iter().sum::<f64>() / values.len() as f64)
    };
    let won = runs.iter().filter(|r| r.line["success"] == Value::Bool(true)).count();
    let mut text =
        format!("{:.3} ({won}/{}) / {:.3}", mean(["mpc", "upright_frac"])?, runs.len(), mean(["mpc", "mean_cost"])?);
    if from_work {
        let most = runs.iter().map(|r| number(r, ["latency", "max_steps"])).collect::<Result<Vec<_>, _>>()?;
        text += &format!(", L {}", most.iter().copied().fold(0.0, f64::max));
    }
    Ok(text)
}
