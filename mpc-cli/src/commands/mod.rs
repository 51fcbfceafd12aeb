//! The subcommands, each owning its flags (a clap `Args` struct) and its `run`: the plain
//! `mpc` run (`run.rs`), `sweep` (its shards: `sweep_shard.rs`), `merge`, `budget`, `bench`, `serve`, `agent-server` and `tasks`.

pub mod agent_server;
pub mod bench;
pub mod budget;
pub mod merge;
pub mod run;
pub mod serve;
pub mod sweep;
pub mod sweep_shard;
pub mod tasks;
