//! Shards read back: the lines of every `*.jsonl` file in the folders (or the files)
//! named, each with where it came from, and what is wrong with the ones that are not
//! whole shard lines. A line counts only with its newline: the last line of a file
//! without one is a truncated write (a node killed mid-line).

use std::fs::OpenOptions;
use std::path::{Path, PathBuf};

use super::line::ShardLine;

/// A shard line and where it was read.
#[derive(Debug)]
pub struct Found {
    pub file: PathBuf,
    pub line_no: usize,
    pub line: ShardLine,
}

impl Found {
    pub fn place(&self) -> String {
        format!("{}:{}", self.file.display(), self.line_no)
    }
}

/// A line that is not a whole shard line.
#[derive(Debug)]
pub enum Flaw {
    /// The file's last line has no newline: the write was cut short.
    Truncated { file: PathBuf, line_no: usize },
    /// A whole line that does not read as a shard line.
    NotAShardLine { file: PathBuf, line_no: usize, why: String },
}

impl std::fmt::Display for Flaw {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Flaw::Truncated { file, line_no } => write!(f, "{}:{line_no} is a truncated last line", file.display()),
            Flaw::NotAShardLine { file, line_no, why } => {
                write!(f, "{}:{line_no} is not a shard line ({why})", file.display())
            }
        }
    }
}

/// Every shard line of some files and what was wrong with the rest.
#[derive(Debug, Default)]
pub struct Store {
    pub found: Vec<Found>,
    pub flaws: Vec<Flaw>,
}

/// The shard files `paths` name: each folder's `*.jsonl` files (sorted by name), each file itself.
pub fn shard_files(paths: &[PathBuf]) -> anyhow::Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            let entries =
                std::fs::read_dir(path).map_err(|e| anyhow::anyhow!("cannot read {}: {e}", path.display()))?;
            let mut here: Vec<PathBuf> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "jsonl"))
                .collect();
            here.sort();
            files.extend(here);
        } else if path.is_file() {
            files.push(path.clone());
        } else {
            return Err(anyhow::anyhow!("{}: no such file or folder", path.display()));
        }
    }
    Ok(files)
}

/// Reads every line of `files`.
pub fn read(files: &[PathBuf]) -> anyhow::Result<Store> {
    let mut store = Store::default();
    for file in files {
        let text = std::fs::read_to_string(file).map_err(|e| anyhow::anyhow!("cannot read {}: {e}", file.display()))?;
        let whole = text.ends_with('\n');
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            let line_no = i + 1;
            if i + 1 == lines.len() && !whole {
                store.flaws.push(Flaw::Truncated { file: file.clone(), line_no });
                continue;
            }
            match serde_json::from_str::<ShardLine>(line) {
                Ok(line) => store.found.push(Found { file: file.clone(), line_no, line }),
                Err(e) => store.flaws.push(Flaw::NotAShardLine { file: file.clone(), line_no, why: e.to_string() }),
            }
        }
    }
    Ok(store)
}

/// Cuts a truncated last line off `path` (everything after its last newline); a missing
/// file is left missing. Returns whether there was one.
pub fn cut_truncated_tail(path: &Path) -> anyhow::Result<bool> {
    let Ok(bytes) = std::fs::read(path) else { return Ok(false) };
    if bytes.is_empty() || bytes.ends_with(b"\n") {
        return Ok(false);
    }
    let keep = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let err = |e: std::io::Error| anyhow::anyhow!("cannot cut the truncated last line off {}: {e}", path.display());
    let file = OpenOptions::new().write(true).open(path).map_err(err)?;
    file.set_len(keep as u64).map_err(err)?;
    file.sync_data().map_err(err)?;
    eprintln!("note: cut a truncated last line off {} (its cell is played again)", path.display());
    Ok(true)
}
