//! The margins' layout of a results table: one row per results file, the lines
//! `python tools/go1-walk-margins.py T.csv ...` printed over a batch's trajectories (the
//! trunk's lowest height, and its distance to the goal at each of the course's checks),
//! as docs/task-files.md reads them: how near each batch came to the 0.18 m floor and to
//! the 0.15 m a goal allows. A block `<!-- results margins: FILES -->` is rendered so.

/// The header of a margins table, and its rule.
const HEADER: &str = "| trajectories (`docs/results/`) | lowest trunk height, m | under the 0.18 m floor | checks over 0.05 m from the goal | over 0.15 m | farthest from the goal at a check, m |\n|---|---|---|---|---|---|\n";

/// The table of the files given (each a name and its text), a row each in their order.
pub fn margins_table(files: &[(&str, String)]) -> Result<String, String> {
    let mut out = String::from(HEADER);
    for (name, text) in files {
        let lines = crate::results::json_lines(name, text)?;
        if lines.is_empty() {
            return Err(format!("{name}: no results"));
        }
        let (mut lowest, mut distances) = (Vec::new(), Vec::new());
        for (at, line) in &lines {
            lowest.push(line["lowest_trunk_m"].as_f64().ok_or_else(|| format!("{at}: no `lowest_trunk_m`"))?);
            let checks = line["goal_distance_at_checks_m"].as_array();
            let checks = checks.ok_or_else(|| format!("{at}: no `goal_distance_at_checks_m`"))?;
            for check in checks {
                distances.push(check.as_f64().ok_or_else(|| format!("{at}: a check that is not a number"))?);
            }
        }
        let low = lowest.iter().copied().fold(f64::INFINITY, f64::min);
        let high = lowest.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let under = lowest.iter().filter(|&&z| z < 0.18).count();
        let over = |limit: f64| distances.iter().filter(|&&d| d > limit).count();
        let farthest = distances.iter().copied().fold(0.0, f64::max);
        out += &format!(
            "| `{name}` | {low:.3}-{high:.3} | {under} of {} seeds | {} of {} | {} | {farthest:.3} |\n",
            lines.len(),
            over(0.05),
            distances.len(),
            over(0.15),
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_a_batch_counting_the_near_misses() {
        let text = [
            r#"{"file": "a-0.csv", "lowest_trunk_m": 0.207, "goal_distance_at_checks_m": [0.02, 0.053, 0.239]}"#,
            r#"{"file": "a-1.csv", "lowest_trunk_m": 0.167, "goal_distance_at_checks_m": [0.001, 0.0, 0.06]}"#,
        ]
        .join("\n");
        let table = margins_table(&[("m.jsonl", text)]).unwrap();
        assert_eq!(table.lines().nth(2), Some("| `m.jsonl` | 0.167-0.207 | 1 of 2 seeds | 3 of 6 | 1 | 0.239 |"));
        let error = margins_table(&[("m.jsonl", r#"{"lowest_trunk_m": 0.2}"#.to_string())]).unwrap_err();
        assert_eq!(error, "m.jsonl:1: no `goal_distance_at_checks_m`");
    }
}
