//! The gRPC agent's layout of a results table: one row per task and episode length, its
//! runs side by side, from the lines `python tools/agent-bench.py SERVER --out FILE`
//! writes (a lock-step episode played through the agent's calls, each call's p50 and
//! p99 in ms), as docs/deployment.md reads them. A block `<!-- results agent: FILES -->`
//! is rendered so.

use serde_json::Value;

/// The header of an agent table, and its rule.
const HEADER: &str = "| task, steps | plan calls/s | `PlannerStep` ms, p50 / p99 | `SetState` ms, p50 | `GetAction` ms, p50 | empty call (`GetMode`) ms, p50 | progress at the end |\n|---|---|---|---|---|---|---|\n";

/// A time in ms to three figures (two decimals under 1 ms): how a call's cost reads.
fn ms(x: f64) -> String {
    match x {
        x if x >= 100.0 => format!("{x:.0}"),
        x if x >= 10.0 => format!("{x:.1}"),
        x => format!("{x:.2}"),
    }
}

/// The table of the lines in `files` (each a name and its text): a row per task and
/// steps, in the order they first come, each cell its runs' values in their order.
pub fn agent_table(files: &[(&str, String)]) -> Result<String, String> {
    let mut rows: Vec<(String, Vec<(String, Value)>)> = Vec::new();
    for (name, text) in files {
        for (at, line) in crate::results::json_lines(name, text)? {
            let task = line["task"].as_str().ok_or_else(|| format!("{at}: no `task`"))?;
            let steps = line["steps"].as_u64().ok_or_else(|| format!("{at}: no whole `steps`"))?;
            let key = format!("{task}, {steps}");
            match rows.iter_mut().find(|(k, _)| *k == key) {
                Some((_, runs)) => runs.push((at, line)),
                None => rows.push((key, vec![(at, line)])),
            }
        }
    }
    let mut out = String::from(HEADER);
    for (key, runs) in &rows {
        let cell = |value: &dyn Fn(&str, &Value) -> Result<String, String>| -> Result<String, String> {
            let values = runs.iter().map(|(at, line)| value(at, line)).collect::<Result<Vec<_>, _>>()?;
            Ok(values.join(", "))
        };
        let number = |at: &str, line: &Value, path: &[&str]| -> Result<f64, String> {
            path.iter()
                .try_fold(line, |v, part| v.get(part).ok_or(()))
                .ok()
                .and_then(Value::as_f64)
                .ok_or_else(|| format!("{at}: no `{}`", path.join(".")))
        };
        let p50 = |call: &'static str| move |at: &str, line: &Value| Ok(ms(number(at, line, &["ms", call, "p50"])?));
        let rate = cell(&|at, line| Ok(format!("{:.1}", number(at, line, &["plans_per_s"])?)))?;
        let plan = cell(&|at, line| {
            Ok(format!(
                "{} / {}",
                ms(number(at, line, &["ms", "PlannerStep", "p50"])?),
                ms(number(at, line, &["ms", "PlannerStep", "p99"])?)
            ))
        })?;
        let (set, get, empty) = (cell(&p50("SetState"))?, cell(&p50("GetAction"))?, cell(&p50("GetMode"))?);
        let mut progress: Vec<String> = Vec::new();
        for (at, line) in runs {
            let p = format!("{:.4}", number(at, line, &["last_progress"])?);
            if !progress.contains(&p) {
                progress.push(p);
            }
        }
        out += &format!("| {key} | {rate} | {plan} | {set} | {get} | {empty} | {} |\n", progress.join(", "));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(task: &str, rate: f64, plan: (f64, f64), progress: f64) -> String {
        format!(
            r#"{{"task": "{task}", "steps": 10, "plans_per_s": {rate}, "ms": {{"SetState": {{"p50": 0.648, "p99": 1}}, "PlannerStep": {{"p50": {}, "p99": {}}}, "GetAction": {{"p50": 0.5, "p99": 1}}, "GetMode": {{"p50": 0.4, "p99": 1}}}}, "last_progress": {progress}}}"#,
            plan.0, plan.1
        )
    }

    #[test]
    fn a_tasks_runs_share_a_row_in_their_order() {
        let text = [
            line("cartpole", 88.9, (6.195, 46.514), 0.9986),
            line("go1", 9.8, (97.9, 173.498), 0.2678),
            line("cartpole", 139.4, (4.793, 9.551), 0.9986),
        ]
        .join("\n");
        let table = agent_table(&[("a.jsonl", text)]).unwrap();
        let rows: Vec<&str> = table.lines().skip(2).collect();
        assert_eq!(rows, [
            "| cartpole, 10 | 88.9, 139.4 | 6.20 / 46.5, 4.79 / 9.55 | 0.65, 0.65 | 0.50, 0.50 | 0.40, 0.40 | 0.9986 |",
            "| go1, 10 | 9.8 | 97.9 / 173 | 0.65 | 0.50 | 0.40 | 0.2678 |",
        ]);
    }

    #[test]
    fn a_line_without_a_call_names_where_it_stands() {
        let text = r#"{"task": "cartpole", "steps": 10, "plans_per_s": 1, "ms": {}, "last_progress": 1}"#.to_string();
        let error = agent_table(&[("a.jsonl", text)]).unwrap_err();
        assert!(error.starts_with("a.jsonl:1: no `ms.PlannerStep"), "{error}");
    }
}
