//! What a run prints: the chapter's table (`table.rs`), or one JSON object of every
//! parameter and result ([`Report`] in `fields.rs`, with its optional parts in
//! `sections.rs`).

mod fields;
mod sections;
mod table;

pub use fields::Report;
pub use sections::PlanPhysicsJson;
