//! Reading a task file and resolving it against a model: every name looked up in the
//! model once, every length and value checked, every error naming the file, the line
//! and the key.

use std::path::{Path, PathBuf};

use crate::engine::{Data, Model, NameKind};
use crate::error::{Error, Result};
use crate::task::cost::Norm;
use crate::task::file::file_task::{Check, FileTask, FileTerm, Progress, Push, Rule, Side, Start};
use crate::task::file::gait::Gait;
use crate::task::file::quantity::Goal;
use crate::task::file::schema::{RawTaskFile, RawTerm};

/// What a quantity may name besides the model: the file's goals and gaits, each read and
/// checked once.
pub(super) struct Sources {
    pub goals: Vec<Goal>,
    pub gaits: Vec<Gait>,
}

/// A task file, read and parsed but not yet resolved against a model.
#[derive(Debug)]
pub struct TaskFile {
    path: PathBuf,
    text: String,
    raw: RawTaskFile,
}

impl TaskFile {
    /// Reads and parses `path`; a syntax error, an unknown key or a value of the wrong
    /// type is an error that names the file, the line and the key.
    pub fn read(path: impl AsRef<Path>) -> Result<TaskFile> {
        let path = path.as_ref();
        let text =
            std::fs::read_to_string(path).map_err(|source| Error::Unreadable { file: path.to_path_buf(), source })?;
        TaskFile::parse(path, text)
    }

    /// Parses `text` as the task file at `path` (which only names it and anchors the
    /// model's relative path).
    pub fn parse(path: impl AsRef<Path>, text: String) -> Result<TaskFile> {
        let path = path.as_ref().to_path_buf();
        match toml::from_str::<RawTaskFile>(&text) {
            Ok(raw) => Ok(TaskFile { path, text, raw }),
            Err(e) => {
                let line = e.span().map_or(0, |s| line_of(&text, s.start));
                let message = e.message().trim().to_string();
                let key = key_of_message(&message)
                    .or_else(|| e.span().and_then(|s| key_at(&text, s.start)))
                    .unwrap_or_else(|| "(syntax)".into());
                Err(Error::TaskFile { file: path, line, key, message })
            }
        }
    }

    /// The file's text, as read.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The task's name: the file's `name`, or its stem.
    pub fn name(&self) -> String {
        match &self.raw.name {
            Some(name) => name.get_ref().clone(),
            None => self.path.file_stem().map_or("task".into(), |s| s.to_string_lossy().into_owned()),
        }
    }

    /// The model the file names, relative to the file's folder.
    pub fn model_path(&self) -> PathBuf {
        let dir = self.path.parent().unwrap_or(Path::new(""));
        dir.join(self.raw.model.get_ref())
    }

    /// Control steps per episode.
    pub fn steps(&self) -> usize {
        usize::try_from(*self.raw.steps.get_ref()).unwrap_or(0)
    }

    pub(super) fn error<T>(&self, span: std::ops::Range<usize>, key: &str, message: impl Into<String>) -> Result<T> {
        Err(Error::TaskFile {
            file: self.path.clone(),
            line: line_of(&self.text, span.start),
            key: key.into(),
            message: message.into(),
        })
    }

    /// Resolves the file against `model` (the file's own, or the one `--model` names).
    pub fn build(&self, model: &Model) -> Result<FileTask> {
        let raw = &self.raw;
        let frame_skip = *raw.frame_skip.get_ref();
        if frame_skip < 1 {
            return self.error(raw.frame_skip.span(), "frame_skip", "must be at least 1");
        }
        let steps = *raw.steps.get_ref();
        if steps < 1 {
            return self.error(raw.steps.span(), "steps", "must be at least 1");
        }
        if model.nu() == 0 {
            return self.error(raw.model.span(), "model", "the model has no actuator: there is nothing to plan");
        }
        let control_dt = model.timestep() * frame_skip as f64;
        let start = self.start(model)?;
        let sources = Sources { goals: self.goals(model)?, gaits: self.gaits()? };
        let mut terms = Vec::new();
        if raw.cost.get_ref().is_empty() {
            return self.error(raw.cost.span(), "cost", "a task needs at least one cost term");
        }
        for (i, term) in raw.cost.get_ref().iter().enumerate() {
            let key = format!("cost[{i}]");
            let t = term.get_ref();
            let residual = self.quantity(&t.residual, &format!("{key}.residual"), model, &sources)?;
            let target = self.target(t.target.as_ref(), &residual, &format!("{key}.target"), model, &sources)?;
            let weight = *t.weight.get_ref();
            if !(weight.is_finite() && weight >= 0.0) {
                return self.error(
                    t.weight.span(),
                    &format!("{key}.weight"),
                    format!("must be finite and >= 0, got {weight}"),
                );
            }
            let norm = self.norm(t, &key)?;
            let only = match t.only.as_ref().map(|s| (s.get_ref().as_str(), s.span())) {
                None | Some(("both", _)) => Side::Both,
                Some(("below", _)) => Side::Below,
                Some(("above", _)) => Side::Above,
                Some((other, span)) => {
                    return self.error(
                        span,
                        &format!("{key}.only"),
                        format!("`{other}` is not one of both, below, above"),
                    )
                }
            };
            let name = t.name.clone().unwrap_or_else(|| format!("term {i}"));
            terms.push(FileTerm { name, residual, target, only, norm, weight });
        }
        let progress = self.progress(model, &sources)?;
        let (rule, checks) = self.success(model, &sources, control_dt, steps as usize)?;
        let pushes = self.pushes(model)?;
        let planner = raw
            .planner
            .iter()
            .map(|(k, v)| (k.clone(), v.get_ref().clone(), line_of(&self.text, v.span().start)))
            .collect();
        Ok(FileTask {
            name: self.name(),
            description: raw.description.clone().unwrap_or_default(),
            path: self.path.clone(),
            model_path: self.model_path(),
            frame_skip: frame_skip as usize,
            steps: steps as usize,
            start,
            terms,
            progress,
            rule,
            checks,
            goals: sources.goals,
            pushes,
            planner,
            model: model.try_clone()?,
        })
    }

    fn start(&self, model: &Model) -> Result<Start> {
        let mut data = Data::new(model)?;
        data.reset()?;
        let mut start =
            Start { qpos: data.qpos().to_vec(), qvel: data.qvel().to_vec(), ctrl: vec![0.0; model.nu()], time: 0.0 };
        let Some(raw) = &self.raw.start else { return Ok(start) };
        let s = raw.get_ref();
        if let Some(key) = &s.keyframe {
            if s.qpos.is_some() || s.qvel.is_some() || s.ctrl.is_some() {
                return self.error(key.span(), "start", "give a keyframe or qpos/qvel/ctrl, not both");
            }
            let frame =
                model.keyframe(key.get_ref()).or_else(|e| self.error(key.span(), "start.keyframe", e.to_string()))?;
            return Ok(Start { qpos: frame.qpos, qvel: frame.qvel, ctrl: frame.ctrl, time: frame.time });
        }
        for (values, len, key, what) in [
            (&s.qpos, model.nq(), "start.qpos", "nq"),
            (&s.qvel, model.nv(), "start.qvel", "nv"),
            (&s.ctrl, model.nu(), "start.ctrl", "nu"),
        ] {
            if let Some(v) = values {
                if v.get_ref().len() != len {
                    return self.error(
                        v.span(),
                        key,
                        format!("{} values for a model with {what} = {len}", v.get_ref().len()),
                    );
                }
            }
        }
        if let Some(q) = &s.qpos {
            start.qpos = q.get_ref().clone();
        }
        if let Some(v) = &s.qvel {
            start.qvel = v.get_ref().clone();
        }
        if let Some(u) = &s.ctrl {
            start.ctrl = u.get_ref().clone();
        }
        Ok(start)
    }

    fn goals(&self, model: &Model) -> Result<Vec<Goal>> {
        let mut goals = Vec::new();
        for (name, raw) in &self.raw.goal {
            let key = format!("goal.{name}");
            let g = raw.get_ref();
            let mut waypoints = Vec::new();
            if g.waypoints.get_ref().is_empty() {
                return self.error(
                    g.waypoints.span(),
                    &format!("{key}.waypoints"),
                    "a goal needs at least one waypoint",
                );
            }
            for (i, w) in g.waypoints.get_ref().iter().enumerate() {
                let w = w.get_ref();
                let p = w.position.get_ref();
                if p.len() != 3 {
                    let k = format!("{key}.waypoints[{i}].position");
                    return self.error(w.position.span(), &k, format!("{} values for a position (x, y, z)", p.len()));
                }
                let at = *w.at.get_ref();
                if waypoints.last().is_some_and(|&(t, _, _)| at < t) || !at.is_finite() {
                    return self.error(
                        w.at.span(),
                        &format!("{key}.waypoints[{i}].at"),
                        "waypoint times must be finite and in order",
                    );
                }
                waypoints.push((at, [p[0], p[1], p[2]], w.heading.to_radians()));
            }
            let mocap = match &g.mocap {
                // A model without the body (an unmodified robot file) shows no goal.
                Some(body) if model.find(NameKind::Body, body.get_ref()).is_ok() => Some(
                    model
                        .mocap(body.get_ref())
                        .or_else(|e| self.error(body.span(), &format!("{key}.mocap"), e.to_string()))?,
                ),
                _ => None,
            };
            goals.push(Goal { name: name.clone(), waypoints, mocap, preview: g.preview });
        }
        Ok(goals)
    }

    /// Every `[gait.NAME]`, each value checked.
    pub(super) fn gaits(&self) -> Result<Vec<Gait>> {
        let mut gaits = Vec::new();
        for (name, raw) in &self.raw.gait {
            let key = format!("gait.{name}");
            let g = raw.get_ref();
            let (cadence, duty, amplitude) = (*g.cadence.get_ref(), *g.duty.get_ref(), *g.amplitude.get_ref());
            if !(cadence.is_finite() && cadence > 0.0) {
                return self.error(
                    g.cadence.span(),
                    &format!("{key}.cadence"),
                    format!("cycles a second, must be > 0, got {cadence}"),
                );
            }
            if !(duty > 0.0 && duty <= 1.0) {
                return self.error(
                    g.duty.span(),
                    &format!("{key}.duty"),
                    format!("the share of a cycle a foot stands, must be in (0, 1], got {duty}"),
                );
            }
            if !(amplitude.is_finite() && amplitude >= 0.0) {
                return self.error(
                    g.amplitude.span(),
                    &format!("{key}.amplitude"),
                    format!("must be finite and >= 0, got {amplitude}"),
                );
            }
            if !g.ground.is_finite() {
                return self.error(raw.span(), &format!("{key}.ground"), "must be finite");
            }
            let phases = g.phases.get_ref();
            if phases.is_empty() {
                return self.error(
                    g.phases.span(),
                    &format!("{key}.phases"),
                    "a gait needs a phase for at least one foot",
                );
            }
            if let Some(bad) = phases.iter().find(|p| !(**p >= 0.0 && **p < 1.0)) {
                return self.error(
                    g.phases.span(),
                    &format!("{key}.phases"),
                    format!("a phase is a share of the cycle, in [0, 1), got {bad}"),
                );
            }
            gaits.push(Gait { name: name.clone(), cadence, duty, amplitude, ground: g.ground, phases: phases.clone() });
        }
        Ok(gaits)
    }

    fn norm(&self, t: &RawTerm, key: &str) -> Result<Norm> {
        let name = t.norm.as_ref().map_or("quadratic", |n| n.get_ref().as_str());
        let span = t.norm.as_ref().map_or(t.weight.span(), |n| n.span());
        match (name, &t.p) {
            ("quadratic", None) => Ok(Norm::Quadratic),
            ("l2", None) => Ok(Norm::L2),
            ("smooth-abs", Some(p)) if *p.get_ref() > 0.0 && p.get_ref().is_finite() => {
                Ok(Norm::SmoothAbs(*p.get_ref()))
            }
            ("smooth-abs", Some(p)) => self.error(p.span(), &format!("{key}.p"), "must be finite and > 0"),
            ("smooth-abs", None) => {
                self.error(span, &format!("{key}.norm"), "smooth-abs needs its width p (p = 0.1, say)")
            }
            ("quadratic" | "l2", Some(p)) => {
                self.error(p.span(), &format!("{key}.p"), format!("the {name} norm takes no p"))
            }
            (other, _) => {
                self.error(span, &format!("{key}.norm"), format!("`{other}` is not one of quadratic, smooth-abs, l2"))
            }
        }
    }

    fn progress(&self, model: &Model, sources: &Sources) -> Result<Progress> {
        let p = self.raw.progress.get_ref();
        let residual = self.quantity(&p.residual, "progress.residual", model, sources)?;
        let target = match &p.target {
            None => {
                if residual.len() != 1 {
                    return self.error(
                        p.residual.span(),
                        "progress.residual",
                        format!("a progress readout is one number, this residual has {} (choose one with index, or give a target to measure the distance to)", residual.len()),
                    );
                }
                None
            }
            Some(_) => Some(self.target(p.target.as_ref(), &residual, "progress.target", model, sources)?),
        };
        let threshold = *p.threshold.get_ref();
        if !threshold.is_finite() {
            return self.error(p.threshold.span(), "progress.threshold", "must be finite");
        }
        let name = p.name.clone().unwrap_or_else(|| "progress".into());
        Ok(Progress { name, residual, target, threshold })
    }

    fn success(&self, model: &Model, sources: &Sources, control_dt: f64, steps: usize) -> Result<(Rule, Vec<Check>)> {
        let Some(raw) = &self.raw.success else { return Ok((Rule::Settle, Vec::new())) };
        let s = raw.get_ref();
        let rule = match s.rule.as_ref().map(|r| (r.get_ref().as_str(), r.span())) {
            None | Some(("settle", _)) => Rule::Settle,
            Some(("always", _)) => Rule::Always,
            Some(("at", span)) => {
                let Some(at) = &s.at else {
                    return self.error(span, "success.at", "rule = \"at\" needs the times: at = [5.0, 10.0]");
                };
                let end = control_dt * steps as f64;
                if at.get_ref().is_empty() || at.get_ref().iter().any(|&t| !(t > 0.0 && t <= end + 1e-9)) {
                    return self.error(
                        at.span(),
                        "success.at",
                        format!("times must be within the episode, (0, {end}] s"),
                    );
                }
                Rule::At(at.get_ref().clone())
            }
            Some((other, span)) => {
                return self.error(span, "success.rule", format!("`{other}` is not one of settle, always, at"))
            }
        };
        if let (Some(at), false) = (&s.at, matches!(rule, Rule::At(_))) {
            return self.error(at.span(), "success.at", "times are for rule = \"at\"");
        }
        let mut checks = Vec::new();
        for (i, f) in s.floor.iter().enumerate() {
            let key = format!("success.floor[{i}]");
            let quantity = self.scalar(&f.get_ref().residual, &format!("{key}.residual"), model, sources)?;
            checks.push(Check::Floor { quantity, min: *f.get_ref().min.get_ref() });
        }
        for (i, m) in s.mean.iter().enumerate() {
            let key = format!("success.mean[{i}]");
            let m = m.get_ref();
            let quantity = self.scalar(&m.residual, &format!("{key}.residual"), model, sources)?;
            let seconds = *m.seconds.get_ref();
            if !(seconds > 0.0 && seconds.is_finite()) {
                return self.error(m.seconds.span(), &format!("{key}.seconds"), "must be finite and > 0");
            }
            let window = ((seconds / control_dt).round() as usize).max(1);
            let tolerance = *m.tolerance.get_ref();
            if tolerance.is_nan() || tolerance < 0.0 {
                return self.error(m.tolerance.span(), &format!("{key}.tolerance"), "must be >= 0");
            }
            checks.push(Check::Mean { quantity, steps: window, target: *m.target.get_ref(), tolerance });
        }
        Ok((rule, checks))
    }

    fn pushes(&self, model: &Model) -> Result<Vec<Push>> {
        let mut pushes = Vec::new();
        for (i, p) in self.raw.push.iter().enumerate() {
            let key = format!("push[{i}]");
            let p = p.get_ref();
            let body = model
                .find(NameKind::Body, p.body.get_ref())
                .or_else(|e| self.error(p.body.span(), &format!("{key}.body"), e.to_string()))?;
            let f = p.force.get_ref();
            if f.len() != 3 || f.iter().any(|x| !x.is_finite()) {
                return self.error(
                    p.force.span(),
                    &format!("{key}.force"),
                    "a force is three finite numbers (x, y, z), N",
                );
            }
            let (from, duration) = (*p.at.get_ref(), *p.duration.get_ref());
            if !(duration > 0.0 && duration.is_finite() && from.is_finite()) {
                return self.error(p.duration.span(), &format!("{key}.duration"), "must be finite and > 0");
            }
            pushes.push(Push { body, from, until: from + duration, force: [f[0], f[1], f[2]] });
        }
        Ok(pushes)
    }
}

/// The 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The key a serde message names (`unknown field `wieght``).
fn key_of_message(message: &str) -> Option<String> {
    for marker in ["unknown field `", "missing field `"] {
        if let Some(start) = message.find(marker) {
            let rest = &message[start + marker.len()..];
            if let Some(end) = rest.find('`') {
                return Some(rest[..end].to_string());
            }
        }
    }
    None
}

/// The key whose value starts at byte `offset` (a value of the wrong type): what stands
/// before the `=` on that line, inside an inline table the last key of it.
fn key_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let before = text[start..offset].trim_end().strip_suffix('=')?;
    let key = before.rsplit(['{', ',']).next()?.trim();
    let bare = |c: char| c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.';
    if key.is_empty() || !key.chars().all(bare) {
        return None;
    }
    Some(format!("{}{key}", table_at(&text[..start])))
}

/// The table the end of `text` is in, as the loader's keys name it: `goal.course.`
/// under `[goal.course]`, `cost[1].` under the second `[[cost]]`, nothing at the top.
fn table_at(text: &str) -> String {
    let headers: Vec<&str> = text.lines().map(str::trim).filter(|l| l.starts_with('[')).collect();
    let Some(last) = headers.last() else { return String::new() };
    // `[[cost]]  # a comment` names `cost`
    let name = |h: &str| h.split('#').next().unwrap_or(h).trim().trim_matches(['[', ']']).trim().to_string();
    if last.starts_with("[[") {
        let array = name(last);
        let index = headers.iter().filter(|h| h.starts_with("[[") && name(h) == array).count() - 1;
        format!("{array}[{index}].")
    } else {
        format!("{}.", name(last))
    }
}
