//! `mpc tasks`: the tasks `--task` takes, one line each with its defaults and what
//! success means.

use clap::Args as ClapArgs;

// No flags: `mpc tasks` lists them all.
#[derive(Debug, ClapArgs)]
pub struct TasksArgs {}

/// `mpc tasks`: each task's name, its defaults and what success means.
pub fn run(_: &TasksArgs) -> Result<(), String> {
    let width = mpc_core::TaskName::ALL.iter().map(|t| t.name().len()).max().unwrap_or(0);
    for task in mpc_core::TaskName::ALL {
        let d = task.defaults();
        let knots = if d.config.knots > 0 { format!(" knots {}", d.config.knots) } else { String::new() };
        let gradient =
            if d.config.gradient_iters > 0 { format!(" iLQR {}", d.config.gradient_iters) } else { String::new() };
        let (steps, h) = (d.steps, d.config.horizon);
        outln!("{:width$}  steps {steps:3}  H {h:3}{knots:9}{gradient:7}  {}", task.name(), task.summary());
    }
    Ok(())
}
