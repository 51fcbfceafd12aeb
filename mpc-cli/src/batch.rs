//! What the commands that play many episodes share (`mpc sweep`, `mpc budget`): the
//! parser of their `--seeds` and the progress bar over their runs.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

/// Seeds as `A..=B`, `A..B` or a comma list.
pub fn parse_seeds(s: &str) -> Result<Vec<u64>, String> {
    let num = |t: &str| t.trim().parse::<u64>().map_err(|e| format!("`{t}` is not a seed: {e}"));
    let seeds: Vec<u64> = if let Some((a, b)) = s.split_once("..=") {
        (num(a)?..=num(b)?).collect()
    } else if let Some((a, b)) = s.split_once("..") {
        (num(a)?..num(b)?).collect()
    } else {
        s.split(',').map(num).collect::<Result<_, _>>()?
    };
    match seeds.len() {
        0 => Err(format!("`{s}` names no seed")),
        n if n > 100_000 => Err(format!("`{s}` names {n} seeds; at most 100000")),
        _ => Ok(seeds),
    }
}

/// A bar on stderr for `len` runs when stderr is a terminal; a hidden one otherwise, so
/// logs and pipes get no control characters.
pub fn progress_bar(len: usize) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    bar.set_style(ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}").expect("a valid template"));
    bar
}
