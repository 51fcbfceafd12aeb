//! `mpc bench`: what one episode costs, against the physics floor and the Python
//! reference, and whether a plan call fits the control period. A benchmark, not a
//! test: it reports numbers and judges nothing. Any task can be timed, a task file, the
//! planner's own physics and its settings (`--horizon`, `--samples`, ...) included; the
//! Python reference and the icem episode are the chapter's cartpole's only, at its own
//! settings.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args as ClapArgs;
use mpc_core::{
    plan, rollout_cost, run_mpc, step_task, Data, Episode, Method, Model, PlanPhysics, PlannerConfig, PlannerSettings,
    Preset, Sim, State, Task, TaskName, WarmStart,
};
use ndarray::Array2;

mod engine_share;
mod floors;
mod python_reference;
use engine_share::EngineShare;
use floors::{
    calls_for, episode_floor_us, floor_steps, floor_us, forward_floor_us, median, median_of_three, percentile,
};
use python_reference::{model_file, python_episode_s};

use crate::output::PendingFile;
use crate::play::Setup;
use mpc_core::run::{PlanPhysicsJson, TaskChoice};

/// Measure the floor, a rollout, a plan call and whole episodes; write the wall-clock table.
#[derive(Debug, ClapArgs)]
pub struct BenchArgs {
    /// The task to time at its own defaults (changed by any planner flag given); the Python reference and the icem episode are the cartpole's only, at its own settings.
    #[arg(long, default_value = "cartpole")]
    pub task: String,
    /// A task file (TOML) to time instead of a named task (docs/task-files.md).
    #[arg(long, value_name = "FILE.toml", conflicts_with = "task")]
    pub task_file: Option<PathBuf>,
    /// MJCF model file [default: the task's own, built into the binary (`mpc tasks` lists them)].
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Control steps of each timed episode [default: the task's episode length].
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    pub steps: Option<u64>,
    /// The methods whose episodes are timed, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "cem,mppi")]
    pub methods: Vec<Method>,
    /// The planner's own physics, as an episode takes it (the task file's `plan-*` keys apply too).
    #[command(flatten)]
    pub physics: PlanPhysics,
    /// The planner's settings, as an episode takes them: the task's own, changed by each one given.
    #[command(flatten)]
    pub planner: PlannerSettings,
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

/// A start in the middle of a swing, where plans are not trivial.
fn mid_swing(model: &Model, task: &impl Task) -> mpc_core::Result<mpc_core::State> {
    let mut data = Data::new(model)?;
    task.reset(&mut data)?;
    for t in 0..40 {
        step_task(&mut data, task, &vec![if t % 16 < 8 { 1.0 } else { -1.0 }; model.nu()])?;
    }
    Ok(data.snapshot())
}

/// Where a task file's plan calls start: half-way along the episode's own path, its
/// actions replayed from the start.
fn mid_path(model: &Model, task: &impl Task, episode: &Episode) -> mpc_core::Result<State> {
    let mut data = Data::new(model)?;
    task.reset(&mut data)?;
    let half = &episode.steps[..episode.steps.len() / 2];
    half.iter().try_for_each(|r| step_task(&mut data, task, &r.action))?;
    Ok(data.snapshot())
}

pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    let choice = TaskChoice::of(&args.task, args.task_file.as_deref())?;
    // the chapter's own comparisons (the Python reference, icem) are at its own settings
    let asked = args.planner != PlannerSettings::default();
    if asked && args.python.is_some() {
        return Err(anyhow::anyhow!(
            "--python times the chapter's reference at the chapter's own settings: it takes no planner flag"
        ));
    }
    if args.planner.compensate_latency == Some(true) {
        return Err(anyhow::anyhow!(
            "--compensate-latency changes nothing in a bench: its plans and episodes are lock step"
        ));
    }
    let chapter = choice.builtin() == Some(TaskName::Cartpole) && !asked;
    let err = anyhow::Error::from;
    let setup = Setup::load_task(args.model.as_deref(), &choice)?;
    let defaults = setup.task.defaults().map_err(err)?;
    let setup = setup.with_plan_physics(args.physics.or(defaults.physics))?;
    let name = setup.task.label();
    let implementation = if chapter { "rust".to_string() } else { format!("rust:{name}") };
    let csv_path = args.csv.clone().unwrap_or_else(|| default_csv(&name));
    let csv = PendingFile::reserve(&csv_path)?;
    let (model, task) = (&setup.model, &setup.task);
    let config = defaults.planner(None, &args.planner);
    config.validate()?;
    let steps = args.steps.map_or(defaults.steps, |s| s as usize);
    let (h, nu) = (config.horizon, model.nu());
    let plan_model = setup.planner_model();
    let period_ms = 1e3 * model.timestep() * task.frame_skip() as f64;

    // The loaded release is the built one: the first model load checked it.
    outln!("MuJoCo {}", mpc_core::engine::loaded_version());
    let floor_n = floor_steps(model).map_err(err)?;
    let floor = median_of_three(|| floor_us(model, task, floor_n)).map_err(err)?;
    outln!("floor: mj_step in a C loop                {floor:8.3} us per step");
    // The planner's own model steps at its own cost; without planning physics of its own it is the world's.
    let plan_floor = if setup.physics.is_none() {
        floor
    } else {
        let n = floor_steps(plan_model).map_err(err)?;
        let plan_floor = median_of_three(|| floor_us(plan_model, task, n)).map_err(err)?;
        let physics = PlanPhysicsJson::new(&setup.physics).map(|p| p.line()).unwrap_or_default();
        outln!("{} ({} physics steps a control step)", physics.trim_start(), setup.plan_frame_skip()?);
        outln!("floor: mj_step of the planner's model     {plan_floor:8.3} us per step");
        plan_floor
    };
    let path = {
        let (mut env, mut sim) = (Data::new(model).map_err(err)?, setup.planner_sim(1)?);
        run_mpc(&mut env, &mut sim, task, &config, steps, 0, &mut ()).map_err(err)?
    };
    let path_floor = median_of_three(|| episode_floor_us(model, task, &path, floor_n)).map_err(err)?;
    outln!("floor along the episode's own path        {path_floor:8.3} us per step  (its actions replayed)");
    // The planner's rollouts along the path: the world's own model's path floor, or a
    // model of its own (which has no path of its own) at its C loop's floor.
    let plan_path_floor = if setup.physics.is_none() { path_floor } else { plan_floor };

    let (start, at) = match choice.builtin() {
        Some(_) => (mid_swing(model, task).map_err(err)?, "a mid-swing state"),
        None => (mid_path(model, task, &path).map_err(err)?, "the path's midpoint"),
    };
    let forward_floor = median_of_three(|| forward_floor_us(plan_model, &start, floor_n)).map_err(err)?;
    outln!("floor: mj_forward at {at:20} {forward_floor:8.3} us per call");
    let seq = Array2::from_shape_fn((h, nu), |(t, _)| (0.4 * t as f64).sin());
    let one = setup.planner_sim(1)?;
    let planning = one.planning_task(task);
    let mut data = Data::new(plan_model).map_err(err)?;
    let reps =
        calls_for(2.0, 50, 2000, || rollout_cost(&mut data, &planning, &start, seq.view()).map(drop)).map_err(err)?;
    let t0 = Instant::now();
    for _ in 0..reps {
        rollout_cost(&mut data, &planning, &start, seq.view()).map_err(err)?;
    }
    let rollout_s = t0.elapsed().as_secs_f64() / reps as f64;
    let rollout_steps = (h * planning.frame_skip()) as f64;
    outln!(
        "one rollout (H {h} = {rollout_steps} mj_steps)       {:8.1} us  = {:.3} us per mj_step, {:.2}x floor",
        1e6 * rollout_s,
        1e6 * rollout_s / rollout_steps,
        1e6 * rollout_s / rollout_steps / plan_floor
    );

    let mut one_thread_p50 = None;
    for &threads in &args.threads {
        let mut sim = setup.planner_sim(threads)?;
        let mut noise = mpc_core::SeededNoise::new(0);
        let warm = WarmStart::zeros(h, nu);
        let mut lat = Vec::with_capacity(args.plan_calls as usize);
        for _ in 0..args.plan_calls {
            let t0 = Instant::now();
            plan(&mut sim, task, &start, &warm, &config, &mut noise, &mut ()).map_err(err)?;
            lat.push(1e3 * t0.elapsed().as_secs_f64());
        }
        lat.sort_by(f64::total_cmp);
        let p50 = percentile(&lat, 0.5);
        outln!(
            "plan() call, {threads} thread(s), {} rollouts: p50 {p50:.2} ms  p99 {:.2} ms  (control period {period_ms:.0} ms)",
            config.samples * config.iters,
            percentile(&lat, 0.99),
        );
        if threads == 1 {
            one_thread_p50 = Some(p50);
        }
    }
    if let Some(p50) = one_thread_p50.filter(|&p50| p50 > period_ms) {
        outln!(
            "real time at these settings needs about {:.1} threads: one thread's plan call over the period, as if threads scaled perfectly",
            p50 / period_ms
        );
    }

    let mut rows = String::from("tier,implementation,method,threads,episode_s,mj_steps,us_per_mj_step\n");
    let mut python_s = Vec::new();
    for method in args.methods.iter().copied() {
        let config = PlannerConfig { method, ..config.clone() };
        let mut one_thread_s = None;
        let mut last_s = f64::NAN;
        for &threads in &args.threads {
            let mut times = Vec::new();
            let (mut mj_steps, mut sim_steps, mut forwards) = (0, 0, 0);
            let mut inside = Vec::new();
            for _ in 0..args.repeats {
                let mut env = Data::new(model).map_err(err)?;
                let mut sim = setup.planner_sim(threads)?;
                if !chapter {
                    env.time_engine();
                    sim.time_engine();
                }
                let t0 = Instant::now();
                let ep = run_mpc(&mut env, &mut sim, task, &config, steps, 0, &mut ()).map_err(err)?;
                let s = t0.elapsed().as_secs_f64();
                times.push(s);
                (mj_steps, sim_steps) = (ep.sim_mj_steps + ep.env_mj_steps, ep.sim_mj_steps);
                forwards = sim.mj_forwards();
                if let (Some(world), Some(planner)) = (env.engine_time(), sim.engine_time()) {
                    inside.push(EngineShare::of(s, world, planner, threads));
                }
            }
            let s = median(&mut times);
            let us = 1e6 * s / mj_steps as f64;
            let speedup = one_thread_s.map(|one: f64| format!("  {:.2}x one thread", one / s)).unwrap_or_default();
            one_thread_s.get_or_insert(s);
            last_s = s;
            // Each physics step at its own model's floor: the planner's and the world's.
            let floor_s = 1e-6 * (sim_steps as f64 * plan_floor + (mj_steps - sim_steps) as f64 * floor);
            let path_s = 1e-6 * (sim_steps as f64 * plan_path_floor + (mj_steps - sim_steps) as f64 * path_floor);
            outln!(
                "episode {method:4} {threads} thread(s): {s:.3} s  {mj_steps} mj_steps  {us:.3} us per mj_step  {:.2}x (mj_steps x floor), {:.2}x along the path, {:.2}x with its {forwards} mj_forwards{speedup}",
                s / floor_s,
                s / path_s,
                s / (path_s + forwards as f64 * forward_floor * 1e-6)
            );
            rows += &format!("{},{implementation},{method},{threads},{s:.6},{mj_steps},{us:.4}\n", args.tier);
            if let Some(share) = EngineShare::median(inside) {
                outln!(
                    "  measured inside the same episodes: {:.2}x the time in its mj_steps, {:.2}x with its mj_forwards (each thread's share)",
                    share.over_steps,
                    share.over_engine
                );
            }
        }
        if let Some(python) = args.python.as_ref().filter(|_| chapter) {
            let model_file = model_file(&setup.source)?;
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
        let mut env = Data::new(model).map_err(err)?;
        let mut sim = Sim::new(model, 1).map_err(err)?;
        let t0 = Instant::now();
        let ep = run_mpc(&mut env, &mut sim, task, &icem, 120, 0, &mut ()).map_err(err)?;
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
