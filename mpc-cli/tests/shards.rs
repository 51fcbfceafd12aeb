//! `mpc sweep --shard` and `mpc merge`: the shards partition the grid, their merge is the
//! one-machine sweep byte for byte (wall time aside), and a broken set of shards is
//! refused with one error line and nothing printed (each refusal's message is a unit
//! test of the merge, `mpc-cli/src/grid/merge.rs`).

mod common;

use std::path::Path;
use std::process::{Command, Output};

use common::{mpc_binary, run_mpc};
use serde_json::Value;

/// A grid of 12 cells whose tasks differ in cost (their own samples and horizons).
const GRID: &[&str] = &[
    "sweep",
    "--tasks",
    "cartpole,particle",
    "--methods",
    "cem,mppi",
    "--seeds",
    "0..3",
    "--steps",
    "6",
    "--threads",
    "1",
];

fn with(extra: &[&str]) -> Vec<String> {
    GRID.iter().chain(extra).map(|s| s.to_string()).collect()
}

fn mpc(args: &[String]) -> Output {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    run_mpc(&args)
}

fn ok(out: Output) -> String {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn without_wall(text: &str) -> Vec<Value> {
    let strip = |mut v: Value| {
        v.as_object_mut().unwrap().remove("wall_s");
        v
    };
    text.lines().map(|l| strip(serde_json::from_str(l).unwrap())).collect()
}

fn merge(dir: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["merge".to_string(), dir.display().to_string()];
    args.extend(extra.iter().map(|s| s.to_string()));
    mpc(&args)
}

/// Writes the whole grid as shards 0/3, 1/3, 2/3 into `dir`.
fn shards_into(dir: &Path) {
    for i in 0..3 {
        let out = dir.join(format!("shard-{i}.jsonl")).display().to_string();
        ok(mpc(&with(&["--shard", &format!("{i}/3"), "--out", &out])));
    }
}

#[test]
fn the_shards_partition_the_grid() {
    for count in [1usize, 2, 5, 12, 13] {
        let mut seen = vec![0; 12];
        for i in 0..count {
            let text = ok(mpc(&with(&["--shard", &format!("{i}/{count}")])));
            for line in text.lines() {
                let line: Value = serde_json::from_str(line).unwrap();
                seen[line["cell"].as_u64().unwrap() as usize] += 1;
            }
        }
        assert_eq!(seen, vec![1; 12], "{count} shards: every cell exactly once");
    }
}

#[test]
fn the_merge_of_the_shards_is_the_sweep() {
    let dir = tempfile::tempdir().unwrap();
    shards_into(dir.path());
    assert_eq!(ok(merge(dir.path(), &[])), ok(mpc(&with(&[]))), "the table, byte for byte");
    let (merged, local) = (ok(merge(dir.path(), &["--json"])), ok(mpc(&with(&["--json"]))));
    assert_eq!(without_wall(&merged), without_wall(&local), "the JSON lines, wall time aside");
    assert_eq!(merged.lines().count(), 12);
    // An agreeing copy of a shard counts once.
    std::fs::copy(dir.path().join("shard-1.jsonl"), dir.path().join("copy.jsonl")).unwrap();
    assert_eq!(without_wall(&ok(merge(dir.path(), &["--json"]))), without_wall(&local));
}

/// A task file's grid is what its file and model say: two processes of the same sweep
/// agree on its identity (the loaded model's address once leaked into it), so its shards
/// merge into the one-machine sweep; another file, or the same file over another model,
/// is another grid.
#[test]
fn a_task_files_shards_merge_into_its_sweep() {
    let grid = |extra: &[&str]| {
        let mut args = vec!["sweep", "--task", "walker-file", "--methods", "ps", "--seeds", "0..3", "--steps", "2"];
        args.extend(["--threads", "1"]);
        args.extend(extra);
        args.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let id = |text: &str| serde_json::from_str::<Value>(text.lines().next().unwrap()).unwrap()["grid"].clone();
    let once = ok(mpc(&grid(&["--shard", "0/1"])));
    assert_eq!(id(&once), id(&ok(mpc(&grid(&["--shard", "0/1"])))), "one grid in two processes");

    let dir = tempfile::tempdir().unwrap();
    for i in 0..2 {
        let out = dir.path().join(format!("shard-{i}.jsonl")).display().to_string();
        ok(mpc(&grid(&["--shard", &format!("{i}/2"), "--out", &out])));
    }
    assert_eq!(ok(merge(dir.path(), &[])), ok(mpc(&grid(&[]))), "the merged table is the sweep's");

    // The same task as a file on disk over an edited model: another grid.
    let copy = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../mpc-core");
    let toml = std::fs::read_to_string(root.join("tasks/walker.toml")).unwrap();
    std::fs::create_dir(copy.path().join("models")).unwrap();
    std::fs::create_dir(copy.path().join("tasks")).unwrap();
    let task_file = copy.path().join("tasks/walker.toml");
    std::fs::write(&task_file, &toml).unwrap();
    let model = std::fs::read_to_string(root.join("models/walker.xml")).unwrap();
    std::fs::write(copy.path().join("models/walker.xml"), &model).unwrap();
    let file_grid = |extra: &[&str]| {
        let mut args = vec!["sweep", "--task-file", task_file.to_str().unwrap(), "--methods", "ps", "--seeds", "0"];
        args.extend(["--steps", "1", "--threads", "1"]);
        args.extend(extra);
        args.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let before = id(&ok(mpc(&file_grid(&["--shard", "0/1"]))));
    assert_eq!(before, id(&ok(mpc(&file_grid(&["--shard", "0/1"])))), "a user's file: one grid in two processes");
    let heavier = model.replacen("<option", "<option gravity=\"0 0 -9.7\"", 1);
    assert_ne!(heavier, model, "the walker's MJCF has an <option> to edit");
    std::fs::write(copy.path().join("models/walker.xml"), heavier).unwrap();
    assert_ne!(before, id(&ok(mpc(&file_grid(&["--shard", "0/1"])))), "another model, another grid");
}

#[test]
fn one_task_in_tasks_is_the_plain_sweep() {
    let plain = ["sweep", "--task", "particle", "--seeds", "0,1", "--steps", "6", "--threads", "1"];
    let listed = ["sweep", "--tasks", "particle", "--seeds", "0,1", "--steps", "6", "--threads", "1"];
    assert_eq!(ok(run_mpc(&plain)), ok(run_mpc(&listed)));
}

#[test]
fn resume_plays_only_the_missing_cells() {
    let dir = tempfile::tempdir().unwrap();
    let first = dir.path().join("first.jsonl").display().to_string();
    ok(mpc(&with(&["--shard", "0/2", "--out", &first])));
    let done = std::fs::read_to_string(&first).unwrap().lines().count();
    // A killed node's half-written line at the end of the file resumed into is cut off.
    let rest = dir.path().join("rest.jsonl");
    std::fs::write(&rest, "{\"grid\":\"trunc").unwrap();
    let d = dir.path().display().to_string();
    ok(mpc(&with(&["--resume", &d, "--out", &rest.display().to_string()])));
    assert_eq!(std::fs::read_to_string(&rest).unwrap().lines().count(), 12 - done);
    assert_eq!(ok(merge(dir.path(), &[])), ok(mpc(&with(&[]))));
}

#[test]
fn shard_slurm_reads_the_job_arrays_variables() {
    let run = |vars: &[(&str, &str)]| {
        let mut cmd = Command::new(mpc_binary());
        cmd.args(with(&["--shard", "slurm"])).env_remove("SLURM_ARRAY_TASK_ID").env_remove("SLURM_ARRAY_TASK_COUNT");
        vars.iter().for_each(|(k, v)| _ = cmd.env(k, v));
        cmd.output().unwrap()
    };
    let unset = run(&[]);
    assert_eq!(unset.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&unset.stderr).contains("SLURM_ARRAY_TASK_ID"));
    let slurm = ok(run(&[("SLURM_ARRAY_TASK_ID", "1"), ("SLURM_ARRAY_TASK_COUNT", "3")]));
    let fixed = ok(mpc(&with(&["--shard", "1/3"])));
    let cells =
        |t: &str| t.lines().map(|l| serde_json::from_str::<Value>(l).unwrap()["cell"].clone()).collect::<Vec<_>>();
    assert_eq!(cells(&slurm), cells(&fixed));
}

/// A whole grid in `dir`, broken by `spoil`, must be refused with one error line naming `needle`.
fn refused(spoil: impl Fn(&Path, &mut Vec<String>), needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    shards_into(dir.path());
    let file = dir.path().join("shard-0.jsonl");
    let mut lines: Vec<String> = std::fs::read_to_string(&file).unwrap().lines().map(String::from).collect();
    spoil(dir.path(), &mut lines);
    std::fs::write(&file, lines.iter().map(|l| format!("{l}\n")).collect::<String>()).unwrap();
    for json in [&[][..], &["--json"][..]] {
        let out = merge(dir.path(), json);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{needle}: {err}");
        assert!(out.stdout.is_empty(), "nothing printed: {}", String::from_utf8_lossy(&out.stdout));
        assert_eq!(err.lines().count(), 1, "one line: {err}");
        assert!(err.starts_with("error: cannot merge") && err.contains(needle), "`{needle}` not in {err}");
    }
}

#[test]
fn a_missing_cell_is_refused_by_name() {
    refused(
        |_, lines| {
            let gone: Value = serde_json::from_str(&lines.remove(0)).unwrap();
            assert_eq!(gone["task"], "cartpole", "shard 0 starts with a cartpole cell");
        },
        "1 of 12 cells missing: cartpole",
    );
}

#[test]
fn a_truncated_last_line_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    shards_into(dir.path());
    let file = dir.path().join("shard-2.jsonl");
    let text = std::fs::read_to_string(&file).unwrap();
    std::fs::write(&file, &text[..text.len() - 40]).unwrap(); // no newline: a killed write
    let out = merge(dir.path(), &[]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(out.stdout.is_empty());
    // The one message names the cut line and the cell it leaves missing.
    assert!(
        err.starts_with("error: cannot merge") && err.contains("shard-2.jsonl:4 is a truncated last line"),
        "{err}"
    );
    assert!(err.contains("1 of 12 cells missing"), "{err}");
}

#[test]
fn shards_of_another_build_merge_when_asked() {
    // the refusal itself, and the other refusals, are unit tests of the merge
    // (mpc-cli/src/grid/merge.rs) over made-up lines
    let dir = tempfile::tempdir().unwrap();
    shards_into(dir.path());
    let file = dir.path().join("shard-0.jsonl");
    let text = std::fs::read_to_string(&file).unwrap();
    let other = text.replacen("\"commit\":\"", "\"commit\":\"other-", 1);
    std::fs::write(&file, other).unwrap();
    let out = merge(dir.path(), &["--mixed-builds"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("NOT one build's"));
    assert_eq!(String::from_utf8(out.stdout).unwrap(), ok(mpc(&with(&[]))));
}
