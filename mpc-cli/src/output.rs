//! Output files that are never half-written: each goes to a temporary file beside its
//! target, which is renamed into place only once it is complete. An interrupted run
//! (SIGINT, SIGTERM) removes its temporary files, so the previous file at each target
//! stays untouched and nothing partial is left.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use tempfile::NamedTempFile;

/// Temporary files of this process not yet renamed into place.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn pending() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    PENDING.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Removes every temporary file not yet renamed into place, before an early exit: each
/// target keeps its previous file.
fn remove_pending() {
    for path in pending().drain(..) {
        let _ = fs::remove_file(path);
    }
}

/// Set by [`stop_gracefully`]: an interrupt asks the command to stop instead of exiting.
static GRACEFUL: AtomicBool = AtomicBool::new(false);
/// Set by an interrupt in graceful mode.
static SHUTDOWN: AtomicBool = AtomicBool::new(false);

/// From now on an interrupt sets [`shutting_down`] instead of exiting, for a command
/// (`mpc serve`) that stops its threads itself and then exits 130.
pub fn stop_gracefully() {
    GRACEFUL.store(true, Ordering::SeqCst);
}

/// Whether an interrupt asked a graceful command to stop.
pub fn shutting_down() -> bool {
    SHUTDOWN.load(Ordering::SeqCst)
}

/// On SIGINT or SIGTERM: remove every pending temporary file, then exit with 130 (or,
/// after [`stop_gracefully`], ask the command to stop).
pub fn clean_up_on_interrupt() -> anyhow::Result<()> {
    ctrlc::set_handler(|| {
        if GRACEFUL.load(Ordering::SeqCst) {
            SHUTDOWN.store(true, Ordering::SeqCst);
            return;
        }
        remove_pending();
        eprintln!("error: interrupted; outputs left as they were");
        std::process::exit(130);
    })
    .map_err(|e| anyhow::anyhow!("cannot install the interrupt handler: {e}"))
}

/// Writes `text` to stdout and flushes it. When the reader has gone (a closed pipe:
/// `mpc sweep | head`) the process ends as a shell tool does on SIGPIPE: pending
/// temporary files removed, exit status 141 (128 + SIGPIPE), no panic and no message.
/// Any other write error is one line on stderr and exit status 1.
pub fn print_out(text: std::fmt::Arguments<'_>) {
    let mut stdout = io::stdout().lock();
    if let Err(e) = stdout.write_fmt(text).and_then(|()| stdout.flush()) {
        remove_pending();
        if e.kind() == io::ErrorKind::BrokenPipe {
            std::process::exit(141);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

/// An output file reserved before the episode runs, so a bad path fails early.
#[derive(Debug)]
pub struct PendingFile {
    target: PathBuf,
    temp: Option<NamedTempFile>,
}

impl PendingFile {
    /// Checks the target and reserves a temporary file beside it, creating missing
    /// parent directories. Fails if the target is a directory or cannot be written.
    pub fn reserve(target: &Path) -> anyhow::Result<Self> {
        let fail = |why: String| anyhow::anyhow!("cannot write {}: {why}", target.display());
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
        pending().push(temp.path().to_path_buf());
        Ok(PendingFile { target: target.to_path_buf(), temp: Some(temp) })
    }

    fn temp(&self) -> &NamedTempFile {
        self.temp.as_ref().expect("present until committed")
    }

    /// The temporary file's path (where a writer that needs a path writes).
    pub fn temp_path(&self) -> &Path {
        self.temp().path()
    }

    /// Writes `bytes` and renames the file into place.
    pub fn commit_bytes(mut self, bytes: &[u8]) -> anyhow::Result<()> {
        let fail = |e: io::Error| anyhow::anyhow!("cannot write {}: {e}", self.target.display());
        let temp = self.temp.as_mut().expect("present until committed");
        temp.write_all(bytes).and_then(|_| temp.as_file().sync_all()).map_err(fail)?;
        self.commit()
    }

    /// Renames what was written to the temporary path into place.
    pub fn commit(mut self) -> anyhow::Result<()> {
        let fail = |e: io::Error| anyhow::anyhow!("cannot write {}: {e}", self.target.display());
        let temp = self.temp.take().expect("present until committed");
        // tempfile creates 0600 files; an output is an ordinary file for its user.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            fs::set_permissions(temp.path(), fs::Permissions::from_mode(0o644)).map_err(fail)?;
        }
        let temp_path = temp.path().to_path_buf();
        let result = temp.persist(&self.target).map(|_| ()).map_err(|e| fail(e.error));
        pending().retain(|p| *p != temp_path);
        result
    }
}

impl Drop for PendingFile {
    /// An output never committed (a failed run) is removed with its temporary file.
    fn drop(&mut self) {
        if let Some(temp) = self.temp.take() {
            let path = temp.path().to_path_buf();
            drop(temp); // deletes the file
            pending().retain(|p| *p != path);
        }
    }
}
