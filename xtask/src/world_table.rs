//! The world-in-another-process layout of a results table: one row per results file,
//! the JSON lines `mpc-agent/examples/sensor_world.py` printed, a seed a line (the world
//! stepping in real time in pip's MuJoCo, planned for by the gRPC agent from its
//! sensors), as docs/deployment.md reads them. A block `<!-- results world: FILES -->`
//! is rendered so.

use serde_json::Value;

/// The header of a world table, and its rule.
const HEADER: &str = "| world | done | plans a second (min-median-max) | plan age at use, ticks, p50 / p99 | ticks started over a period late |\n|---|---|---|---|---|\n";

/// `x` to at most two decimals, without trailing zeros.
fn short(x: f64) -> String {
    let text = format!("{x:.2}");
    text.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The median of `values` (sorted here): the middle one, or the mean of the middle two.
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        (values[n / 2 - 1] + values[n / 2]) / 2.0
    }
}

/// `a-b` over the whole numbers given, or `a` where they are all one.
fn span(values: &[u64]) -> String {
    let values: Vec<f64> = values.iter().map(|&v| v as f64).collect();
    crate::results::span(&values, |x| format!("{x:.0}"))
}

/// The table of the files given (each a name and its text), a row each in their order.
pub fn world_table(files: &[(&str, String)]) -> Result<String, String> {
    let mut out = String::from(HEADER);
    for (name, text) in files {
        let lines = crate::results::json_lines(name, text)?;
        if lines.is_empty() {
            return Err(format!("{name}: no results"));
        }
        let whole = |key: &str| -> Result<Vec<u64>, String> {
            lines.iter().map(|(at, l)| l[key].as_u64().ok_or_else(|| format!("{at}: no whole `{key}`"))).collect()
        };
        let (task, ticks) =
            (lines[0].1["task"].as_str().ok_or_else(|| format!("{}: no `task`", lines[0].0))?, whole("ticks")?);
        if let Some(((at, _), _)) =
            lines.iter().zip(&ticks).find(|(line, t)| line.1["task"] != lines[0].1["task"] || **t != ticks[0])
        {
            return Err(format!("{at}: another task or episode than {name}'s first line"));
        }
        let mut rates = lines
            .iter()
            .map(|(at, l)| l["plans_per_s"].as_f64().ok_or_else(|| format!("{at}: no `plans_per_s`")))
            .collect::<Result<Vec<_>, _>>()?;
        let (low, high) =
            (rates.iter().copied().fold(f64::INFINITY, f64::min), rates.iter().copied().fold(0.0, f64::max));
        let middle = median(&mut rates);
        let done = lines.iter().filter(|(_, l)| l["success"] == Value::Bool(true)).count();
        let late = whole("late_ticks")?;
        let late = if late.iter().all(|&l| l == late[0]) {
            format!("{} of {}, every seed", late[0], ticks[0])
        } else {
            let mut values: Vec<f64> = late.iter().map(|&l| l as f64).collect();
            format!("{} (median {})", span(&late), short(median(&mut values)))
        };
        out += &format!(
            "| {task}, {} ticks | **{done}/{}** | {} - {} - {} | {} / {} | {late} |\n",
            ticks[0],
            lines.len(),
            short(low),
            short(middle),
            short(high),
            span(&whole("plan_age_p50")?),
            span(&whole("plan_age_p99")?),
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(seed: u64, rate: f64, ages: (u64, u64), late: u64) -> String {
        format!(
            r#"{{"task": "cartpole", "seed": {seed}, "ticks": 120, "plans_per_s": {rate}, "plan_age_p50": {}, "plan_age_p99": {}, "late_ticks": {late}, "success": true}}"#,
            ages.0, ages.1
        )
    }

    #[test]
    fn a_row_a_file_its_rates_spread_and_its_late_ticks_in_words() {
        let spread = [
            line(0, 51.9, (0, 2), 74),
            line(1, 105.6, (1, 7), 0),
            line(2, 105.8, (1, 2), 10),
            line(3, 145.3, (2, 4), 14),
        ]
        .join("\n");
        let even = [line(0, 5.3, (1, 2), 119), line(1, 7.6, (1, 2), 119)].join("\n");
        let table = world_table(&[("a.jsonl", spread), ("b.jsonl", even)]).unwrap();
        let rows: Vec<&str> = table.lines().skip(2).collect();
        assert_eq!(
            rows,
            [
                "| cartpole, 120 ticks | **4/4** | 51.9 - 105.7 - 145.3 | 0-2 / 2-7 | 0-74 (median 12) |",
                "| cartpole, 120 ticks | **2/2** | 5.3 - 6.45 - 7.6 | 1 / 2 | 119 of 120, every seed |",
            ]
        );
    }
}
