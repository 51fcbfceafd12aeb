//! Docs that cannot drift from the code: the source regions the docs show, their
//! sha256 fingerprints, and the code panels rendered from them into the README and the
//! book in `docs/`; and the docs' relative links, which must resolve.
//!
//! A region is the run of lines between two comment lines of one `.rs` file:
//!
//! ```text
//! // region: planner
//! ...the code the docs show...
//! // endregion: planner
//! ```
//!
//! Its text is those lines exactly (each with its newline, markers excluded), and its
//! fingerprint is the sha256 of that text. A panel, in `README.md` or any `docs/*.md`
//! (one panel per region across all of them), is the block
//!
//! ````text
//! <!-- region: planner sha256:<64 hex> src:mpc-core/src/planner.rs -->
//! *`planner`* from `mpc-core/src/planner.rs`, sha256 `<first 12 hex>…`
//! ```rust
//! ...the region's text...
//! ```
//! <!-- endregion: planner -->
//! ````
//!
//! [`render_docs`] rewrites every such block from the source; [`check_docs`] lists
//! every block that differs from what rendering would write, naming its file, line and
//! region, and every region with no panel in any file. [`check_links`] lists every
//! relative link of the docs that names no file, or no heading of a markdown file.
//!
//! One concept a file: [`regions`] (the marked source and its fingerprints), [`panels`]
//! (the docs' code panels, rendered and checked), [`links`] (the docs' relative
//! links, resolved) and [`results`] (the measured tables, rendered from the results
//! files that produced them, and checked).

use std::path::Path;

pub mod agent_table;
pub mod budget_table;
pub mod estimate_table;
pub mod links;
pub mod margins_table;
pub mod method_table;
pub mod panels;
pub mod realtime_table;
pub mod regions;
pub mod results;
pub mod seed_table;
pub mod tune_table;
pub mod varied_table;
pub mod world_table;

pub use agent_table::agent_table;
pub use budget_table::budget_table;
pub use estimate_table::estimate_table;
pub use links::{anchors, check_links, links, slug};
pub use margins_table::margins_table;
pub use method_table::method_table;
pub use panels::{
    check_docs, check_readme, doc_paths, parse_panels, read_docs, render_doc, render_docs, render_panel, render_readme,
    Doc, Panel,
};
pub use realtime_table::realtime_table;
pub use regions::{find_regions, parse_regions, sha256_hex, Region};
pub use results::{check_results, render_results, render_with, row_of};
pub use seed_table::seed_table;
pub use tune_table::tune_table;
pub use varied_table::{init_std_table, latency_table, model_error_table};
pub use world_table::world_table;

/// The command that re-renders the docs' panels, quoted in every drift message.
pub const RENDER_COMMAND: &str = "cargo run -p xtask -- render";

/// The front door, relative to the workspace root: one of the files panels may live in.
pub const README: &str = "README.md";

/// The book's folder, relative to the workspace root: its `*.md` files (not those of
/// subfolders) may hold panels too.
pub const DOCS_DIR: &str = "docs";

/// The chapter where a new region's panel goes by default.
pub const CODE_CHAPTER: &str = "docs/code.md";

/// The workspace root: the parent of this crate's directory. Cargo names that directory
/// at run time too (`cargo run`, `cargo test`), and that one wins: a target directory
/// shared with another checkout can hold this crate built there, its compile-time path
/// that checkout's.
pub fn workspace_root() -> &'static Path {
    static ROOT: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    ROOT.get_or_init(|| {
        let built = || std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let dir = std::env::var_os("CARGO_MANIFEST_DIR").map_or_else(built, std::path::PathBuf::from);
        dir.parent().expect("xtask/ lives in the workspace root").to_path_buf()
    })
}
