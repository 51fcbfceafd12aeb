//! The state estimate's layout of a results table: one row per results file (one
//! `mpc sweep --json` over seeds, each with `--estimate E --sensor-noise S` or neither),
//! with the seeds it held, the seeds it missed and how far the states planned from were
//! from the world's (the root mean square of `estimate.rms_qpos` and `rms_qvel`, meant
//! over the seeds), then the first file's random baseline; as docs/deployment.md reads
//! it. A block `<!-- results by estimate: FILES -->` is rendered so.

use serde_json::Value;

/// The header of an estimate table, and its rule.
const HEADER: &str = "| planned from | `--sensor-noise` | succeeded | misses | rms error, positions / velocities (mean over the seeds) |\n|---|---|---|---|---|\n";

/// The seeds of `lines` whose `key` is false, in words.
fn misses(lines: &[(String, Value)], key: &str) -> String {
    let missed: Vec<String> =
        lines.iter().filter(|(_, l)| l[key] != Value::Bool(true)).map(|(_, l)| l["seed"].to_string()).collect();
    match missed.len() {
        0 => "-".to_string(),
        n if n == lines.len() => "every seed".to_string(),
        1 => format!("seed {}", missed[0]),
        _ => format!("seeds {}", missed.join(", ")),
    }
}

/// The table of the files given (each a name and its text), a row each in their order.
pub fn estimate_table(files: &[(&str, String)]) -> Result<String, String> {
    let mut out = String::from(HEADER);
    let mut baseline: Option<Vec<(String, Value)>> = None;
    for (name, text) in files {
        let lines = crate::results::json_lines(name, text)?;
        if lines.is_empty() {
            return Err(format!("{name}: no results"));
        }
        let estimates: Vec<Option<&Value>> =
            lines.iter().map(|(_, l)| l.get("estimate").filter(|e| !e.is_null())).collect();
        let (from, noise, error) = match estimates[0] {
            None => {
                if let Some(((at, _), _)) = lines.iter().zip(&estimates).find(|(_, e)| e.is_some()) {
                    return Err(format!("{at}: an estimate, where {name}'s first line planned from the true state"));
                }
                ("the true state".to_string(), "-".to_string(), "0 / 0".to_string())
            }
            Some(first) => {
                let mut sums = [0.0, 0.0];
                for ((at, _), estimate) in lines.iter().zip(&estimates) {
                    let estimate = estimate
                        .filter(|e| e["plan_from"] == first["plan_from"] && e["sensor_noise"] == first["sensor_noise"]);
                    let estimate = estimate.ok_or_else(|| format!("{at}: not the estimate of {name}'s first line"))?;
                    for (sum, key) in sums.iter_mut().zip(["rms_qpos", "rms_qvel"]) {
                        *sum += estimate[key].as_f64().ok_or_else(|| format!("{at}: no `estimate.{key}`"))?;
                    }
                }
                let from = match first["plan_from"].as_str() {
                    Some("filter") => "the filter's estimate".to_string(),
                    Some("readings") => "the readings as the state".to_string(),
                    other => return Err(format!("{}: unknown `estimate.plan_from` {other:?}", lines[0].0)),
                };
                let noise = first["sensor_noise"]
                    .as_f64()
                    .ok_or_else(|| format!("{}: no `estimate.sensor_noise`", lines[0].0))?;
                let n = lines.len() as f64;
                (
                    from,
                    format!("{noise}"),
                    format!("{} / {}", crate::results::figures(sums[0] / n), crate::results::figures(sums[1] / n)),
                )
            }
        };
        let won = lines.iter().filter(|(_, l)| l["success"] == Value::Bool(true)).count();
        let held = format!("{won}/{}", lines.len());
        let held = if won == lines.len() { held } else { format!("**{held}**") };
        out += &format!("| {from} | {noise} | {held} | {} | {error} |\n", misses(&lines, "success"));
        baseline.get_or_insert(lines);
    }
    let baseline = baseline.expect("a block names a file");
    let won = baseline.iter().filter(|(_, l)| l["random_success"] == Value::Bool(true)).count();
    out += &format!(
        "| random actions (the first row's baseline) | - | {won}/{} | {} | - |\n",
        baseline.len(),
        misses(&baseline, "random_success")
    );
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(seed: u64, success: bool, estimate: &str) -> String {
        format!(r#"{{"seed": {seed}, "success": {success}, "random_success": false, "estimate": {estimate}}}"#)
    }

    #[test]
    fn a_row_a_file_its_misses_named_and_its_errors_meant() {
        let truth = [line(0, true, "null"), line(1, true, "null")].join("\n");
        let filter = [
            line(0, true, r#"{"plan_from": "filter", "sensor_noise": 15.0, "rms_qpos": 0.06, "rms_qvel": 0.8}"#),
            line(1, false, r#"{"plan_from": "filter", "sensor_noise": 15.0, "rms_qpos": 0.08, "rms_qvel": 0.9}"#),
        ]
        .join("\n");
        let table = estimate_table(&[("t.jsonl", truth), ("f.jsonl", filter)]).unwrap();
        let rows: Vec<&str> = table.lines().skip(2).collect();
        assert_eq!(
            rows,
            [
                "| the true state | - | 2/2 | - | 0 / 0 |",
                "| the filter's estimate | 15 | **1/2** | seed 1 | 0.0700 / 0.850 |",
                "| random actions (the first row's baseline) | - | 0/2 | every seed | - |",
            ]
        );
    }

    #[test]
    fn a_file_of_two_estimates_is_refused_at_the_line_that_differs() {
        let mixed = [
            line(0, true, r#"{"plan_from": "filter", "sensor_noise": 1.0, "rms_qpos": 0.1, "rms_qvel": 0.1}"#),
            line(1, true, r#"{"plan_from": "readings", "sensor_noise": 1.0, "rms_qpos": 0.1, "rms_qvel": 0.1}"#),
        ]
        .join("\n");
        let error = estimate_table(&[("m.jsonl", mixed)]).unwrap_err();
        assert_eq!(error, "m.jsonl:2: not the estimate of m.jsonl's first line");
    }
}
