//! The layouts of a results table with one row per value of the one setting its runs
//! varied, and one column per task and method (a preset named in the method's place),
//! each cell `upright frac (successes/seeds) / mean cost` over the seeds:
//!
//! - `<!-- results by latency: FILES -->` ([`latency_table`]): a row per latency given,
//!   a fixed `--latency-steps L` or a `--latency-from-work US` rate, whose cells add the
//!   most control steps any of its plans took; all lines of a block of one kind of
//!   latency, and either all compensated (`--compensate-latency`) or none;
//! - `<!-- results by model error: FILES -->` ([`model_error_table`]): a row per factor
//!   of one `--model-error NAME=FACTOR`, the same NAME in every line;
//! - `<!-- results by init std: FILES -->` ([`init_std_table`]): a row per `--init-std`.
//!
//! As docs/realtime.md and docs/ceiling.md read; the files are `mpc sweep --json` lines.

use serde_json::Value;

/// Where a line sits: the heading of its rows (the same for every line of a block),
/// its row's value, and whether its cells add the most steps a plan took.
struct Row {
    heading: String,
    value: f64,
    most_steps: bool,
}

/// The row of a run with a latency.
fn latency_row(at: &str, line: &Value) -> Result<Row, String> {
    let latency = line.get("latency").filter(|l| !l.is_null()).ok_or_else(|| format!("{at}: no `latency`"))?;
    let compensated = if line["compensate_latency"] == Value::Bool(true) { ", compensated" } else { "" };
    let (heading, value, most_steps) = match (latency["fixed_steps"].as_f64(), latency["us_per_mj_step"].as_f64()) {
        (Some(steps), None) => ("L (control steps)", steps, false),
        (None, Some(us)) => ("us per `mj_step`", us, true),
        _ => return Err(format!("{at}: `latency` has neither `fixed_steps` nor `us_per_mj_step`")),
    };
    Ok(Row { heading: format!("{heading}{compensated}"), value, most_steps })
}

/// The row of a run with one model error, `NAME=FACTOR`.
fn model_error_row(at: &str, line: &Value) -> Result<Row, String> {
    let errors = line["model_error"].as_array().ok_or_else(|| format!("{at}: no `model_error`"))?;
    let [error] = errors.as_slice() else {
        return Err(format!("{at}: {} model errors, not one", errors.len()));
    };
    let (name, factor) =
        error.as_str().and_then(|e| e.split_once('=')).ok_or_else(|| format!("{at}: `{error}` is not NAME=FACTOR"))?;
    let value = factor.parse().map_err(|_| format!("{at}: `{factor}` is not a number"))?;
    Ok(Row { heading: format!("{name} factor"), value, most_steps: false })
}

/// The row of a run by its sampling width.
fn init_std_row(at: &str, line: &Value) -> Result<Row, String> {
    let value = line["init_std"].as_f64().ok_or_else(|| format!("{at}: no `init_std`"))?;
    Ok(Row { heading: "`--init-std`".to_string(), value, most_steps: false })
}

/// One run: where it stands, its row, its column and its line.
struct Run<'a> {
    at: &'a str,
    row: Row,
    column: String,
    line: &'a Value,
}

/// The table of the runs with a latency in `files` (each a name and its text).
pub fn latency_table(files: &[(&str, String)]) -> Result<String, String> {
    table(files, latency_row)
}

/// The table of the runs with one model error in `files` (each a name and its text).
pub fn model_error_table(files: &[(&str, String)]) -> Result<String, String> {
    table(files, model_error_row)
}

/// The table of the runs in `files` by their `--init-std` (each a name and its text).
pub fn init_std_table(files: &[(&str, String)]) -> Result<String, String> {
    table(files, init_std_row)
}

fn table(files: &[(&str, String)], row_of: fn(&str, &Value) -> Result<Row, String>) -> Result<String, String> {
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
        runs.push(Run { at, row: row_of(at, line)?, column, line });
    }
    let first = &runs[0];
    if let Some(other) = runs.iter().find(|r| r.row.heading != first.row.heading) {
        return Err(format!("{}: `{}`, not `{}` as {}", other.at, other.row.heading, first.row.heading, first.at));
    }
    let mut columns: Vec<&str> = Vec::new();
    for run in &runs {
        if !columns.contains(&run.column.as_str()) {
            columns.push(&run.column);
        }
    }
    let mut values: Vec<f64> = runs.iter().map(|r| r.row.value).collect();
    values.sort_by(f64::total_cmp);
    values.dedup();
    let rule = "---|".repeat(columns.len());
    let mut out = format!("| {} | {} |\n|---|{rule}\n", first.row.heading, columns.join(" | "));
    for value in values {
        let mut cells = Vec::new();
        for column in &columns {
            let of: Vec<&Run> = runs.iter().filter(|r| r.row.value == value && r.column == *column).collect();
            cells.push(if of.is_empty() { "not run".to_string() } else { cell(&of)? });
        }
        out += &format!("| {value} | {} |\n", cells.join(" | "));
    }
    Ok(out)
}

/// `upright frac (successes/seeds) / mean cost`, and `, L n` (the most steps a plan
/// took) where the row asks for it.
fn cell(runs: &[&Run]) -> Result<String, String> {
    let number = |run: &Run, path: [&str; 2]| {
        run.line[path[0]][path[1]].as_f64().ok_or_else(|| format!("{}: no number at `{}`", run.at, path.join(".")))
    };
    let mean = |path: [&str; 2]| crate::results::mean(runs.iter().map(|r| number(r, path)));
    let won = runs.iter().filter(|r| r.line["success"] == Value::Bool(true)).count();
    let mut text =
        format!("{:.3} ({won}/{}) / {:.3}", mean(["mpc", "upright_frac"])?, runs.len(), mean(["mpc", "mean_cost"])?);
    if runs[0].row.most_steps {
        let most = runs.iter().map(|r| number(r, ["latency", "max_steps"])).collect::<Result<Vec<_>, _>>()?;
        text += &format!(", L {}", most.iter().copied().fold(0.0, f64::max));
    }
    Ok(text)
}
