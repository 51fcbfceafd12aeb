//! The layout of a real-time results table: one row per results file (runs under
//! `--realtime`, a line a seed), labelled as the by-method layout labels them
//! ([`crate::method_table`]), with how often the task succeeded, on which seeds, how
//! often it succeeded with its plans young (the p99 plan age at most one control step,
//! the clock's target), and the clock's own figures: plans a second, the plan age at p50
//! and p99, the late ticks; then the mean cost and the planner's `mj_step`s. A block `<!-- results real time: FILES -->`
//! is rendered so, as docs/task-files.md reads.

use serde_json::Value;

use crate::method_table::{differing_flags, number, File};
use crate::results::{span, thousands};

/// The table of the real-time runs in `files` (each a name and its text), one row a file.
pub fn realtime_table(files: &[(&str, String)]) -> Result<String, String> {
    let files: Vec<File> = files.iter().map(|(name, text)| File::read(name, text)).collect::<Result<_, _>>()?;
    let release = files[0].text("mujoco")?.to_string();
    let mut out = format!(
        "| run (MuJoCo {release}) | succeeded | seeds that succeed | succeeded at p99 plan age <= 1 | plans a second | plan age p50 / p99 (control steps) | late ticks | mean cost | planner's `mj_step`s an episode |\n|---|---|---|---|---|---|---|---|---|\n"
    );
    for (index, file) in files.iter().enumerate() {
        if file.text("mujoco")? != release {
            return Err(format!("{}: lines of another MuJoCo release than {release}", file.lines[0].0));
        }
        let task = file.text("task")?;
        let mut methods: Vec<String> =
            file.lines.iter().filter_map(|(_, v)| v["method"].as_str().map(String::from)).collect();
        methods.sort();
        methods.dedup();
        let label = match files[..index].iter().find(|f| f.text("task").ok() == Some(task)) {
            None => task.to_string(),
            Some(base) => format!("{task}, `{}`", differing_flags(base, file, &methods)?),
        };
        let of = |path: &[&str]| -> Result<Vec<f64>, String> {
            file.lines.iter().map(|(at, line)| number(at, line, path)).collect()
        };
        for (at, line) in &file.lines {
            if line.get("realtime").is_none_or(Value::is_null) {
                return Err(format!("{at}: not a real-time run (no `realtime`)"));
            }
        }
        let (ages_p99, seeds) = (of(&["realtime", "plan_age_p99"])?, of(&["seed"])?);
        let won: Vec<usize> =
            (0..file.lines.len()).filter(|&i| file.lines[i].1.get("success") == Some(&Value::Bool(true))).collect();
        let young = won.iter().filter(|&&i| ages_p99[i] <= 1.0).count();
        let n = file.lines.len();
        let count = |k: usize| if k == n { format!("**{k}/{n}**") } else { format!("{k}/{n}") };
        let seeds_won: Vec<String> = won.iter().map(|&i| format!("{}", seeds[i])).collect();
        let whole = |x: f64| format!("{x:.0}");
        out += &format!(
            "| {label} | {} | {} | {} | {} | {} / {} | {} | {} | {} |\n",
            count(won.len()),
            if seeds_won.is_empty() { "none".to_string() } else { seeds_won.join(", ") },
            count(young),
            span(&of(&["realtime", "plans_per_s"])?, |x| format!("{x:.1}")),
            span(&of(&["realtime", "plan_age_p50"])?, whole),
            span(&ages_p99, whole),
            span(&of(&["realtime", "late_ticks"])?, whole),
            span(&of(&["mpc", "mean_cost"])?, |x| format!("{x:.3}")),
            span(&of(&["sim_mj_steps"])?, |x| thousands(x as u64)),
        );
    }
    Ok(out)
}
