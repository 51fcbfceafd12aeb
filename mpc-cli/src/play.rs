//! One episode as every command plays it: load the model once, then the MPC episode
//! and the no-plan baseline from the same start.

use std::path::{Path, PathBuf};
use std::time::Instant;

use mpc_core::{run_mpc, run_random, Cartpole, Data, Episode, Method, Model, Observer, PlannerConfig, Sim};

use crate::args::RunArgs;

/// The cartpole shipped in `assets/`, looked for from the current directory upward,
/// then in the checkout this binary was built from.
pub fn default_model() -> PathBuf {
    const ASSET: &str = "assets/cartpole.xml";
    if let Ok(cwd) = std::env::current_dir() {
        if let Some(found) = cwd.ancestors().map(|dir| dir.join(ASSET)).find(|p| p.is_file()) {
            return found;
        }
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(ASSET)
}

/// The loaded model and task, shared by every episode of a command.
#[derive(Debug)]
pub struct Setup {
    pub model_path: PathBuf,
    pub model: Model,
    pub task: Cartpole,
}

impl Setup {
    pub fn load(model: Option<&Path>) -> Result<Setup, String> {
        let model_path = model.map_or_else(default_model, Path::to_path_buf);
        let model = Model::from_xml(&model_path).map_err(|e| e.to_string())?;
        let task = Cartpole::new(&model).map_err(|e| e.to_string())?;
        Ok(Setup { model_path, model, task })
    }
}

/// A played episode and its baseline.
#[derive(Debug)]
pub struct Played {
    pub config: PlannerConfig,
    pub mpc: Episode,
    pub random: Episode,
    /// Wall-clock seconds of the MPC episode alone.
    pub wall_s: f64,
}

/// Checks the flags for `method` before any work; `Err` names the bad setting.
pub fn validated_config(run: &RunArgs, method: Method) -> Result<PlannerConfig, String> {
    let config = run.planner_config(method);
    config.validate().map_err(|e| e.to_string())?;
    if run.steps == 0 {
        return Err("invalid configuration: steps must be at least 1".into());
    }
    Ok(config)
}

/// Plays the MPC episode and the random baseline for `seed`.
pub fn play(
    setup: &Setup,
    run: &RunArgs,
    method: Method,
    seed: u64,
    observer: &mut dyn Observer,
) -> Result<Played, String> {
    let config = validated_config(run, method)?;
    let err = |e: mpc_core::Error| e.to_string();
    // Two separate handles: `env` is the real world, `sim` the model the planner rolls through.
    let mut env = Data::new(&setup.model).map_err(err)?;
    let mut sim = Sim::new(&setup.model, run.threads()).map_err(err)?;
    let t0 = Instant::now();
    let mpc = run_mpc(&mut env, &mut sim, &setup.task, &config, run.steps, seed, observer).map_err(err)?;
    let wall_s = t0.elapsed().as_secs_f64();
    let random = run_random(&mut env, &setup.task, run.steps, seed).map_err(err)?;
    Ok(Played { config, mpc, random, wall_s })
}
