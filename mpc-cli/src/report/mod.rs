//! What a run prints: the chapter's table (`table.rs`), or one JSON object of every
//! parameter and result (the run layer's [`Report`], built from the flags in `fields.rs`).

mod fields;
mod table;

pub use fields::of;
pub use mpc_core::run::Report;
pub use table::table;
