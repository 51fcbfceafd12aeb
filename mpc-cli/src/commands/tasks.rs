//! `mpc tasks`: the tasks `--task` takes, one line each with its defaults and what
//! success means.

use clap::Args as ClapArgs;

// No flags: `mpc tasks` lists them all.
#[derive(Debug, ClapArgs)]
pub struct TasksArgs {}

/// `mpc tasks`: each task's name, its defaults and what success means.
pub fn run(_: &TasksArgs) -> anyhow::Result<()> {
    let width = mpc_core::TaskName::ALL.iter().map(|t| t.name().len()).max().unwrap_or(0);
    for task in mpc_core::TaskName::ALL {
        outln!("{}", line(task.name(), &task.defaults(), task.summary(), width));
    }
    // The task files shipped inside the binary, after a blank line (so the built-in
    // tasks' lines read as they always have).
    outln!("");
    outln!("task files shipped inside the binary (mpc-core/tasks/; --task-file takes your own):");
    let width = mpc_core::SHIPPED.iter().map(|s| s.name.len()).max().unwrap_or(0).max(width);
    for shipped in mpc_core::SHIPPED {
        let err = anyhow::Error::from;
        let model = shipped.model().map_err(err)?;
        let task = shipped.file().and_then(|f| f.build(&model)).map_err(err)?;
        outln!("{}", line(shipped.name, &task.defaults().map_err(err)?, &task.description, width));
    }
    Ok(())
}

/// One task's line: its name, episode length, horizon, knots, gradient steps and method
/// (where it is not the chapter's CEM), and summary.
fn line(name: &str, d: &mpc_core::TaskDefaults, summary: &str, width: usize) -> String {
    let knots = if d.config.knots > 0 { format!(" knots {}", d.config.knots) } else { String::new() };
    let mut tail =
        if d.config.gradient_iters > 0 { format!(" iLQR {}", d.config.gradient_iters) } else { String::new() };
    if d.config.method != mpc_core::Method::Cem {
        tail += &format!(" {}", d.config.method);
    }
    let (steps, h) = (d.steps, d.config.horizon);
    format!("{name:width$}  steps {steps:3}  H {h:3}{knots:9}{tail:10}  {summary}")
}
