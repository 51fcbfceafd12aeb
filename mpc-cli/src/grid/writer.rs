//! Where a shard's lines go: stdout, or a file written line by line, each line on disk
//! (fsync) before the next cell starts, so a node killed mid-run leaves its finished
//! cells and at most a truncated last line (which `--resume` into the file cuts off).

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

pub enum ShardOut {
    Stdout,
    File { path: PathBuf, file: File },
}

impl ShardOut {
    /// `--out FILE` (`append`: after `--resume`, keeping the lines there, a truncated last
    /// one cut off first), or stdout.
    pub fn open(out: Option<&Path>, append: bool) -> anyhow::Result<ShardOut> {
        let Some(path) = out else { return Ok(ShardOut::Stdout) };
        let err = |e: std::io::Error| anyhow::anyhow!("cannot write {}: {e}", path.display());
        if append {
            super::store::cut_truncated_tail(path)?;
        }
        let file =
            OpenOptions::new().create(true).write(true).append(append).truncate(!append).open(path).map_err(err)?;
        Ok(ShardOut::File { path: path.to_path_buf(), file })
    }

    /// Writes `line` and its newline in one write, then waits until it is on disk.
    pub fn write_line(&mut self, line: &str) -> anyhow::Result<()> {
        match self {
            ShardOut::Stdout => {
                outln!("{line}");
                Ok(())
            }
            ShardOut::File { path, file } => {
                let err = |e: std::io::Error| anyhow::anyhow!("cannot write {}: {e}", path.display());
                file.write_all(format!("{line}\n").as_bytes()).map_err(err)?;
                file.sync_data().map_err(err)
            }
        }
    }
}
