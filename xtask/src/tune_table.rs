//! The Ray Tune layout of a results table: one row per trial, the lines
//! `mpc-py/examples/tune_planner.py --out FILE` wrote (each trial's N, H, temperature
//! and init std, the seeds it solved, its rollouts per control step), as docs/python.md
//! reads them. A block `<!-- results tune: FILES -->` is rendered so.

/// The header of a tune table, and its rule.
const HEADER: &str =
    "| trial | N | H | temperature | init std | seeds solved | rollouts per step |\n|---|---|---|---|---|---|---|\n";

/// The table of the trials in `files` (each a name and its text), in their order.
pub fn tune_table(files: &[(&str, String)]) -> Result<String, String> {
    let mut out = String::from(HEADER);
    for (name, text) in files {
        for (at, line) in crate::results::json_lines(name, text)? {
            let whole = |key: &str| line[key].as_u64().ok_or_else(|| format!("{at}: no whole `{key}`"));
            let number = |key: &str| line[key].as_f64().ok_or_else(|| format!("{at}: no `{key}`"));
            let (trial, samples, horizon) = (whole("trial")?, whole("samples")?, whole("horizon")?);
            let (temperature, std) =
                (crate::results::figures(number("temperature")?), crate::results::figures(number("init_std")?));
            let (solved, rollouts) = (whole("solved")?, whole("rollouts")?);
            out += &format!("| {trial} | {samples} | {horizon} | {temperature} | {std} | {solved} | {rollouts} |\n");
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_a_trial_its_draws_to_three_figures() {
        let text = r#"{"trial": 0, "samples": 36, "horizon": 25, "temperature": 0.024153331584656282, "init_std": 0.22148592618708784, "solved": 10, "rollouts": 72}"#;
        let table = tune_table(&[("t.jsonl", text.to_string())]).unwrap();
        assert_eq!(table.lines().nth(2), Some("| 0 | 36 | 25 | 0.0242 | 0.221 | 10 | 72 |"));
        let error = tune_table(&[("t.jsonl", r#"{"trial": 0}"#.to_string())]).unwrap_err();
        assert_eq!(error, "t.jsonl:1: no whole `samples`");
    }
}
