//! [`FileTask`]: a task read from a file, a [`Task`] like any built-in one. Its cost is
//! a table of terms over quantities read by name; its start, control period, progress
//! readout and success rule are the file's.

use std::ops::Deref;
use std::path::PathBuf;

use crate::engine::{Data, Model};
use crate::error::{Error, Result};
use crate::task::cost::{Norm, ResidualTerm, Residuals, ResidualsRead};
use crate::task::file::quantity::{Goal, Quantity};
use crate::task::record::{Metrics, StepRecord};
use crate::task::task_trait::Task;

/// One cost term: `weight * norm(residual - target)`, one-sided where `only` says so.
#[derive(Debug, Clone, PartialEq)]
pub struct FileTerm {
    /// What it measures.
    pub name: String,
    /// The quantity read.
    pub residual: Quantity,
    /// What it is compared with (zeros when the file gives none).
    pub target: Quantity,
    /// Which side of the target costs.
    pub only: Side,
    /// The norm.
    pub norm: Norm,
    /// The weight, >= 0.
    pub weight: f64,
}

/// Which deviations a term counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Both (the default).
    Both,
    /// Only a residual below its target (`only = "below"`): a floor, as the walker's height.
    Below,
    /// Only a residual above its target (`only = "above"`): a ceiling.
    Above,
}

/// Where an episode starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Start {
    /// Positions, length nq.
    pub qpos: Vec<f64>,
    /// Velocities, length nv.
    pub qvel: Vec<f64>,
    /// Controls held at the start (a keyframe's), length nu; the first plan replaces them.
    pub ctrl: Vec<f64>,
    /// Simulation time, s.
    pub time: f64,
}

/// The progress readout: a scalar quantity, or minus the distance of a quantity to a target.
#[derive(Debug, Clone, PartialEq)]
pub struct Progress {
    /// What it measures, for axis labels.
    pub name: String,
    /// The quantity read.
    pub residual: Quantity,
    /// When given: the readout is `-|residual - target|`.
    pub target: Option<Quantity>,
    /// Success threshold.
    pub threshold: f64,
}

/// When an episode counts as done.
#[derive(Debug, Clone, PartialEq)]
pub enum Rule {
    /// Progress at or above the threshold over the whole settle window, the last quarter
    /// of the episode (the built-in tasks' default).
    Settle,
    /// Progress at or above the threshold on every step.
    Always,
    /// Progress at or above the threshold at the last step before each of these times, s.
    At(Vec<f64>),
}

/// A check on a recorded state beyond the progress rule.
#[derive(Debug, Clone, PartialEq)]
pub enum Check {
    /// The scalar quantity stays at or above `min` on every step.
    Floor {
        /// The quantity.
        quantity: Quantity,
        /// Its floor.
        min: f64,
    },
    /// The scalar quantity's mean over the last `steps` steps is within `tolerance` of `target`.
    Mean {
        /// The quantity.
        quantity: Quantity,
        /// Control steps in the window.
        steps: usize,
        /// The mean it should have.
        target: f64,
        /// How far off it may be.
        tolerance: f64,
    },
}

/// A force on a body of the world, from `from` for `until - from` seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct Push {
    /// The body pushed.
    pub body: usize,
    /// Start and end time, s.
    pub from: f64,
    /// End time, s.
    pub until: f64,
    /// Force, N, world axes.
    pub force: [f64; 3],
}

/// A task read from a task file (see the module's documentation for the format).
#[derive(Debug)]
pub struct FileTask {
    /// Its name (the file's `name`, or the file's stem).
    pub name: String,
    /// One line on what it asks.
    pub description: String,
    /// The task file it was read from.
    pub path: PathBuf,
    /// The model the file names, resolved against the file's folder.
    pub model_path: PathBuf,
    /// Physics steps per control step.
    pub frame_skip: usize,
    /// Control steps per episode.
    pub steps: usize,
    /// Where an episode starts.
    pub start: Start,
    /// The cost.
    pub terms: Vec<FileTerm>,
    /// The progress readout.
    pub progress: Progress,
    /// The success rule on the progress readout.
    pub rule: Rule,
    /// Further checks on the recorded states.
    pub checks: Vec<Check>,
    /// The goals the task moves.
    pub goals: Vec<Goal>,
    /// Forces on the world only.
    pub pushes: Vec<Push>,
    /// The planner's defaults, by the CLI's flag names: `(key, value, line)`.
    pub planner: Vec<(String, toml::Value, usize)>,
    /// Its own copy of the model, for the checks on recorded states.
    pub(crate) model: Model,
}

impl FileTask {
    /// A copy with its own model: to change a term's weight or target (through the
    /// public fields) without touching the task it came from.
    pub fn try_clone(&self) -> Result<FileTask> {
        Ok(FileTask {
            name: self.name.clone(),
            description: self.description.clone(),
            path: self.path.clone(),
            model_path: self.model_path.clone(),
            frame_skip: self.frame_skip,
            steps: self.steps,
            start: self.start.clone(),
            terms: self.terms.clone(),
            progress: self.progress.clone(),
            rule: self.rule.clone(),
            checks: self.checks.clone(),
            goals: self.goals.clone(),
            pushes: self.pushes.clone(),
            planner: self.planner.clone(),
            model: self.model.try_clone()?,
        })
    }

    /// `sum weight * norm(residual - target)` over the terms, as a plan made at
    /// `plan_time` sees them (the world's where it is `None`).
    fn cost_of<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], plan_time: Option<f64>) -> f64 {
        let mut total = 0.0;
        self.each_residual(data, action, plan_time, |term, value| total += term.weight * term.norm.of(value));
        total
    }

    /// Fills `out` (cleared first) with every term's residual ([`Task::residuals`]).
    fn residuals_of<M: Deref<Target = Model>>(
        &self,
        data: &Data<M>,
        action: &[f64],
        plan_time: Option<f64>,
        out: &mut Residuals,
    ) {
        out.values.clear();
        out.terms.clear();
        self.each_residual(data, action, plan_time, |term, value| {
            out.values.extend_from_slice(value);
            out.terms.push(ResidualTerm { len: value.len(), weight: term.weight, norm: term.norm });
        });
    }

    /// Calls `f` with every term and its residual, `residual - target` kept to the
    /// term's side (and zero for a foot its gait lets stand), in the file's order.
    fn each_residual<M: Deref<Target = Model>>(
        &self,
        data: &Data<M>,
        action: &[f64],
        plan_time: Option<f64>,
        mut f: impl FnMut(&FileTerm, &[f64]),
    ) {
        let mut value = Vec::new();
        let mut target = Vec::new();
        for term in &self.terms {
            value.clear();
            target.clear();
            term.residual.read_planned(data, action, &self.goals, plan_time, &mut value);
            term.target.read_planned(data, action, &self.goals, plan_time, &mut target);
            for (k, (v, t)) in value.iter_mut().zip(&target).enumerate() {
                // a gait asks nothing of a standing foot
                if !term.target.asks_at(data.time(), k) {
                    *v = 0.0;
                    continue;
                }
                *v -= t;
                *v = match term.only {
                    Side::Both => *v,
                    Side::Below => v.min(0.0),
                    Side::Above => v.max(0.0),
                };
            }
            f(term, &value);
        }
    }

    /// The progress readout of the state `data` is in.
    fn progress_of<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        let mut value = Vec::new();
        self.progress.residual.read(data, &[], &self.goals, &mut value);
        match &self.progress.target {
            None => value[0],
            Some(target) => {
                let mut t = Vec::new();
                target.read(data, &[], &self.goals, &mut t);
                -value.iter().zip(&t).map(|(v, t)| (v - t) * (v - t)).sum::<f64>().sqrt()
            }
        }
    }

    /// Control period, s.
    pub fn control_dt(&self) -> f64 {
        self.model.timestep() * self.frame_skip as f64
    }

    /// The values of a scalar quantity at every recorded step: the recorded state put back
    /// into the task's own model and `mj_forward`ed (so positions and sensors describe
    /// the state after the step).
    fn replay(&self, quantity: &Quantity, steps: &[StepRecord]) -> Result<Vec<f64>> {
        let mut data = Data::new(&self.model)?;
        let mut out = Vec::with_capacity(steps.len());
        let mut value = Vec::new();
        for (k, step) in steps.iter().enumerate() {
            if step.qpos.len() != self.model.nq() || step.qvel.len() != self.model.nv() {
                return Err(Error::Shape(format!(
                    "a recorded step of {} positions for a model of {}",
                    step.qpos.len(),
                    self.model.nq()
                )));
            }
            data.qpos_mut().copy_from_slice(&step.qpos);
            data.qvel_mut().copy_from_slice(&step.qvel);
            data.set_time(self.start.time + (k + 1) as f64 * self.control_dt());
            data.forward()?;
            value.clear();
            quantity.read(&data, &step.action, &self.goals, &mut value);
            out.push(value[0]);
        }
        Ok(out)
    }

    fn rule_holds(&self, progress: &[f64]) -> bool {
        let threshold = self.progress.threshold;
        match &self.rule {
            Rule::Settle => !progress.is_empty() && Metrics::of(&[], progress, threshold).upright_frac >= 1.0,
            Rule::Always => !progress.is_empty() && progress.iter().all(|&p| p >= threshold),
            Rule::At(times) => times.iter().all(|&t| {
                // the last step that ends at or before t
                let k = ((t - self.start.time) / self.control_dt() + 1e-9).floor() as usize;
                k >= 1 && k <= progress.len() && progress[k - 1] >= threshold
            }),
        }
    }
}

impl Task for FileTask {
    fn frame_skip(&self) -> usize {
        self.frame_skip
    }

    fn reset<M: Deref<Target = Model>>(&self, data: &mut Data<M>) -> Result<()> {
        data.reset()?;
        data.qpos_mut().copy_from_slice(&self.start.qpos);
        data.qvel_mut().copy_from_slice(&self.start.qvel);
        data.ctrl_mut().copy_from_slice(&self.start.ctrl);
        data.set_time(self.start.time);
        self.before_step(data);
        data.forward()
    }

    fn state_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64]) -> f64 {
        self.cost_of(data, action, None)
    }

    fn residuals<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], out: &mut Residuals) -> bool {
        self.residuals_of(data, action, None, out);
        true
    }

    /// The most any term's residual or target reads.
    fn residuals_read(&self) -> ResidualsRead {
        let quantities = self.terms.iter().flat_map(|term| [&term.residual, &term.target]);
        quantities.map(|q| q.reading.reads()).max().unwrap_or(ResidualsRead::Poses)
    }

    /// A goal with `preview = false` is scored where it stood at `plan_time`.
    fn planned_cost<M: Deref<Target = Model>>(&self, data: &Data<M>, action: &[f64], plan_time: f64) -> f64 {
        self.cost_of(data, action, Some(plan_time))
    }

    fn planned_residuals<M: Deref<Target = Model>>(
        &self,
        data: &Data<M>,
        action: &[f64],
        plan_time: f64,
        out: &mut Residuals,
    ) -> bool {
        self.residuals_of(data, action, Some(plan_time), out);
        true
    }

    fn progress<M: Deref<Target = Model>>(&self, data: &Data<M>) -> f64 {
        self.progress_of(data)
    }

    fn success_threshold(&self) -> f64 {
        self.progress.threshold
    }

    /// Moves every goal's mocap body (where it has one) to where the goal is now.
    fn before_step<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        for goal in &self.goals {
            if let Some(mocap) = goal.mocap {
                let (position, heading) = goal.at(data.time());
                data.set_mocap_pos(mocap, position);
                let half = heading / 2.0;
                data.set_mocap_quat(mocap, [half.cos(), 0.0, 0.0, half.sin()]);
            }
        }
    }

    /// The pushes: each body's force while its window is open, none outside it.
    fn disturb<M: Deref<Target = Model>>(&self, data: &mut Data<M>) {
        // within a microsecond: the time is a sum of timesteps, and a push at 1.0 s must
        // not miss the step that starts at 0.9999999999999 s
        let t = data.time() + 1e-6;
        for push in &self.pushes {
            let on = t >= push.from && t < push.until;
            let f = if on { push.force } else { [0.0; 3] };
            data.set_body_force(push.body, [f[0], f[1], f[2], 0.0, 0.0, 0.0]);
        }
    }

    /// The progress rule, then every check; a check that cannot be replayed fails.
    fn succeeded(&self, steps: &[StepRecord]) -> bool {
        let progress: Vec<f64> = steps.iter().map(|s| s.progress).collect();
        if !self.rule_holds(&progress) {
            return false;
        }
        self.checks.iter().all(|check| match check {
            Check::Floor { quantity, min } => self.replay(quantity, steps).is_ok_and(|v| v.iter().all(|x| x >= min)),
            Check::Mean { quantity, steps: window, target, tolerance } => {
                steps.len() >= *window
                    && self.replay(quantity, steps).is_ok_and(|v| {
                        let last = &v[v.len() - window..];
                        let mean = last.iter().sum::<f64>() / last.len().max(1) as f64;
                        (mean - target).abs() <= *tolerance
                    })
            }
        })
    }
}
