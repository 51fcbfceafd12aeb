//! Which task a run plays, and where its model comes from: a built-in task by name
//! (`--task cartpole`, `Task("cartpole")`), a task file shipped inside the library by
//! name (`--task go1-walk`), or a task file by path (`--task-file FILE`, `Task(file=...)`);
//! a model file (`--model`, `model=`) replaces the task's own in each case.

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::engine::model::Model;
use crate::error::{Error, Result};
use crate::planner::task_defaults::TaskDefaults;
use crate::task::any::AnyTask;
use crate::task::builtin::TaskName;
use crate::task::file::load::TaskFile;
use crate::task::file::shipped::{Shipped, SHIPPED};

/// What a run's task names: `--task` or `--task-file`, `Task(name)` or `Task(file=...)`.
#[derive(Debug, Clone, PartialEq)]
pub enum TaskChoice {
    /// A built-in task.
    Builtin(TaskName),
    /// A task file shipped inside the binary.
    Shipped(Shipped),
    /// A task file on disk.
    File(PathBuf),
}

/// Every task name, the built-in tasks first (as `mpc tasks` lists them).
pub fn task_names() -> Vec<&'static str> {
    TaskName::ALL.iter().map(|t| t.name()).chain(SHIPPED.iter().map(|s| s.name)).collect()
}

impl TaskChoice {
    /// The task `--task NAME` or `--task-file PATH` names; an unknown name is an error
    /// that lists the known ones.
    pub fn of(task: &str, task_file: Option<&Path>) -> Result<TaskChoice> {
        if let Some(path) = task_file {
            return Ok(TaskChoice::File(path.to_path_buf()));
        }
        if let Ok(name) = task.parse::<TaskName>() {
            return Ok(TaskChoice::Builtin(name));
        }
        Shipped::find(task).map(TaskChoice::Shipped).ok_or_else(|| {
            Error::InvalidConfig(format!("unknown task `{task}` (expected one of {})", task_names().join(", ")))
        })
    }

    /// The task one word names, as an agent's `task_id` does: a built-in task, a task
    /// file shipped inside the library, or the path of a task file on disk; `None` where
    /// it is none of them.
    pub fn named(task_id: &str) -> Option<TaskChoice> {
        if let Ok(name) = task_id.parse::<TaskName>() {
            return Some(TaskChoice::Builtin(name));
        }
        if let Some(shipped) = Shipped::find(task_id) {
            return Some(TaskChoice::Shipped(shipped));
        }
        Path::new(task_id).is_file().then(|| TaskChoice::File(task_id.into()))
    }

    /// The built-in task, if this is one.
    pub fn builtin(&self) -> Option<TaskName> {
        match self {
            TaskChoice::Builtin(name) => Some(*name),
            _ => None,
        }
    }

    /// The task file, read (for a file task).
    fn file(&self) -> Result<Option<TaskFile>> {
        match self {
            TaskChoice::Builtin(_) => Ok(None),
            TaskChoice::Shipped(s) => s.file().map(Some),
            TaskChoice::File(path) => TaskFile::read(path).map(Some),
        }
    }

    /// Where the world's model comes from: `--model`, else the task's own.
    fn source(&self, model: Option<&Path>, file: Option<&TaskFile>) -> ModelSource {
        if let Some(path) = model {
            return ModelSource::File(path.to_path_buf());
        }
        match (self, file) {
            (TaskChoice::Builtin(name), _) => ModelSource::BuiltIn(*name),
            (TaskChoice::Shipped(s), _) => ModelSource::Shipped(*s),
            (TaskChoice::File(_), Some(file)) => ModelSource::File(file.model_path()),
            (TaskChoice::File(path), None) => ModelSource::File(path.clone()),
        }
    }

    /// Loads the model (`--model`, or the task's own) and builds the task over it.
    pub fn load(&self, model: Option<&Path>) -> Result<LoadedTask> {
        let file = self.file()?;
        let source = self.source(model, file.as_ref());
        let world = source.load()?;
        let task = self.build(file.as_ref(), &world)?;
        let file_text = file.as_ref().map(|f| f.text().to_string());
        Ok(LoadedTask { source, model: world, task, file_text })
    }

    /// Builds the task over `world`, a model already compiled (what an agent's `Init`
    /// sends), or over the task's own model where `None`; the model comes back with it.
    pub fn load_over(&self, world: Option<Model>) -> Result<(AnyTask, Model)> {
        let file = self.file()?;
        let world = match world {
            Some(world) => world,
            None => self.source(None, file.as_ref()).load()?,
        };
        Ok((self.build(file.as_ref(), &world)?, world))
    }

    /// The task over `world`, from its file where it is a file task.
    fn build(&self, file: Option<&TaskFile>, world: &Model) -> Result<AnyTask> {
        Ok(match (self, file) {
            (TaskChoice::Builtin(name), _) => AnyTask::Builtin(name.build(world)?),
            (_, Some(file)) => AnyTask::File(Arc::new(file.build(world)?)),
            (_, None) => unreachable!("a file task has its file"),
        })
    }

    /// The task's defaults (episode length and planner settings), reading its file and
    /// model for a file task.
    pub fn defaults(&self, model: Option<&Path>) -> Result<TaskDefaults> {
        match self {
            TaskChoice::Builtin(name) => Ok(name.defaults()),
            _ => self.load(model)?.task.defaults(),
        }
    }
}

/// A task's model, compiled, and the task built over it: what [`TaskChoice::load`] gives.
#[derive(Debug)]
pub struct LoadedTask {
    /// Where the model came from.
    pub source: ModelSource,
    /// The world's model.
    pub model: Model,
    /// The task, built over `model`.
    pub task: AnyTask,
    /// A file task's TOML, as read.
    pub file_text: Option<String>,
}

/// Where the world's model comes from: the task's own, built into the binary, unless
/// a model file is given (or the task file names one).
#[derive(Debug, Clone, PartialEq)]
pub enum ModelSource {
    /// The task's MJCF carried inside `mpc-core` ([`TaskName::mjcf`]).
    BuiltIn(TaskName),
    /// A shipped task file's MJCF, carried inside `mpc-core`.
    Shipped(Shipped),
    /// A file: the user's model, or what a task file names.
    File(PathBuf),
}

impl ModelSource {
    /// Compiles it.
    pub fn load(&self) -> Result<Model> {
        match self {
            ModelSource::BuiltIn(task) => task.model(),
            ModelSource::Shipped(s) => s.model(),
            ModelSource::File(path) => Model::from_xml(path),
        }
    }

    /// The model's MJCF text where it is built in (none for a file).
    pub fn mjcf(&self) -> Option<&'static str> {
        match self {
            ModelSource::BuiltIn(task) => Some(task.mjcf()),
            ModelSource::Shipped(s) => Some(s.mjcf),
            ModelSource::File(_) => None,
        }
    }
}

impl fmt::Display for ModelSource {
    /// `built-in cartpole.xml`, or the file's path: what the summary and the JSON name.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelSource::BuiltIn(task) => write!(f, "built-in {}", task.asset()),
            ModelSource::Shipped(s) => write!(f, "built-in {}", s.asset),
            ModelSource::File(path) => write!(f, "{}", path.display()),
        }
    }
}
