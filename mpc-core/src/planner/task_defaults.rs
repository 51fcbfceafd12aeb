//! The planner's settings each built-in task runs with unless told otherwise: the
//! chapter's for the cartpole; for the others, what they need (and why, beside each);
//! for a task file, its `[planner]` table over the chapter's.

use crate::error::{Error, Result};
use crate::planner::config::PlannerConfig;
use crate::planner::plan_physics::PlanPhysics;
use crate::planner::preset::Preset;
use crate::planner::settings::{PlannerSettings, ReadSettings};
use crate::task::any::AnyTask;
use crate::task::builtin::TaskName;
use crate::task::file::file_task::FileTask;

/// What a task runs with unless told otherwise.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskDefaults {
    /// Control steps per episode.
    pub steps: usize,
    /// The planner's settings (the method is the caller's).
    pub config: PlannerConfig,
    /// The planner's own physics (none for the built-in tasks: they plan at the world's).
    pub physics: PlanPhysics,
}

impl TaskDefaults {
    /// `steps` control steps with `config`, planning through the world's physics.
    pub fn new(steps: usize, config: PlannerConfig) -> TaskDefaults {
        TaskDefaults { steps, config, physics: PlanPhysics::default() }
    }

    /// The planner's settings of a run: these defaults, changed by `preset`, then by
    /// every setting `given` (its method too, else the task's own). Not yet validated:
    /// [`PlannerConfig::validate`].
    pub fn planner(&self, preset: Option<Preset>, given: &PlannerSettings) -> PlannerConfig {
        let base = PlannerConfig { method: given.method.unwrap_or(self.config.method), ..self.config.clone() };
        given.over(preset.map_or(base.clone(), |p| p.apply(base)))
    }
}

impl TaskName {
    /// Its defaults: the chapter's for the cartpole; for the others, what they need.
    pub fn defaults(self) -> TaskDefaults {
        let chapter = PlannerConfig::default();
        match self {
            TaskName::Cartpole => TaskDefaults::new(120, chapter),
            // 4 s ahead (100 steps of 40 ms), 16 samples of one refinement, then two
            // iLQR steps on the result, over 20 s: sampling alone cannot hold the top
            // (docs/tasks.md). No knots: the gradient's plan is per step,
            // and a spline would re-fit it every control step. Predictive sampling holds
            // every seed; CEM and MPPI average the gradient's plan away.
            TaskName::Acrobot => TaskDefaults::new(
                500,
                PlannerConfig { horizon: 100, samples: 16, iters: 1, init_std: 0.3, gradient_iters: 2, ..chapter },
            ),
            // hydrax's 1 s ahead (50 steps of 20 ms) on 4 knots; 128 samples, and a
            // narrower start (0.3 of gear 20) than the chapter's 1.0, which loses the
            // balance on about half the seeds (docs/experiments.md).
            TaskName::DoubleCartpole => {
                TaskDefaults::new(250, PlannerConfig { horizon: 50, knots: 4, samples: 128, init_std: 0.3, ..chapter })
            }
            // MJPC's 0.5 s horizon: the chapter's 25 steps of 20 ms.
            TaskName::Particle => TaskDefaults::new(250, chapter),
            // hydrax's 0.6 s ahead (30 steps of 20 ms) on 5 knots, over 10 s; one
            // refinement, as predictive sampling plans it; 256 samples, not hydrax's 128,
            // which let the torso dip under the fall line on one seed of ten (docs/experiments.md).
            TaskName::Walker => TaskDefaults::new(
                500,
                PlannerConfig { horizon: 30, knots: 5, samples: 256, iters: 1, init_std: 0.3, ..chapter },
            ),
        }
    }
}

/// The `[planner]` keys a task file may set: the CLI's flag names, the planner's
/// settings ([`PlannerSettings`]) and then its physics ([`PlanPhysics`]).
fn task_file_planner_keys() -> Vec<&'static str> {
    PlannerSettings::names().iter().chain(PlanPhysics::names()).copied().collect()
}

impl FileTask {
    /// Its defaults: its own episode length, and the chapter's planner changed by its
    /// `[planner]` table; a bad key or value is an error naming the file, line and key.
    pub fn defaults(&self) -> Result<TaskDefaults> {
        let fail = |key: &str, line: usize, message: String| Error::TaskFile {
            file: self.path.clone(),
            line,
            key: format!("planner.{key}"),
            message,
        };
        let (mut settings, mut physics) = (Vec::new(), Vec::new());
        for (key, value, line) in &self.planner {
            let entry = || [(key.clone(), value.clone())];
            // each key alone first, so that a bad one is named with its line
            if PlanPhysics::names().contains(&key.as_str()) {
                PlanPhysics::read_all(entry()).map_err(|m| fail(key, *line, m))?;
                physics.push((key.clone(), value.clone()));
            } else if PlannerSettings::names().contains(&key.as_str()) {
                PlannerSettings::read_all(entry()).map_err(|m| fail(key, *line, m))?;
                settings.push((key.clone(), value.clone()));
            } else {
                let known = task_file_planner_keys().join(", ");
                return Err(fail(key, *line, format!("not a planner setting (the settings: {known})")));
            }
        }
        // each key read alone above, so all of them together read too; what is wrong with
        // the table as a whole is named at its first line
        let first = self.planner.first().map_or(0, |p| p.2);
        let whole =
            |message: String| Error::TaskFile { file: self.path.clone(), line: first, key: "planner".into(), message };
        let settings = PlannerSettings::read_all(settings).map_err(whole)?;
        let physics = PlanPhysics::read_all(physics).map_err(whole)?;
        let config = settings.over(PlannerConfig::default());
        config.validate().map_err(|e| whole(e.to_string()))?;
        let timestep_line = self.planner.iter().find(|p| p.0 == "plan-timestep").map_or(0, |p| p.2);
        (physics.frame_skip(self.model.timestep(), self.frame_skip))
            .map_err(|e| fail("plan-timestep", timestep_line, e.to_string()))?;
        Ok(TaskDefaults { steps: self.steps, config, physics })
    }
}

impl AnyTask {
    /// Its defaults: a built-in task's ([`TaskName::defaults`]) or a task file's.
    pub fn defaults(&self) -> Result<TaskDefaults> {
        match self {
            AnyTask::Builtin(task) => Ok(task.name().defaults()),
            AnyTask::File(task) => task.defaults(),
        }
    }
}
