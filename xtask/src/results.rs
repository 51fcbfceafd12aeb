//! Tables the docs render from the results files that produced them: a block of a
//! markdown file
//!
//! ````text
//! <!-- results: go1-walk-defaults-2.2.2.jsonl go1-walk-defaults-3.17.0.jsonl -->
//! | MuJoCo | succeeded | ... |
//! <!-- /results -->
//! ````
//!
//! is one row per file of `docs/results/` it names, each file the JSON lines of one
//! ten-seed sweep (`mpc merge DIR --json`, or `mpc sweep --json`). [`render_results`]
//! rewrites each such block from its files; [`check_results`] names every block that
//! differs from what rendering would write, so a table can no more drift from its runs
//! than a code panel from its source. Other layouts read the same lines another way:
//! `<!-- results by seed: FILES -->` ([`crate::seed_table`]), `<!-- results by method:
//! FILES -->` ([`crate::method_table`]), `<!-- results by latency: FILES -->` and
//! `<!-- results by model error: FILES -->` and `<!-- results by init std: FILES -->`
//! ([`crate::varied_table`]), `<!-- results real
//! time: FILES -->` ([`crate::realtime_table`]), and `mpc
//! budget`'s own, `<!-- results budget: FILES -->` ([`crate::budget_table`]); and the
//! gRPC agent's call costs, `<!-- results agent: FILES -->` ([`crate::agent_table`]);
//! and planning from an estimate of the state, `<!-- results by estimate: FILES -->`
//! ([`crate::estimate_table`]); a world in another process, `<!-- results world: FILES
//! -->` ([`crate::world_table`]); and how near go1-walk's batches came to missing,
//! `<!-- results margins: FILES -->` ([`crate::margins_table`]); and Ray Tune's trials,
//! `<!-- results tune: FILES -->` ([`crate::tune_table`]).

use std::fs;
use std::path::Path;

use serde_json::Value;

use crate::panels::Doc;
use crate::regions::marker;

/// The folder of the results files, relative to the workspace root.
pub const RESULTS_DIR: &str = "docs/results";

/// The header of a rendered table, and its rule.
const HEADER: &str = "| MuJoCo | succeeded | seeds that succeed | mean cost | planner's `mj_step`s an episode | random | wall s an episode |\n|---|---|---|---|---|---|---|\n";

/// The JSON lines of a results file's `text`, blank lines skipped, each with where it
/// stands (`name:line`); the one reader of every layout, its errors naming that place.
pub(crate) fn json_lines(name: &str, text: &str) -> Result<Vec<(String, Value)>, String> {
    let mut lines = Vec::new();
    for (i, line) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let at = format!("{name}:{}", i + 1);
        let value = serde_json::from_str(line).map_err(|e| format!("{at}: {e}"))?;
        lines.push((at, value));
    }
    Ok(lines)
}

/// The first line of each seed, by index into the lines given as `(where, seed,
/// random)`, in the order the seeds first come. The random baseline does not depend on
/// the method, so every later line of a seed must carry its first line's `random`: the
/// one check of every layout with a baseline, its error naming the line that differs.
pub(crate) fn first_of_each_seed<'a>(
    lines: impl IntoIterator<Item = (&'a str, Option<&'a Value>, Option<&'a Value>)>,
) -> Result<Vec<usize>, String> {
    let mut firsts: Vec<(usize, &str, &Value, Option<&Value>)> = Vec::new();
    for (i, (at, seed, random)) in lines.into_iter().enumerate() {
        let seed = seed.ok_or_else(|| format!("{at}: no `seed`"))?;
        match firsts.iter().find(|first| first.2 == seed) {
            Some(first) if first.3 != random => {
                return Err(format!("{at}: seed {seed}'s random baseline differs from {}'s", first.1));
            }
            Some(_) => {}
            None => firsts.push((i, at, seed, random)),
        }
    }
    Ok(firsts.into_iter().map(|first| first.0).collect())
}

/// One sweep's row, from the text of its results file (`name` only names it in errors).
pub fn row_of(name: &str, text: &str) -> Result<String, String> {
    let lines: Vec<Value> = json_lines(name, text)?.into_iter().map(|(_, value)| value).collect();
    if lines.is_empty() {
        return Err(format!("{name}: no results"));
    }
    let field = |v: &Value, key: &str| -> Result<Value, String> {
        let mut at = v;
        for part in key.split('.') {
            at = at.get(part).ok_or_else(|| format!("{name}: a line without `{key}`"))?;
        }
        Ok(at.clone())
    };
    let numbers = |key: &str| -> Result<Vec<f64>, String> {
        lines
            .iter()
            .map(|v| field(v, key)?.as_f64().ok_or_else(|| format!("{name}: `{key}` is not a number")))
            .collect()
    };
    let flags = |key: &str| -> Result<Vec<bool>, String> {
        lines
            .iter()
            .map(|v| field(v, key)?.as_bool().ok_or_else(|| format!("{name}: `{key}` is not true or false")))
            .collect()
    };
    let release = field(&lines[0], "mujoco")?;
    if lines.iter().any(|v| v.get("mujoco") != Some(&release)) {
        return Err(format!("{name}: lines of more than one MuJoCo release"));
    }
    let release = release.as_str().ok_or_else(|| format!("{name}: `mujoco` is not a string"))?.to_string();
    let (success, random) = (flags("success")?, flags("random_success")?);
    let seeds = numbers("seed")?;
    let won: Vec<String> = seeds.iter().zip(&success).filter(|(_, &s)| s).map(|(seed, _)| format!("{seed}")).collect();
    let n = lines.len();
    let count = |of: &[bool]| of.iter().filter(|&&s| s).count();
    Ok(format!(
        "| {release} | **{}/{n}** | {} | {} | {} | {}/{n} | {} |\n",
        count(&success),
        if won.is_empty() { "none".to_string() } else { won.join(", ") },
        span(&numbers("mpc.mean_cost")?, |x| format!("{x:.3}")),
        span(&numbers("sim_mj_steps")?, |x| thousands(x as u64)),
        count(&random),
        span(&numbers("wall_s")?, |x| format!("{x:.0}")),
    ))
}

/// `low-high` of `values` as `show` writes them (one value when they agree).
pub(crate) fn span(values: &[f64], show: impl Fn(f64) -> String) -> String {
    let low = values.iter().copied().fold(f64::INFINITY, f64::min);
    let high = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (low, high) = (show(low), show(high));
    if low == high {
        low
    } else {
        format!("{low}-{high}")
    }
}

/// The mean of `values`, or the first error among them.
pub(crate) fn mean(values: impl Iterator<Item = Result<f64, String>>) -> Result<f64, String> {
    let values: Vec<f64> = values.collect::<Result<_, _>>()?;
    Ok(values.iter().sum::<f64>() / values.len() as f64)
}

/// `2751732` as `2,751,732`.
pub(crate) fn thousands(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// `x` to three significant figures (`0` for zero), as a measured error or a drawn
/// setting reads.
pub(crate) fn figures(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    let decimals = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

/// A table layout: the table of the files a block names (each a name and its text).
type Layout = fn(&[(&str, String)]) -> Result<String, String>;

/// `doc` with every results block rendered from the files it names, read by `read`
/// (a file's name, relative to [`RESULTS_DIR`], to its text).
pub fn render_with(doc: &Doc, read: &dyn Fn(&str) -> Result<String, String>) -> Result<Doc, String> {
    let mut out = String::with_capacity(doc.text.len());
    let mut open: Option<usize> = None;
    for (index, line) in doc.text.split_inclusive('\n').enumerate() {
        let number = index + 1;
        let layout = [
            ("<!-- results by seed:", crate::seed_table::seed_table as Layout),
            ("<!-- results by method:", crate::method_table::method_table as Layout),
            ("<!-- results by latency:", crate::varied_table::latency_table as Layout),
            ("<!-- results by model error:", crate::varied_table::model_error_table as Layout),
            ("<!-- results by init std:", crate::varied_table::init_std_table as Layout),
            ("<!-- results real time:", crate::realtime_table::realtime_table as Layout),
            ("<!-- results budget:", crate::budget_table::budget_table as Layout),
            ("<!-- results agent:", crate::agent_table::agent_table as Layout),
            ("<!-- results by estimate:", crate::estimate_table::estimate_table as Layout),
            ("<!-- results world:", crate::world_table::world_table as Layout),
            ("<!-- results margins:", crate::margins_table::margins_table as Layout),
            ("<!-- results tune:", crate::tune_table::tune_table as Layout),
        ]
        .into_iter()
        .find_map(|(opening, layout)| marker(line, opening, "-->").map(|files| (files, layout)));
        if let Some((files, layout)) = layout {
            if open.is_some() {
                return Err(format!("{}:{number}: a results block opens inside another", doc.path));
            }
            let texts = files.split_whitespace().map(|f| Ok((f, read(f)?))).collect::<Result<Vec<_>, String>>()?;
            if texts.is_empty() {
                return Err(format!("{}:{number}: a results block names no file", doc.path));
            }
            out.push_str(line);
            out.push_str(&layout(&texts).map_err(|e| format!("{}:{number}: {e}", doc.path))?);
            open = Some(number);
        } else if let Some(files) = marker(line, "<!-- results:", "-->") {
            if open.is_some() {
                return Err(format!("{}:{number}: a results block opens inside another", doc.path));
            }
            if files.split_whitespace().next().is_none() {
                return Err(format!("{}:{number}: a results block names no file", doc.path));
            }
            out.push_str(line);
            out.push_str(HEADER);
            for file in files.split_whitespace() {
                out.push_str(&row_of(file, &read(file)?).map_err(|e| format!("{}:{number}: {e}", doc.path))?);
            }
            open = Some(number);
        } else if marker(line, "<!-- /results", "-->").is_some() {
            if open.take().is_none() {
                return Err(format!("{}:{number}: `<!-- /results -->` closes no block", doc.path));
            }
            out.push_str(line);
        } else if open.is_none() {
            out.push_str(line);
        }
    }
    match open {
        Some(at) => Err(format!("{}:{at}: a results block is never closed (`<!-- /results -->`)", doc.path)),
        None => Ok(Doc::new(doc.path.clone(), out)),
    }
}

/// [`render_with`] over the workspace's own results files.
pub fn render_results(root: &Path, doc: &Doc) -> Result<Doc, String> {
    let dir = root.join(RESULTS_DIR);
    render_with(doc, &|file| {
        let path = dir.join(file);
        fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))
    })
}

/// Every doc whose results tables differ from their files, and every block that cannot
/// be rendered.
pub fn check_results(root: &Path, docs: &[Doc]) -> Vec<String> {
    let mut problems = Vec::new();
    for doc in docs {
        match render_results(root, doc) {
            Ok(rendered) if rendered.text != doc.text => {
                let line = doc.text.lines().zip(rendered.text.lines()).take_while(|(a, b)| a == b).count() + 1;
                problems.push(format!(
                    "{}:{line}: a results table differs from its results files; run `{}`",
                    doc.path,
                    crate::RENDER_COMMAND
                ));
            }
            Ok(_) => {}
            Err(e) => problems.push(e),
        }
    }
    problems
}
