//! Shared pieces of the fuzz targets.
//!
//! libmujoco is a prebuilt Debian library, not built with coverage instrumentation, so
//! libFuzzer sees no edges inside MuJoCo's parser, compiler or engine: on its own it
//! would only see the handful of branches in our Rust. [`mark`] gives it a proxy: every
//! distinct outcome (an error message with its numbers stripped, a bucket of model sizes)
//! sets one byte in libFuzzer's "extra counters" section, which libFuzzer reads as
//! coverage, so an input that makes MuJoCo say something new is kept in the corpus.

use std::hash::{Hash, Hasher};
use std::path::PathBuf;
use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::OnceLock;

const COUNTERS: usize = 1 << 14;

/// libFuzzer collects every byte of the ELF section `__libfuzzer_extra_counters` (found
/// through the linker's `__start_`/`__stop_` symbols) as coverage and clears it before
/// each input.
#[used]
#[link_section = "__libfuzzer_extra_counters"]
static EXTRA_COUNTERS: [AtomicU8; COUNTERS] = [const { AtomicU8::new(0) }; COUNTERS];

/// Records that `what` happened (an outcome tag and its details) for this input.
pub fn mark(what: impl Hash) {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    what.hash(&mut h);
    let slot = &EXTRA_COUNTERS[(h.finish() as usize) % COUNTERS];
    let _ = slot.fetch_update(Ordering::Relaxed, Ordering::Relaxed, |c| Some(c.saturating_add(1)));
}

/// The fixed words of a message: MuJoCo's and tinyxml's texts quote the input (names,
/// attribute values, element text), so stop at the first quote or at a `key=value`
/// other than tinyxml's error code (keeping the key), and drop tokens with digits (line
/// numbers, ids, sizes); otherwise nearly every input would look new.
pub fn shape_of(message: &str) -> String {
    let mut words = Vec::new();
    for token in message.split_whitespace() {
        if token.contains(['\'', '"', '`']) || words.len() == 12 {
            break;
        }
        if let Some((key, _)) = token.split_once('=') {
            if key != "Error" {
                words.push(key);
                break;
            }
        }
        if token.len() <= 40 && token.chars().all(|c| c.is_ascii_graphic() && !c.is_ascii_digit()) {
            words.push(token);
        }
    }
    words.join(" ")
}

/// `name` in a directory of this process's own, so relative paths an input names
/// (`<include file=...>`, meshes) resolve there and not in the repository.
pub fn scratch_file(name: &str) -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("mpc-fuzz-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a scratch directory");
        dir
    })
    .join(name)
}

/// Power-of-two bucket of a size, so sizes 5 and 6 count as one outcome.
pub fn bucket(n: usize) -> u32 {
    usize::BITS - n.leading_zeros()
}
