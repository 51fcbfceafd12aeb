//! The yardstick of `mpc-py/benches/plan_calls.py`: CALLS plan calls of one controller
//! through the Rust API, from the cartpole's start each time, at N samples and H steps
//! (iters 2, the chapter's). Prints the mean time per call and a checksum of the actions,
//! which the Python side must match bit for bit.
//!
//! `cargo run --release -p mpc-core --example plan_calls -- CALLS N H THREADS`

use std::time::Instant;

use mpc_core::{Controller, Data, PlannerConfig, Sim, Task, TaskName};

fn main() -> mpc_core::Result<()> {
    let args: Vec<usize> = std::env::args().skip(1).map(|a| a.parse().expect("whole numbers")).collect();
    let [calls, samples, horizon, threads] = args[..] else {
        panic!("usage: plan_calls CALLS N H THREADS");
    };
    let model = TaskName::Cartpole.model()?;
    let task = TaskName::Cartpole.build(&model)?;
    let mut world = Data::new(&model)?;
    task.reset(&mut world)?;
    let start = world.snapshot();
    let mut sim = Sim::new(&model, threads)?;
    let config = PlannerConfig { samples, horizon, ..PlannerConfig::default() };
    let noise = config.noise.seeded(0, config.beta);
    let mut controller = Controller::new(&mut sim, &task, config, noise)?;
    let (t0, mut checksum) = (Instant::now(), 0.0);
    for _ in 0..calls {
        checksum += controller.act(&start, &mut ())?[0];
    }
    let us = t0.elapsed().as_secs_f64() * 1e6 / calls as f64;
    println!("rust: {us:.2} us per plan call (N {samples}, H {horizon}, {threads} threads), checksum {checksum:?}");
    Ok(())
}
