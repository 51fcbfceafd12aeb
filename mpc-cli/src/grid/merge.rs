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
pub fn merge(store: &Store, mixed_builds: bool) -> anyhow::Result<Merged<'_>> {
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
        return Err(anyhow::Error::msg(refusal(problems)));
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
        return Err(anyhow::Error::msg(refusal(problems)));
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

#[cfg(test)]
mod tests {
    //! The refusals, over made-up lines: each problem named in one message, and a whole
    //! grid merged in its order.

    use std::path::PathBuf;

    use super::merge;
    use crate::grid::line::ShardLine;
    use crate::grid::store::{Flaw, Found, Store};
    use crate::grid::GridSpec;
    use crate::provenance::Provenance;

    fn spec() -> GridSpec {
        GridSpec { tasks: vec!["cartpole".into()], methods: vec!["cem".into(), "mppi".into()], seeds: vec![0, 1] }
    }

    /// Cell `cell` of [`spec`]'s grid, as shard file `file` holds it at `line_no`.
    fn found(file: &str, line_no: usize, cell: usize) -> Found {
        let c = &spec().cells()[cell];
        let line = ShardLine {
            grid: "a".repeat(64),
            spec: spec(),
            cell,
            task: c.task.clone(),
            method: c.method.clone(),
            seed: c.seed,
            trajectory_sha256: format!("{cell:064}"),
            provenance: Provenance {
                mpc: "0.1.0".into(),
                commit: "abc".into(),
                mujoco: "2.2.2".into(),
                libmujoco: "/lib/libmujoco.so.2.2.2".into(),
                libmujoco_sha256: "e".repeat(64),
                cpu: "a CPU".into(),
            },
            row: format!("row {cell}"),
            report: format!(r#"{{"seed":{},"wall_s":{cell}.5,"threads":1}}"#, c.seed),
        };
        Found { file: PathBuf::from(file), line_no, line }
    }

    /// The grid's 4 cells, 2 a shard file, the second file's in reverse order.
    fn whole() -> Store {
        let found =
            vec![found("s0.jsonl", 1, 0), found("s0.jsonl", 2, 1), found("s1.jsonl", 1, 3), found("s1.jsonl", 2, 2)];
        Store { found, flaws: Vec::new() }
    }

    fn refusal(store: &Store) -> String {
        merge(store, false).map(|_| ()).expect_err("the merge went through").to_string()
    }

    #[test]
    fn a_whole_grid_merges_in_its_order() {
        let store = whole();
        let merged = merge(&store, false).unwrap();
        assert_eq!(merged.spec, spec());
        let cells: Vec<usize> = merged.cells.iter().map(|f| f.line.cell).collect();
        assert_eq!(cells, [0, 1, 2, 3]);
        assert_eq!(merged.builds.values().copied().collect::<Vec<_>>(), [4]);
    }

    #[test]
    fn a_missing_cell_is_refused_by_name() {
        let mut store = whole();
        store.found.remove(2);
        assert_eq!(
            refusal(&store),
            "cannot merge: 1 of 4 cells missing: cartpole mppi seed 1 (play them with the sweep's flags and --resume DIR)"
        );
    }

    #[test]
    fn an_agreeing_duplicate_merges_and_a_disagreeing_one_is_refused() {
        let mut store = whole();
        let mut again = found("again.jsonl", 1, 1);
        again.line.report = again.line.report.replace("1.5", "9.0"); // another wall time: the same result
        store.found.push(again);
        assert_eq!(merge(&store, false).unwrap().cells.len(), 4);
        store.found[4].line.trajectory_sha256 = "f".repeat(64);
        let e = refusal(&store);
        assert!(e.starts_with("cannot merge: cell cartpole cem seed 1 twice and the two disagree: s0.jsonl:2"), "{e}");
        assert!(e.contains("again.jsonl:1 (ffffffffffff...)"), "{e}");
    }

    #[test]
    fn lines_of_another_grid_are_refused() {
        let mut store = whole();
        store.found[3].line.grid = "b".repeat(64);
        let e = refusal(&store);
        assert!(e.starts_with("cannot merge: lines of 2 different grids (other flags or another build): "), "{e}");
        assert!(e.contains("grid aaaaaaaaaaaa... (3 lines: s0.jsonl, s1.jsonl)"), "{e}");
        assert!(e.contains("grid bbbbbbbbbbbb... (1 lines: s1.jsonl)"), "{e}");
    }

    #[test]
    fn a_line_out_of_its_place_is_refused() {
        let mut store = whole();
        store.found[1].line.seed = 7;
        let e = refusal(&store);
        assert!(e.contains("s0.jsonl:2 names cell cartpole cem seed 7 at a place its grid does not have"), "{e}");
        assert!(e.contains("1 of 4 cells missing: cartpole cem seed 1"), "{e}");
        assert!(e.starts_with("cannot merge, 2 problems:\n  "), "{e}");
    }

    #[test]
    fn a_flawed_line_is_refused_with_what_it_leaves_missing() {
        let mut store = whole();
        store.found.pop();
        store.flaws.push(Flaw::Truncated { file: "s1.jsonl".into(), line_no: 2 });
        let e = refusal(&store);
        assert!(e.contains("s1.jsonl:2 is a truncated last line"), "{e}");
        assert!(e.contains("1 of 4 cells missing: cartpole mppi seed 0"), "{e}");
        assert_eq!(refusal(&Store::default()), "cannot merge: no shard lines");
    }

    #[test]
    fn shards_of_another_build_are_refused_unless_asked() {
        let mut store = whole();
        store.found[0].line.provenance.libmujoco_sha256 = "f".repeat(64);
        let e = refusal(&store);
        assert!(e.contains("the shards come from 2 different builds or MuJoCo libraries"), "{e}");
        assert!(e.contains("sha256 ffffffffffff...): 1 cells"), "{e}");
        let merged = merge(&store, true).unwrap();
        assert_eq!(merged.builds.len(), 2);
    }
}
