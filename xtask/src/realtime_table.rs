//! The layout of a real-time results table: one row per results file (runs under
//! `--realtime`, a line a seed; a file of one run for each of several flags gives a row
//! a flag set), labelled as the by-method layout labels them
//! ([`crate::method_table`]), with how often the task succeeded, on which seeds, how
//! often it succeeded with its plans young (the p99 plan age at most one control step,
//! the clock's target), and the clock's own figures: plans a second, a plan's work (the
//! milliseconds from its state to its hand-over, at p50 and p99; `not recorded` before
//! builds reported it), the plan age at p50
//! and p99 (ticks since the tick the plan was made for), its state's age (ticks since the
//! state it started from was measured: more than the plan's age by the lead a
//! compensating plan predicted; `not recorded` before builds reported it), the late
//! ticks; then the mean cost and the planner's `mj_step`s. A batch run
//! again with the same settings is a row of its own: `the same again` right after the
//! row it repeats, `row N's settings again` further down. A block `<!--
//! results real time: FILES -->` is rendered so, as docs/task-files.md reads.

use serde_json::{Map, Value};

use crate::method_table::{joined, line_flags, number, File, NOT_SETTINGS};
use crate::results::{span, thousands};

/// The table of the real-time runs in `files` (each a name and its text): one row a
/// file, or, in a file whose lines differ in their settings (one run of each of several
/// flags), one row for each set of settings, in the order they first come.
pub fn realtime_table(files: &[(&str, String)]) -> Result<String, String> {
    let files: Vec<File> = files.iter().map(|(name, text)| File::read(name, text)).collect::<Result<_, _>>()?;
    let groups: Vec<(Map<String, Value>, File)> = files.into_iter().flat_map(by_settings).collect();
    let release = groups[0].1.text("mujoco")?.to_string();
    let mut out = format!(
        "| run (MuJoCo {release}) | succeeded | seeds that succeed | succeeded at p99 plan age <= 1 | plans a second | a plan's work p50 / p99, ms | plan age p50 / p99 (control steps) | its state's age p50 / p99 | late ticks | mean cost | planner's `mj_step`s an episode |\n|---|---|---|---|---|---|---|---|---|---|---|\n"
    );
    for (index, (ours, file)) in groups.iter().enumerate() {
        if file.text("mujoco")? != release {
            return Err(format!("{}: lines of another MuJoCo release than {release}", file.lines[0].0));
        }
        let task = file.text("task")?;
        // a run of the clock does not repeat: a batch run again is a row of its own
        // `the same again` right after its twin; further down, the row it repeats by number
        let twin = groups[..index].iter().position(|(theirs, _)| theirs == ours);
        let label = match groups[..index].iter().find(|(_, f)| f.text("task").ok() == Some(task)) {
            None => task.to_string(),
            Some(_) if groups[index - 1].0 == *ours => format!("{task}, the same again"),
            Some(_) if twin.is_some() => format!("{task}, row {}'s settings again", twin.expect("a twin") + 1),
            Some((theirs, base)) => format!("{task}, `{}`", flags_against(ours, theirs, base, file)?),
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
        // a figure's p50 / p99 spans; `not recorded` where a build before it reported none
        let quantiles = |name: &str, shown: &dyn Fn(f64) -> String| -> Result<String, String> {
            let (p50, p99) = (format!("{name}_p50"), format!("{name}_p99"));
            if !file.lines.iter().all(|(_, line)| line["realtime"].get(&p99).is_some()) {
                return Ok("not recorded".to_string());
            }
            Ok(format!("{} / {}", span(&of(&["realtime", &p50])?, shown), span(&of(&["realtime", &p99])?, shown)))
        };
        let state_ages = quantiles("state_age", &whole)?;
        let plan_ms = quantiles("plan_ms", &|x| format!("{x:.1}"))?;
        out += &format!(
            "| {label} | {} | {} | {} | {} | {plan_ms} | {} / {} | {state_ages} | {} | {} | {} |\n",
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

/// `file`'s lines in groups of the same [`settings`], each group those settings and a file
/// of its own, in the order the groups first come.
fn by_settings(file: File) -> Vec<(Map<String, Value>, File)> {
    let mut groups: Vec<(Map<String, Value>, File)> = Vec::new();
    for (at, line) in file.lines {
        let ours = settings(&line);
        match groups.iter_mut().find(|(theirs, _)| *theirs == ours) {
            Some((_, group)) => group.lines.push((at, line)),
            None => groups.push((ours, File { lines: vec![(at, line)] })),
        }
    }
    groups
}

/// A line's settings: every key but the outcomes, the seed and the provenance; its
/// method is one of them here (a row a run, not a column a method).
fn settings(line: &Map<String, Value>) -> Map<String, Value> {
    line.iter()
        .filter(|(key, _)| (!NOT_SETTINGS.contains(&key.as_str()) || *key == "method") && *key != "realtime")
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect()
}

/// The flags of a row whose settings `ours` differ from its task's first row's `theirs`
/// (`base`): `--method` where the method does, then the other settings that differ.
fn flags_against(
    ours: &Map<String, Value>,
    theirs: &Map<String, Value>,
    base: &File,
    file: &File,
) -> Result<String, String> {
    let mut flags = Vec::new();
    if let Some(method) =
        ours.get("method").and_then(Value::as_str).filter(|_| ours.get("method") != theirs.get("method"))
    {
        flags.push(format!("--method {method}"));
    }
    let (at, line) = &file.lines[0];
    line_flags(at, line, &base.lines[0].1, &mut flags)?;
    joined(file, flags)
}
