//! What makes a shard's line reproducible: the build and the MuJoCo library that played
//! it, the CPU, and a fingerprint of the whole trajectory (`mpc sweep --shard`, `mpc merge`).

use std::io::Read;

use mpc_core::StepRecord;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use mpc_core::run::Played;

/// The build and machine one shard ran on.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Provenance {
    /// The `mpc` release, e.g. "0.1.0".
    pub mpc: String,
    /// The git commit it was built from ("unknown" when built outside a repository).
    pub commit: String,
    /// The MuJoCo release loaded at run time.
    pub mujoco: String,
    /// The libmujoco file this process mapped, and its sha256.
    pub libmujoco: String,
    pub libmujoco_sha256: String,
    /// The CPU's model name (`/proc/cpuinfo`); not part of the build: any CPU gives the same bits.
    pub cpu: String,
}

impl Provenance {
    /// This process's provenance (reads the libmujoco file once).
    pub fn here() -> Provenance {
        let libmujoco = loaded_libmujoco().unwrap_or_else(|| "unknown".into());
        Provenance {
            mpc: env!("CARGO_PKG_VERSION").into(),
            commit: env!("MPC_GIT_COMMIT").into(),
            mujoco: mpc_core::engine::loaded_version(),
            libmujoco_sha256: sha256_of_file(&libmujoco).unwrap_or_else(|| "unknown".into()),
            libmujoco,
            cpu: cpu_model().unwrap_or_else(|| "unknown".into()),
        }
    }

    /// The build: what has to match for two lines to be the same program on the same library.
    pub fn build(&self) -> String {
        let sha = self.libmujoco_sha256.get(..12).unwrap_or(&self.libmujoco_sha256);
        format!(
            "mpc {} (commit {}), MuJoCo {} ({} sha256 {sha}...)",
            self.mpc, self.commit, self.mujoco, self.libmujoco
        )
    }
}

/// The libmujoco this process has mapped, from `/proc/self/maps`.
fn loaded_libmujoco() -> Option<String> {
    let maps = std::fs::read_to_string("/proc/self/maps").ok()?;
    maps.lines()
        .filter_map(|line| line.split_whitespace().nth(5))
        .find(|path| path.rsplit('/').next().is_some_and(|f| f.starts_with("libmujoco")))
        .map(str::to_string)
}

fn sha256_of_file(path: &str) -> Option<String> {
    let mut file = std::fs::File::open(path).ok()?;
    let mut hasher = Sha256::new();
    let mut buf = vec![0u8; 1 << 16];
    loop {
        let n = file.read(&mut buf).ok()?;
        if n == 0 {
            break;
        }
        hasher.update(&buf[..n]);
    }
    Some(format!("{:x}", hasher.finalize()))
}

fn cpu_model() -> Option<String> {
    let info = std::fs::read_to_string("/proc/cpuinfo").ok()?;
    info.lines().find_map(|l| l.strip_prefix("model name")?.split_once(':').map(|(_, v)| v.trim().to_string()))
}

/// sha256 over the MPC episode's and then the baseline's every step, as the bits of its
/// f64s (action, qpos, qvel, cost, progress, each vector after its length): two lines
/// with the same hash followed the very same trajectory, NaNs and signed zeros included.
pub fn trajectory_sha256(played: &Played) -> String {
    let mut hasher = Sha256::new();
    for episode in [&played.mpc, &played.random] {
        hasher.update((episode.steps.len() as u64).to_le_bytes());
        for StepRecord { action, qpos, qvel, cost, progress } in &episode.steps {
            for v in [action, qpos, qvel] {
                hasher.update((v.len() as u64).to_le_bytes());
                v.iter().for_each(|x| hasher.update(x.to_bits().to_le_bytes()));
            }
            hasher.update(cost.to_bits().to_le_bytes());
            hasher.update(progress.to_bits().to_le_bytes());
        }
    }
    format!("{:x}", hasher.finalize())
}
