//! `mpc bench`: what one episode costs, against the physics floor and the Python
//! reference, and whether a plan call fits the 20 ms control period. A benchmark, not a
//! test: it reports numbers and judges nothing.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use clap::Args as ClapArgs;
use mpc_core::{
    plan, rollout_cost, run_mpc, step_task, Data, Episode, Method, Model, PlannerConfig, Preset, Sim, Task, TaskName,
    WarmStart,
};
use ndarray::Array2;

use crate::output::PendingFile;
use crate::play::Setup;
use crate::task_choice::{ModelSource, TaskChoice};

/// Measure the floor, a rollout, a plan call and whole episodes; write the wall-clock table.
#[derive(Debug, ClapArgs)]
pub struct BenchArgs {
    /// The task to time at its own defaults; the Python reference and the icem episode are the cartpole's only.
    #[arg(long, default_value = "cartpole")]
    pub task: String,
    /// MJCF model file [default: the task's own, built into the binary (`mpc tasks` lists them)].
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Episodes timed per (method, threads); the median is reported.
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(1..))]
    pub repeats: u32,
    /// Thread counts to time the episode with.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    pub threads: Vec<usize>,
    /// Plan calls timed for the latency percentiles.
    #[arg(long, default_value_t = 400, value_parser = clap::value_parser!(u32).range(1..))]
    pub plan_calls: u32,
    /// A Python with `mujoco` and `numpy` (see the README) to time the chapter's reference alongside.
    #[arg(long, value_name = "PYTHON")]
    pub python: Option<PathBuf>,
    /// The reference's `mpc.py`.
    #[arg(long, default_value = "../shared/reference/python-peer/mpc.py")]
    pub python_peer: PathBuf,
    /// Machine tier named in the CSV's rows.
    #[arg(long, default_value = "cpu-2core")]
    pub tier: String,
    /// Where to write the wall-clock table [default: outputs/bench/TASK.csv, beside the other outputs].
    #[arg(long)]
    pub csv: Option<PathBuf>,
}

/// Where the wall-clock tables go unless `--csv` says otherwise, as the recording goes
/// under `outputs/` too: one file per task.
pub const DEFAULT_CSV_DIR: &str = "outputs/bench";

/// `outputs/bench/TASK.csv`.
fn default_csv(task: &str) -> PathBuf {
    Path::new(DEFAULT_CSV_DIR).join(format!("{task}.csv"))
}

fn median(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((p * (sorted.len() - 1) as f64).round() as usize).min(sorted.len() - 1)]
}

/// The floor: `n` `mj_step`s on one data in MuJoCo's own C loop, us per step.
fn floor_us(model: &Model, task: &impl Task, n: usize) -> mpc_core::Result<f64> {
    let mut data = Data::new(model)?;
    task.reset(&mut data)?;
    data.ctrl_mut().fill(0.3);
    data.step(1000)?; // warm up
    task.reset(&mut data)?;
    data.ctrl_mut().fill(0.3);
    let t0 = Instant::now();
    data.step(n)?;
    Ok(1e6 * t0.elapsed().as_secs_f64() / n as f64)
}

/// The floor along the episode's own path: `episode`'s realised actions replayed open
/// loop from the start (the same world, so the same states, contacts included), at
/// least `n` `mj_step`s, us per step. For a task with contacts this is the fair floor:
/// the constant-control loop of [`floor_us`] may touch a wall on every step, or never.
fn episode_floor_us(model: &Model, task: &impl Task, episode: &Episode, n: usize) -> mpc_core::Result<f64> {
    let mut data = Data::new(model)?;
    task.reset(&mut data)?;
    let start = data.snapshot();
    let per_replay = (episode.steps.len() * task.frame_skip()).max(1);
    // Each replay restores the start as a rollout does (a reset would clear all of
    // mjData's memory, which no rollout pays for).
    let replay = |data: &mut Data<&Model>| -> mpc_core::Result<()> {
        data.restore(&start)?;
        episode.steps.iter().try_for_each(|r| step_task(data, task, &r.action))
    };
    replay(&mut data)?; // warm up
    let replays = n.div_ceil(per_replay);
    let t0 = Instant::now();
    for _ in 0..replays {
        replay(&mut data)?;
    }
    Ok(1e6 * t0.elapsed().as_secs_f64() / (replays * per_replay) as f64)
}

/// The floor of `mj_forward`, which every restore (a rollout's start, each of the
/// gradient step's cost evaluations) runs: `n` calls on one data at `state`, us per call.
fn forward_floor_us(model: &Model, state: &mpc_core::State, n: usize) -> mpc_core::Result<f64> {
    let mut data = Data::new(model)?;
    data.restore(state)?;
    (0..1000).try_for_each(|_| data.forward())?; // warm up
    let t0 = Instant::now();
    (0..n).try_for_each(|_| data.forward())?;
    Ok(1e6 * t0.elapsed().as_secs_f64() / n as f64)
}

/// A start in the middle of a swing, where plans are not trivial.
fn mid_swing(model: &Model, task: &impl Task) -> mpc_core::Result<mpc_core::State> {
    let mut data = Data::new(model)?;
    task.reset(&mut data)?;
    for t in 0..40 {
        step_task(&mut data, task, &vec![if t % 16 < 8 { 1.0 } else { -1.0 }; model.nu()])?;
    }
    Ok(data.snapshot())
}

/// A file the Python reference can read the world's model from: the user's, or the
/// built-in text written out to a temporary file (removed when it drops).
fn model_file(source: &ModelSource) -> Result<ModelFile, String> {
    let mjcf = match source {
        ModelSource::File(path) => return Ok(ModelFile::Given(path.clone())),
        ModelSource::BuiltIn(task) => task.mjcf(),
        ModelSource::Shipped(shipped) => shipped.mjcf,
    };
    let write = || -> std::io::Result<tempfile::TempPath> {
        let mut file = tempfile::Builder::new().suffix(".xml").tempfile()?;
        std::io::Write::write_all(&mut file, mjcf.as_bytes())?;
        Ok(file.into_temp_path())
    };
    write().map(ModelFile::Written).map_err(|e| format!("cannot write the model for the Python reference: {e}"))
}

/// The model file handed to the Python reference.
enum ModelFile {
    Given(PathBuf),
    Written(tempfile::TempPath),
}

impl AsRef<Path> for ModelFile {
    fn as_ref(&self) -> &Path {
        match self {
            ModelFile::Given(path) => path,
            ModelFile::Written(path) => path,
        }
    }
}

fn python_episode_s(args: &BenchArgs, python: &Path, model: &Path, method: Method) -> Result<f64, String> {
    let out = Command::new(python)
        .arg(&args.python_peer)
        .args(["--model", &model.display().to_string(), "--method", method.name(), "--seed", "0"])
        .args(["--json", "--floor-steps", "0"])
        .output()
        .map_err(|e| format!("cannot run {}: {e}", python.display()))?;
    if !out.status.success() {
        return Err(format!("the Python reference failed: {}", String::from_utf8_lossy(&out.stderr)));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text.lines().last().unwrap_or_default();
    let json: serde_json::Value = serde_json::from_str(line).map_err(|e| format!("reference JSON: {e}"))?;
    json["wall_s"].as_f64().ok_or_else(|| "the reference printed no wall_s".into())
}

pub fn run(args: &BenchArgs) -> Result<(), String> {
    let choice = TaskChoice::of(&args.task, None)?;
    let chapter = choice.builtin() == Some(TaskName::Cartpole);
    let implementation = if chapter { "rust".to_string() } else { format!("rust:{}", args.task) };
    let csv_path = args.csv.clone().unwrap_or_else(|| default_csv(&args.task));
    let csv = PendingFile::reserve(&csv_path)?;
    let Setup { source, model, task, .. } = Setup::load_task(args.model.as_deref(), &choice)?;
    let err = |e: mpc_core::Error| e.to_string();
    let defaults = choice.defaults(args.model.as_deref())?;
    let (config, steps) = (defaults.config, defaults.steps);
    let (h, nu) = (config.horizon, model.nu());

    // The loaded release is the built one: the first model load checked it.
    outln!("MuJoCo {}", mpc_core::engine::loaded_version());
    let floor = (0..3).map(|_| floor_us(&model, &task, 200_000)).collect::<Result<Vec<_>, _>>().map_err(err)?;
    let floor = median(&mut floor.clone());
    outln!("floor: mj_step in a C loop                {floor:8.3} us per step");
    let path = {
        let (mut env, mut sim) = (Data::new(&model).map_err(err)?, Sim::new(&model, 1).map_err(err)?);
        run_mpc(&mut env, &mut sim, &task, &config, steps, 0, &mut ()).map_err(err)?
    };
    let path_floors = (0..3).map(|_| episode_floor_us(&model, &task, &path, 200_000));
    let path_floor = median(&mut path_floors.collect::<Result<Vec<_>, _>>().map_err(err)?);
    outln!("floor along the episode's own path        {path_floor:8.3} us per step  (its actions replayed)");

    let start = mid_swing(&model, &task).map_err(err)?;
    let forward_floors = (0..3).map(|_| forward_floor_us(&model, &start, 200_000));
    let forward_floor = median(&mut forward_floors.collect::<Result<Vec<_>, _>>().map_err(err)?);
    outln!("floor: mj_forward at a mid-swing state    {forward_floor:8.3} us per call");
    let seq = Array2::from_shape_fn((h, nu), |(t, _)| (0.4 * t as f64).sin());
    let mut data = Data::new(&model).map_err(err)?;
    let reps = 2000;
    let t0 = Instant::now();
    for _ in 0..reps {
        rollout_cost(&mut data, &task, &start, seq.view()).map_err(err)?;
    }
    let rollout_s = t0.elapsed().as_secs_f64() / reps as f64;
    let rollout_steps = (h * task.frame_skip()) as f64;
    outln!(
        "one rollout (H {h} = {rollout_steps} mj_steps)       {:8.1} us  = {:.3} us per mj_step, {:.2}x floor",
        1e6 * rollout_s,
        1e6 * rollout_s / rollout_steps,
        1e6 * rollout_s / rollout_steps / floor
    );

    for &threads in &args.threads {
        let mut sim = Sim::new(&model, threads).map_err(err)?;
        let mut noise = mpc_core::SeededNoise::new(0);
        let warm = WarmStart::zeros(h, nu);
        let mut lat = Vec::with_capacity(args.plan_calls as usize);
        for _ in 0..args.plan_calls {
            let t0 = Instant::now();
            plan(&mut sim, &task, &start, &warm, &config, &mut noise, &mut ()).map_err(err)?;
            lat.push(1e3 * t0.elapsed().as_secs_f64());
        }
        lat.sort_by(f64::total_cmp);
        outln!(
            "plan() call, {threads} thread(s), {} rollouts: p50 {:.2} ms  p99 {:.2} ms  (control period {:.0} ms)",
            config.samples * config.iters,
            percentile(&lat, 0.5),
            percentile(&lat, 0.99),
            1e3 * model.timestep() * task.frame_skip() as f64
        );
    }

    let mut rows = String::from("tier,implementation,method,threads,episode_s,mj_steps,us_per_mj_step\n");
    let mut python_s = Vec::new();
    for method in [Method::Cem, Method::Mppi] {
        let config = PlannerConfig { method, ..config.clone() };
        let mut one_thread_s = None;
        let mut last_s = f64::NAN;
        for &threads in &args.threads {
            let mut times = Vec::new();
            let (mut mj_steps, mut forwards) = (0, 0);
            for _ in 0..args.repeats {
                let mut env = Data::new(&model).map_err(err)?;
                let mut sim = Sim::new(&model, threads).map_err(err)?;
                let t0 = Instant::now();
                let ep = run_mpc(&mut env, &mut sim, &task, &config, steps, 0, &mut ()).map_err(err)?;
                times.push(t0.elapsed().as_secs_f64());
                mj_steps = ep.sim_mj_steps + ep.env_mj_steps;
                forwards = sim.mj_forwards();
            }
            let s = median(&mut times);
            let us = 1e6 * s / mj_steps as f64;
            let speedup = one_thread_s.map(|one: f64| format!("  {:.2}x one thread", one / s)).unwrap_or_default();
            one_thread_s.get_or_insert(s);
            last_s = s;
            outln!(
                "episode {method:4} {threads} thread(s): {s:.3} s  {mj_steps} mj_steps  {us:.3} us per mj_step  {:.2}x (mj_steps x floor), {:.2}x along the path, {:.2}x with its {forwards} mj_forwards{speedup}",
                s / (mj_steps as f64 * floor * 1e-6),
                s / (mj_steps as f64 * path_floor * 1e-6),
                s / ((mj_steps as f64 * path_floor + forwards as f64 * forward_floor) * 1e-6)
            );
            rows += &format!("{},{implementation},{method},{threads},{s:.6},{mj_steps},{us:.4}\n", args.tier);
        }
        if let Some(python) = args.python.as_ref().filter(|_| chapter) {
            let model_file = model_file(&source)?;
            let mut times = (0..args.repeats.min(3))
                .map(|_| python_episode_s(args, python, model_file.as_ref(), method))
                .collect::<Result<Vec<_>, _>>()?;
            let s = median(&mut times);
            let mj_steps = 120 * 2 * 64 * 25 * 2 + 240;
            let one = one_thread_s.unwrap_or(f64::NAN);
            let last = args.threads.last().copied().unwrap_or(1);
            outln!(
                "episode {method:4} python reference: {s:.3} s  -> Rust is {:.1}x faster on one thread, {:.1}x on {last}",
                s / one,
                s / last_s
            );
            rows += &format!("{},python,{method},1,{s:.6},{mj_steps},{:.4}\n", args.tier, 1e6 * s / mj_steps as f64);
            python_s.push((method, s));
        }
    }

    if !chapter {
        csv.commit_bytes(rows.as_bytes())?;
        outln!("wrote {}", csv_path.display());
        return Ok(());
    }
    // Fewer rollouts: the icem preset's episode on one thread, beside the reference's
    // default episodes timed above in this same run.
    let icem = Preset::Icem.config(Method::Cem);
    let mut times = Vec::new();
    let (mut mj_steps, mut model_steps) = (0, 0);
    for _ in 0..4 * args.repeats {
        let mut env = Data::new(&model).map_err(err)?;
        let mut sim = Sim::new(&model, 1).map_err(err)?;
        let t0 = Instant::now();
        let ep = run_mpc(&mut env, &mut sim, &task, &icem, 120, 0, &mut ()).map_err(err)?;
        times.push(t0.elapsed().as_secs_f64());
        (mj_steps, model_steps) = (ep.sim_mj_steps + ep.env_mj_steps, ep.sim_mj_steps);
    }
    let s = median(&mut times);
    let default_model_steps = 120 * 2 * 64 * 25 * 2;
    outln!(
        "episode icem preset (N {}, iters {}) 1 thread: {:.1} ms  {mj_steps} mj_steps (model {model_steps} = {:.1}% of the default's)  {:.2}x (mj_steps x floor)",
        icem.samples,
        icem.iters,
        1e3 * s,
        100.0 * model_steps as f64 / default_model_steps as f64,
        s / (mj_steps as f64 * floor * 1e-6)
    );
    for (method, python) in python_s {
        outln!("  -> {:.0}x faster than the Python reference's default {method} episode ({python:.3} s)", python / s);
    }
    rows += &format!("{},rust,icem,1,{s:.6},{mj_steps},{:.4}\n", args.tier, 1e6 * s / mj_steps as f64);
    csv.commit_bytes(rows.as_bytes())?;
    outln!("wrote {}", csv_path.display());
    Ok(())
}
