//! The subcommands, each owning its flags (a clap `Args` struct) and its `run`: the plain
//! `mpc` run (`run.rs`), `sweep`, `budget`, `bench`, `serve` and `tasks`.

pub mod bench;
pub mod budget;
pub mod run;
pub mod serve;
pub mod sweep;
pub mod tasks;
