//! The third layout of a results table: one row per results file (a task at its defaults,
//! or at the flags its row names), one column per method's successes, then the random
//! baseline's, the mean costs and the planner's `mj_step`s an episode, as docs/tasks.md's
//! "every task at its defaults" reads. A block `<!-- results by method: FILES -->` is
//! rendered so; each file is the `mpc sweep --json` lines of one task over several methods.
//!
//! A row is labelled by its task; a later row of a task already shown adds the settings
//! in which its lines differ from that first row's (`--knots 0 --gradient-iters 1`), read
//! from the lines themselves, so a label cannot claim flags its runs did not have.

use serde_json::{Map, Value};

/// The keys of a line that are outcomes or provenance, not settings a label would name.
pub(crate) const NOT_SETTINGS: &[&str] = &[
    "task",
    "seed",
    "method",
    "mpc",
    "random",
    "success",
    "random_success",
    "mj_steps",
    "sim_mj_steps",
    "env_mj_steps",
    "diverged_rollouts",
    "threads",
    "wall_s",
    "model",
    "mujoco",
    "device",
];

/// The opt-in settings a report leaves out while they are off (`ShownSettings` in
/// mpc-core's `planner/settings.rs` hides each at the chapter's value), and that value as
/// its flag takes it: a line without the key ran with the setting off.
const OFF_WHEN_ABSENT: &[(&str, &str)] = &[
    ("std_scale", "uniform"),
    ("derivatives", "task-step"),
    ("derivative_skip", "0"),
    ("line_search_batch", "1"),
    ("wide_std", "0"),
];

/// One file's lines, each with where it came from (`name:line`).
pub(crate) struct File {
    pub(crate) lines: Vec<(String, Map<String, Value>)>,
}

impl File {
    pub(crate) fn read(name: &str, text: &str) -> Result<File, String> {
        let mut lines = Vec::new();
        for (at, value) in crate::results::json_lines(name, text)? {
            match value {
                Value::Object(map) => lines.push((at, map)),
                _ => return Err(format!("{at}: not a JSON object")),
            }
        }
        if lines.is_empty() {
            return Err(format!("{name}: no results"));
        }
        Ok(File { lines })
    }

    pub(crate) fn text(&self, key: &str) -> Result<&str, String> {
        let (at, first) = &self.lines[0];
        first.get(key).and_then(Value::as_str).ok_or_else(|| format!("{at}: no `{key}`"))
    }

    fn of_method<'a>(&'a self, method: &'a str) -> impl Iterator<Item = &'a (String, Map<String, Value>)> + 'a {
        self.lines.iter().filter(move |(_, v)| v.get("method").and_then(Value::as_str) == Some(method))
    }
}

/// The table of the files in `files` (each a name and its text), one row a file.
pub fn method_table(files: &[(&str, String)]) -> Result<String, String> {
    let files: Vec<File> = files.iter().map(|(name, text)| File::read(name, text)).collect::<Result<_, _>>()?;
    let release = files[0].text("mujoco")?.to_string();
    let mut methods: Vec<String> = Vec::new();
    for file in &files {
        if file.text("mujoco")? != release {
            return Err(format!("{}: lines of another MuJoCo release than {release}", file.lines[0].0));
        }
        for (at, line) in &file.lines {
            let method = line.get("method").and_then(Value::as_str).ok_or_else(|| format!("{at}: no `method`"))?;
            if !methods.iter().any(|m| m == method) {
                methods.push(method.to_string());
            }
        }
    }
    let upper: Vec<String> = methods.iter().map(|m| m.to_uppercase()).collect();
    let mut out = format!(
        "| task (MuJoCo {release}) | {} | random | mean cost {} / random | planner's mj_steps an episode |\n|---|{}---|---|---|\n",
        upper.join(" | "),
        upper.join(" / "),
        "---|".repeat(methods.len()),
    );
    for (index, file) in files.iter().enumerate() {
        let task = file.text("task")?;
        let first_of_task = files[..index].iter().find(|f| f.text("task").ok() == Some(task));
        let label = match first_of_task {
            None => task.to_string(),
            Some(base) => format!("{task}, `{}`", differing_flags(base, file, &methods)?),
        };
        let mut cells = Vec::new();
        let mut costs = Vec::new();
        for method in &methods {
            let runs: Vec<_> = file.of_method(method).collect();
            if runs.is_empty() {
                cells.push("not run".to_string());
                costs.push("-".to_string());
                continue;
            }
            let won = runs.iter().filter(|(_, v)| v.get("success") == Some(&Value::Bool(true))).count();
            let count = format!("{won}/{}", runs.len());
            cells.push(if won == runs.len() { format!("**{count}**") } else { count });
            costs.push(cost(crate::results::mean(runs.iter().map(|(at, v)| number(at, v, &["mpc", "mean_cost"])))?));
        }
        let (random_won, random_seeds, random_cost) = baseline(file)?;
        let steps: Vec<f64> =
            file.lines.iter().map(|(at, v)| number(at, v, &["sim_mj_steps"])).collect::<Result<_, _>>()?;
        out += &format!(
            "| {label} | {} | {random_won}/{random_seeds} | {} / {} | {} |\n",
            cells.join(" | "),
            costs.join(" / "),
            cost(random_cost),
            crate::results::span(&steps, |x| crate::results::thousands(x as u64)),
        );
    }
    Ok(out)
}

/// The settings in which `file`'s lines differ from `base`'s, method by method, as flags.
pub(crate) fn differing_flags(base: &File, file: &File, methods: &[String]) -> Result<String, String> {
    let mut flags: Vec<String> = Vec::new();
    for method in methods {
        let (Some((at, ours)), Some((_, theirs))) = (file.of_method(method).next(), base.of_method(method).next())
        else {
            continue;
        };
        line_flags(at, ours, theirs, &mut flags)?;
    }
    joined(file, flags)
}

/// The flags in which one line's settings differ from another's, added to `flags` once
/// each: its own values, and an opt-in setting `theirs` reports and `ours` leaves out
/// (off in `ours`).
pub(crate) fn line_flags(
    at: &str,
    ours: &Map<String, Value>,
    theirs: &Map<String, Value>,
    flags: &mut Vec<String>,
) -> Result<(), String> {
    let mut add = |flag: String| {
        if !flags.contains(&flag) {
            flags.push(flag);
        }
    };
    for (key, value) in ours {
        if NOT_SETTINGS.contains(&key.as_str()) || theirs.get(key) == Some(value) {
            continue;
        }
        flags_of(key, value, theirs.get(key)).into_iter().for_each(&mut add);
    }
    // a setting the base's line reports and this one leaves out: off here
    let left_out = |key: &&String| !ours.contains_key(key.as_str()) && !NOT_SETTINGS.contains(&key.as_str());
    for key in theirs.keys().filter(left_out) {
        let Some((_, off)) = OFF_WHEN_ABSENT.iter().find(|(name, _)| name == key) else {
            return Err(format!("{at}: no `{key}`, which the row it is compared with has"));
        };
        add(format!("--{} {off}", key.replace('_', "-")));
    }
    Ok(())
}

/// `flags` sorted and joined, or an error naming `file` when there are none.
pub(crate) fn joined(file: &File, mut flags: Vec<String>) -> Result<String, String> {
    if flags.is_empty() {
        return Err(format!("{}: the same settings as an earlier row of its task", file.lines[0].0));
    }
    // in the keys' order, whether or not serde_json keeps the lines' own
    flags.sort();
    Ok(flags.join(" "))
}

/// The flags of a setting that differs from `base`'s: one, but for an object whose
/// fields are flags of their own (`plan_physics`'s `timestep` is `--plan-timestep`), one a
/// field that differs, and for an object that reports a run's outcome beside the flag
/// that asked for it (`realtime`, `latency`), only that flag: `--realtime` where the
/// base ran in lock step, `--latency-steps 2` where its `fixed_steps` differs.
fn flags_of(key: &str, value: &Value, base: Option<&Value>) -> Vec<String> {
    /// Objects whose fields are each a flag, and the flags' common prefix.
    const FIELDS_AS_FLAGS: &[(&str, &str)] = &[("plan_physics", "plan_")];
    /// Objects of outcomes, and which of their fields are the flags that set them.
    const OUTCOMES: &[(&str, &[(&str, &str)])] =
        &[("realtime", &[]), ("latency", &[("fixed_steps", "latency_steps"), ("us_per_mj_step", "latency_from_work")])];
    let field = |v: Option<&Value>, f: &str| v.and_then(|v| v.get(f)).cloned().unwrap_or(Value::Null);
    if let Some((_, fields)) = OUTCOMES.iter().find(|(object, _)| *object == key) {
        let base = base.filter(|b| !b.is_null());
        return match (value.is_null(), base) {
            (false, None) if fields.is_empty() => vec![format!("--{}", key.replace('_', "-"))],
            (true, _) => Vec::new(),
            _ => fields
                .iter()
                .filter(|(f, _)| field(Some(value), f) != field(base, f) && !field(Some(value), f).is_null())
                .map(|(f, name)| flag(name, &field(Some(value), f)))
                .collect(),
        };
    }
    let prefix = FIELDS_AS_FLAGS.iter().find(|(object, _)| *object == key).map(|(_, prefix)| prefix);
    match (prefix, value.as_object()) {
        (Some(prefix), Some(fields)) => fields
            .iter()
            .filter(|(field, v)| base.and_then(|b| b.get(field.as_str())) != Some(*v))
            .map(|(field, v)| flag(&format!("{prefix}{field}"), v))
            .collect(),
        _ => vec![flag(key, value)],
    }
}

/// `--gradient-iters 1` for `gradient_iters: 1`; a true switch is the bare flag.
fn flag(key: &str, value: &Value) -> String {
    let name = key.replace('_', "-");
    match value {
        Value::Bool(true) => format!("--{name}"),
        Value::String(s) => format!("--{name} {s}"),
        Value::Null => format!("--{name} none"),
        other => format!("--{name} {other}"),
    }
}

/// The baseline's successes, its seeds and its mean cost: one run a seed (the baseline
/// does not depend on the method), or an error naming a line whose baseline differs.
fn baseline(file: &File) -> Result<(usize, usize, f64), String> {
    let lines = file.lines.iter().map(|(at, line)| (at.as_str(), line.get("seed"), line.get("random")));
    let seen: Vec<_> = crate::results::first_of_each_seed(lines)?.into_iter().map(|i| &file.lines[i]).collect();
    let won = seen.iter().filter(|(_, line)| line.get("random_success") == Some(&Value::Bool(true))).count();
    let costs = seen.iter().map(|(at, line)| number(at, line, &["random", "mean_cost"]));
    Ok((won, seen.len(), crate::results::mean(costs)?))
}

pub(crate) fn number(at: &str, line: &Map<String, Value>, path: &[&str]) -> Result<f64, String> {
    let mut value = line.get(path[0]);
    for key in &path[1..] {
        value = value.and_then(|v| v.get(key));
    }
    value.and_then(Value::as_f64).ok_or_else(|| format!("{at}: no number at `{}`", path.join(".")))
}

/// A mean cost to four significant figures, as the docs have always written them.
fn cost(x: f64) -> String {
    if x.abs() >= 100.0 {
        format!("{x:.1}")
    } else if x.abs() >= 10.0 {
        format!("{x:.2}")
    } else {
        format!("{x:.3}")
    }
}
