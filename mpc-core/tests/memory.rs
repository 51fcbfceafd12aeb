//! Resources: many short episodes in one process must not grow resident memory.
//!
//! Each episode loads the model, makes fresh data and a fresh planner model (`Sim`), and
//! runs the planner and the random baseline; everything is dropped before the next one.
//! A leak of one `mjData` per episode (its ~3.3 MB arena is cleared, so touched, when
//! made) would add ~600 MB between episode 20 and episode 200; the bound is 8 MB, so a
//! steady leak of ~60 kB per episode fails too (tried, with a `Vec` forgotten per
//! episode: 3.3 MB adds 531 MB, 100 kB 16 MB, 60 kB 9.9 MB, all failing; 30 kB is
//! absorbed by the allocator's free space).
//!
//! This file holds ONE test so that no other test of the same binary runs beside it and
//! moves the process's resident size.

mod common;

use common::asset;
use mpc_core::{run_mpc, run_random, Cartpole, Data, Model, PlannerConfig, Sim, Task};

const EPISODES: usize = 200;
const WARM_UP: usize = 20;
const MAX_GROWTH: u64 = 8 << 20;

/// Page size, from the first mapping's `KernelPageSize` in `/proc/self/smaps`.
fn page_size() -> u64 {
    let smaps = std::fs::read_to_string("/proc/self/smaps").expect("/proc/self/smaps is readable (Linux)");
    let line = smaps.lines().find(|l| l.starts_with("KernelPageSize:")).expect("a KernelPageSize line");
    let kb: u64 = line.split_whitespace().nth(1).and_then(|v| v.parse().ok()).expect("KernelPageSize: N kB");
    kb * 1024
}

/// Resident set size in bytes: field 2 of `/proc/self/statm` (pages) x page size.
fn resident_bytes(page: u64) -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm is readable (Linux)");
    let pages: u64 = statm.split_whitespace().nth(1).and_then(|v| v.parse().ok()).expect("statm: size resident ...");
    pages * page
}

/// One tiny episode from scratch; returns the planner's realised mean cost.
fn episode(config: &PlannerConfig, threads: usize, seed: u64) -> f64 {
    let model = Model::from_xml(asset("cartpole.xml")).expect("the shipped model loads");
    let task = Cartpole::new(&model).expect("the cartpole task fits its model");
    let mut env = Data::new(&model).expect("data for the world");
    let mut sim = Sim::new(&model, threads).expect("the planner's model");
    let mpc = run_mpc(&mut env, &mut sim, &task, config, 5, seed, &mut ()).expect("a tiny MPC episode");
    let random = run_random(&mut env, &task, 5, seed).expect("a tiny random episode");
    assert_eq!((mpc.steps.len(), random.steps.len()), (5, 5));
    assert_eq!(mpc.sim_mj_steps, (config.samples * config.horizon * config.iters * task.frame_skip() * 5) as u64);
    mpc.metrics(task.success_threshold()).mean_cost
}

/// glibc's malloc raises its mmap threshold to the size of each large block freed, so after
/// the first episode a freed 3.3 MB mjData arena stays in whichever thread's heap it came
/// from, and with the pool's threads coming and going those heaps keep a few arenas
/// each: the resident size then wanders by several arenas, a leak or not (seen once in
/// CI: +10 MB). The measured process runs with the threshold pinned at glibc's default
/// 128 kB, so every arena is mapped when made and unmapped when freed.
const PINNED: &str = "glibc.malloc.mmap_threshold=131072";

#[test]
fn two_hundred_episodes_in_one_process_do_not_grow_resident_memory() {
    if std::env::var("GLIBC_TUNABLES").as_deref() != Ok(PINNED) {
        let test = "two_hundred_episodes_in_one_process_do_not_grow_resident_memory";
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", test, "--nocapture", "--test-threads", "1"])
            .env("GLIBC_TUNABLES", PINNED)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout) + String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success() && text.contains("1 passed"), "the pinned run failed:\n{text}");
        eprintln!("{}", text.lines().filter(|l| l.starts_with("RSS")).collect::<Vec<_>>().join("\n"));
        return;
    }
    let page = page_size();
    let config = PlannerConfig { horizon: 10, samples: 4, ..PlannerConfig::default() };
    let started = std::time::Instant::now();
    let mut rss = Vec::with_capacity(EPISODES);
    for i in 0..EPISODES {
        // every fourth episode plans on two threads: a rayon pool made and dropped too
        let threads = if i % 4 == 3 { 2 } else { 1 };
        let cost = episode(&config, threads, i as u64);
        assert!(cost.is_finite(), "episode {i}: mean cost {cost}");
        rss.push(resident_bytes(page));
    }
    // The allocator keeps a freed mjData arena or two around for the next one, so a
    // single reading jumps by ~3 MB either way. A leak raises the floor for good: compare
    // the highest reading of episodes 11-20 with the lowest of the last 20.
    let warm = *rss[WARM_UP - 10..WARM_UP].iter().max().expect("ten readings");
    let floor = *rss[EPISODES - 20..].iter().min().expect("twenty readings");
    let mb = |b: u64| b as f64 / 1e6;
    eprintln!(
        "RSS: {:.1} MB at most over episodes {}-{WARM_UP}, {:.1} MB at least over {}-{EPISODES} (last {:.1} MB, \
         peak {:.1} MB), {:.2} s",
        mb(warm),
        WARM_UP - 9,
        mb(floor),
        EPISODES - 19,
        mb(rss[EPISODES - 1]),
        mb(*rss.iter().max().expect("readings")),
        started.elapsed().as_secs_f64()
    );
    assert!(warm > 0, "the warm-up readings were taken");
    assert!(
        floor <= warm + MAX_GROWTH,
        "resident memory grew by {:.1} MB between episode {WARM_UP} and episode {EPISODES} (at most {:.1} MB allowed)",
        mb(floor - warm),
        mb(MAX_GROWTH)
    );
}
