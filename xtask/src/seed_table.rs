//! The other layout of a results table: one row per method (and `--break`), one column
//! per seed, each cell `mean cost / upright frac / first upright step`, and the no-plan
//! baseline's row after the unbroken methods, as the README's results table reads. A block
//! `<!-- results by seed: FILES -->` is rendered so; its files are `mpc sweep --json` lines.

use serde_json::Value;

/// The table of the lines in `files` (each a name and its text).
pub fn seed_table(files: &[(&str, String)]) -> Result<String, String> {
    let mut runs: Vec<(String, Value)> = Vec::new();
    for (name, text) in files {
        runs.extend(crate::results::json_lines(name, text)?);
    }
    if runs.is_empty() {
        return Err("no results".to_string());
    }
    let seed_of = |(at, v): &(String, Value)| v["seed"].as_u64().ok_or_else(|| format!("{at}: no `seed`"));
    let mut seeds: Vec<u64> = runs.iter().map(seed_of).collect::<Result<_, _>>()?;
    seeds.sort_unstable();
    seeds.dedup();
    // rows in the order they first appear: (method, break)
    let mut rows: Vec<(String, Option<String>)> = Vec::new();
    for (at, v) in &runs {
        let method = v["method"].as_str().ok_or_else(|| format!("{at}: no `method`"))?.to_string();
        let row = (method, v["break"].as_str().map(str::to_string));
        if !rows.contains(&row) {
            rows.push(row);
        }
    }
    let cell = |metrics: &Value, at: &str, first: bool| -> Result<String, String> {
        let number = |key: &str| metrics[key].as_f64().ok_or_else(|| format!("{at}: no `{key}`"));
        let mut s = format!("{:.3} / {:.2}", number("mean_cost")?, number("upright_frac")?);
        if first {
            s += &metrics["first_upright_step"].as_u64().map_or(" / never".to_string(), |t| format!(" / {t}"));
        }
        Ok(s)
    };
    let mut out = String::from("|");
    for seed in &seeds {
        out += &format!(" | seed {seed}");
    }
    out += " |\n|---|";
    out += &"---|".repeat(seeds.len());
    out.push('\n');
    let row_text = |label: String, cells: Vec<String>| format!("| {label} | {} |\n", cells.join(" | "));
    let find = |row: &(String, Option<String>), seed: u64| {
        runs.iter().find(|(_, v)| {
            v["method"] == row.0.as_str() && v["break"].as_str() == row.1.as_deref() && v["seed"] == seed
        })
    };
    let mut random_done = false;
    for row in &rows {
        if row.1.is_some() && !random_done {
            out += &random_row(&runs, &seeds, &cell, &row_text)?;
            random_done = true;
        }
        let label = match &row.1 {
            None => row.0.to_uppercase(),
            Some(b) => format!("{} `--break {b}`", row.0.to_uppercase()),
        };
        let cells = seeds
            .iter()
            .map(|&seed| match find(row, seed) {
                Some((at, v)) => cell(&v["mpc"], at, true),
                None => Ok("not run".to_string()),
            })
            .collect::<Result<_, _>>()?;
        out += &row_text(label, cells);
    }
    if !random_done {
        out += &random_row(&runs, &seeds, &cell, &row_text)?;
    }
    Ok(out)
}

/// The baseline's row: one cell a seed, the same in every run of that seed (it does not
/// depend on the method), or an error naming the run that differs.
fn random_row(
    runs: &[(String, Value)],
    seeds: &[u64],
    cell: &dyn Fn(&Value, &str, bool) -> Result<String, String>,
    row_text: &dyn Fn(String, Vec<String>) -> String,
) -> Result<String, String> {
    let lines = runs.iter().map(|(at, v)| (at.as_str(), v.get("seed"), v.get("random")));
    let firsts = crate::results::first_of_each_seed(lines)?;
    let mut cells = Vec::new();
    for &seed in seeds {
        let first = firsts.iter().map(|&i| &runs[i]).find(|(_, v)| v["seed"] == seed);
        let (at, first) = first.ok_or_else(|| format!("no run of seed {seed}"))?;
        cells.push(cell(&first["random"], at, false)?);
    }
    Ok(row_text("random (no plan)".to_string(), cells))
}
