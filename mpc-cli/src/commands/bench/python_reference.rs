//! The chapter's Python planner, timed on the same model beside the Rust episodes.

use std::path::{Path, PathBuf};
use std::process::Command;

use mpc_core::Method;

use super::BenchArgs;
use mpc_core::run::ModelSource;

/// A file the Python reference can read the world's model from: the user's, or the
/// built-in text written out to a temporary file (removed when it drops).
pub fn model_file(source: &ModelSource) -> anyhow::Result<ModelFile> {
    let mjcf = match source {
        ModelSource::File(path) => return Ok(ModelFile::Given(path.clone())),
        ModelSource::BuiltIn(task) => task.mjcf(),
        ModelSource::Shipped(shipped) => shipped.mjcf,
    };
    let write = || -> std::io::Result<tempfile::TempPath> {
        let mut file = tempfile::Builder::new().suffix(".xml").tempfile()?;
        std::io::Write::write_all(&mut file, mjcf.as_bytes())?;
        Ok(file.into_temp_path())
    };
    write().map(ModelFile::Written).map_err(|e| anyhow::anyhow!("cannot write the model for the Python reference: {e}"))
}

/// The model file handed to the Python reference.
pub enum ModelFile {
    Given(PathBuf),
    Written(tempfile::TempPath),
}

impl AsRef<Path> for ModelFile {
    fn as_ref(&self) -> &Path {
        match self {
            ModelFile::Given(path) => path,
            ModelFile::Written(path) => path,
        }
    }
}

/// Wall-clock seconds of one reference episode with `method`, seed 0, as it reports them.
pub fn python_episode_s(args: &BenchArgs, python: &Path, model: &Path, method: Method) -> anyhow::Result<f64> {
    let out = Command::new(python)
        .arg(&args.python_peer)
        .args(["--model", &model.display().to_string(), "--method", method.name(), "--seed", "0"])
        .args(["--json", "--floor-steps", "0"])
        .output()
        .map_err(|e| anyhow::anyhow!("cannot run {}: {e}", python.display()))?;
    if !out.status.success() {
        return Err(anyhow::anyhow!("the Python reference failed: {}", String::from_utf8_lossy(&out.stderr)));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text.lines().last().unwrap_or_default();
    let json: serde_json::Value = serde_json::from_str(line).map_err(|e| anyhow::anyhow!("reference JSON: {e}"))?;
    json["wall_s"].as_f64().ok_or_else(|| anyhow::anyhow!("the reference printed no wall_s"))
}
