//! Shards put back together: every cell of one grid exactly once, or one error naming
//! what is wrong (a flawed line, another grid's lines, missing cells, a duplicate that
//! disagrees, shards of different builds).

use std::collections::BTreeMap;

use super::store::{Found, Store};
use super::GridSpec;

/// A whole grid: its span and each cell's line, in the grid's order.
#[derive(Debug)]
pub struct Merged<'a> {
    pub spec: GridSpec,
    pub grid: String,
    pub cells: Vec<&'a Found>,
    /// Each build the lines came from, with its count of cells.
    pub builds: BTreeMap<String, usize>,
    /// Each CPU model, with its count of cells.
    pub cpus: BTreeMap<String, usize>,
}

/// At most `n` names, then how many more.
fn some_of(names: &[String], n: usize) -> String {
    let mut s = names.iter().take(n).cloned().collect::<Vec<_>>().join(", ");
    if names.len() > n {
        s += &format!(" and {} more", names.len() - n);
    }
    s
}

/// The grid `store` holds, checked whole; `mixed_builds` lets lines of different builds through.
pub fn merge(store: &Store, mixed_builds: bool) -> Result<Merged<'_>, String> {
    let mut problems: Vec<String> = store.flaws.iter().map(|f| f.to_string()).collect();
    let mut grids: BTreeMap<&str, Vec<&Found>> = BTreeMap::new();
    store.found.iter().for_each(|f| grids.entry(f.line.grid.as_str()).or_default().push(f));
    if grids.len() > 1 {
        let each = grids.iter().map(|(id, lines)| {
            let mut files: Vec<String> = lines.iter().map(|f| f.file.display().to_string()).collect();
            files.dedup();
            format!("grid {}... ({} lines: {})", &id[..id.len().min(12)], lines.len(), some_of(&files, 3))
        });
        problems.push(format!(
            "lines of {} different grids (other flags or another build): {}",
            grids.len(),
            each.collect::<Vec<_>>().join("; ")
        ));
    }
    let Some((&grid, lines)) = grids.iter().next().filter(|_| grids.len() == 1) else {
        if problems.is_empty() {
            problems.push("no shard lines".into());
        }
        return Err(refusal(problems));
    };
    let spec = lines[0].line.spec.clone();
    let wanted = spec.cells();
    let mut at: Vec<Vec<&Found>> = vec![Vec::new(); wanted.len()];
    for f in lines {
        match wanted.get(f.line.cell) {
            Some(cell) if *cell == f.line.named_cell() && f.line.spec == spec => at[f.line.cell].push(f),
            _ => problems.push(format!(
                "{} names cell {} at a place its grid does not have",
                f.place(),
                f.line.named_cell()
            )),
        }
    }
    let missing: Vec<String> =
        (at.iter().zip(&wanted)).filter(|(f, _)| f.is_empty()).map(|(_, c)| c.to_string()).collect();
    if !missing.is_empty() {
        problems.push(format!(
            "{} of {} cells missing: {} (play them with the sweep's flags and --resume DIR)",
            missing.len(),
            wanted.len(),
            some_of(&missing, 10)
        ));
    }
    for (copies, cell) in at.iter().zip(&wanted) {
        let first = match copies.first() {
            Some(first) => first,
            None => continue,
        };
        for other in &copies[1..] {
            let (a, b) = (&first.line, &other.line);
            if a.trajectory_sha256 != b.trajectory_sha256 || a.result() != b.result() {
                problems.push(format!(
                    "cell {cell} twice and the two disagree: {} (trajectory sha256 {}...) and {} ({}...)",
                    first.place(),
                    &a.trajectory_sha256[..a.trajectory_sha256.len().min(12)],
                    other.place(),
                    &b.trajectory_sha256[..b.trajectory_sha256.len().min(12)]
                ));
            }
        }
    }
    let cells: Vec<&Found> = at.iter().filter_map(|c| c.first().copied()).collect();
    let mut builds = BTreeMap::new();
    let mut cpus = BTreeMap::new();
    for f in &cells {
        *builds.entry(f.line.provenance.build()).or_insert(0) += 1;
        *cpus.entry(f.line.provenance.cpu.clone()).or_insert(0) += 1;
    }
    if builds.len() > 1 && !mixed_builds {
        let each: Vec<String> = builds.iter().map(|(b, n)| format!("{b}: {n} cells")).collect();
        problems.push(format!(
            "the shards come from {} different builds or MuJoCo libraries ({}); --mixed-builds merges them anyway, as a table that is not one build's",
            builds.len(),
            each.join("; ")
        ));
    }
    if !problems.is_empty() {
        return Err(refusal(problems));
    }
    Ok(Merged { spec, grid: grid.to_string(), cells, builds, cpus })
}

/// One message of every problem found.
fn refusal(problems: Vec<String>) -> String {
    match problems.len() {
        1 => format!("cannot merge: {}", problems[0]),
        n => format!("cannot merge, {n} problems:\n  {}", problems.join("\n  ")),
    }
}
