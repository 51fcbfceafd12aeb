//! The floors an episode is measured against: what MuJoCo alone takes for the same
//! physics, in its own C loop, along the episode's own path, and for `mj_forward`.

use std::time::Instant;

use mpc_core::{step_task, Data, Episode, Model, State, Task};

/// The median of `xs` (reordered).
pub fn median(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// The `p` quantile of `sorted`, nearest rank.
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((p * (sorted.len() - 1) as f64).round() as usize).min(sorted.len() - 1)]
}

/// The median of three runs of `measure` (each a floor, us), the first error if any.
pub fn median_of_three(mut measure: impl FnMut() -> mpc_core::Result<f64>) -> mpc_core::Result<f64> {
    let mut runs = [measure()?, measure()?, measure()?];
    Ok(median(&mut runs))
}

/// How many calls of `call` fill about `target_s` seconds, between `min` and `max`:
/// a heavy model is timed over fewer steps than the cartpole, which keeps its `max`.
pub fn calls_for(
    target_s: f64,
    min: usize,
    max: usize,
    mut call: impl FnMut() -> mpc_core::Result<()>,
) -> mpc_core::Result<usize> {
    let t0 = Instant::now();
    for _ in 0..10 {
        call()?;
    }
    let per_call = t0.elapsed().as_secs_f64() / 10.0;
    Ok(((target_s / per_call.max(1e-12)) as usize).clamp(min, max))
}

/// The most `mj_step`s a floor is timed over.
pub const FLOOR_STEPS: usize = 200_000;
/// About how long a floor runs at most, seconds.
const FLOOR_SECONDS: f64 = 3.0;

/// `mj_step`s to time a floor of `model` over: [`FLOOR_STEPS`], or fewer for a model
/// whose step takes long enough that those would run past a few seconds.
pub fn floor_steps(model: &Model) -> mpc_core::Result<usize> {
    let mut data = Data::new(model)?;
    calls_for(FLOOR_SECONDS, 5_000, FLOOR_STEPS, || data.step(10))
}

/// The floor: `n` `mj_step`s on one data in MuJoCo's own C loop, us per step.
pub fn floor_us(model: &Model, task: &impl Task, n: usize) -> mpc_core::Result<f64> {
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
pub fn episode_floor_us(model: &Model, task: &impl Task, episode: &Episode, n: usize) -> mpc_core::Result<f64> {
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
pub fn forward_floor_us(model: &Model, state: &State, n: usize) -> mpc_core::Result<f64> {
    let mut data = Data::new(model)?;
    data.restore(state)?;
    (0..1000.min(n)).try_for_each(|_| data.forward())?; // warm up
    let t0 = Instant::now();
    (0..n).try_for_each(|_| data.forward())?;
    Ok(1e6 * t0.elapsed().as_secs_f64() / n as f64)
}
