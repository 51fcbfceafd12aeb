//! Output files that are never half-written: each goes to a temporary file beside its
//! target, which is renamed into place only once it is complete.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use tempfile::NamedTempFile;

/// An output file reserved before the episode runs, so a bad path fails early.
#[derive(Debug)]
pub struct PendingFile {
    target: PathBuf,
    temp: NamedTempFile,
}

impl PendingFile {
    /// Checks the target and reserves a temporary file beside it, creating missing
    /// parent directories. Fails if the target is a directory or cannot be written.
    pub fn reserve(target: &Path) -> Result<Self, String> {
        let fail = |why: String| format!("cannot write {}: {why}", target.display());
        if target.is_dir() {
            return Err(fail("it is a directory".into()));
        }
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&parent).map_err(|e| fail(e.to_string()))?;
        let temp =
            tempfile::Builder::new().prefix(".mpc-partial-").tempfile_in(&parent).map_err(|e| fail(e.to_string()))?;
        Ok(PendingFile { target: target.to_path_buf(), temp })
    }

    /// The temporary file's path (where a writer that needs a path writes).
    pub fn temp_path(&self) -> &Path {
        self.temp.path()
    }

    /// Writes `bytes` and renames the file into place.
    pub fn commit_bytes(mut self, bytes: &[u8]) -> Result<(), String> {
        let target = self.target.clone();
        self.temp
            .write_all(bytes)
            .and_then(|_| self.temp.as_file().sync_all())
            .map_err(|e| format!("cannot write {}: {e}", target.display()))?;
        self.commit()
    }

    /// Renames what was written to the temporary path into place.
    pub fn commit(self) -> Result<(), String> {
        let target = self.target;
        // tempfile creates 0600 files; an output is an ordinary file for its user.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            fs::set_permissions(self.temp.path(), fs::Permissions::from_mode(0o644))
                .map_err(|e| format!("cannot write {}: {e}", target.display()))?;
        }
        self.temp
            .persist(&target)
            .map(|_| ())
            .map_err(|e: tempfile::PersistError| format!("cannot write {}: {}", target.display(), io::Error::from(e)))
    }
}
