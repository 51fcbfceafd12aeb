//! The results tables: rendered from made-up sweep lines, every way a block or a file
//! can be wrong refused with its file and line, and the docs' own tables, as CI runs
//! them, equal to their results files.

use xtask::{check_results, read_docs, render_with, row_of, workspace_root, Doc};

#[test]
fn every_results_table_of_the_docs_is_its_files() {
    let docs = read_docs(workspace_root()).unwrap();
    let blocks = docs.iter().map(|d| d.text.matches("<!-- results:").count()).sum::<usize>();
    assert!(blocks >= 3, "the robots' tables are rendered: {blocks} blocks");
    let problems = check_results(workspace_root(), &docs);
    assert!(problems.is_empty(), "results tables drifted:\n{}", problems.join("\n"));
}

/// One sweep's line, as `mpc merge --json` writes it (the keys the table reads).
fn line(seed: u32, success: bool, cost: f64, steps: u64, wall: f64) -> String {
    format!(
        r#"{{"task":"t","seed":{seed},"mujoco":"4.0.1","mpc":{{"mean_cost":{cost},"upright_frac":1.0}},"success":{success},"random_success":false,"sim_mj_steps":{steps},"wall_s":{wall}}}"#
    )
}

fn sweep() -> String {
    [line(0, true, 1.8499, 2751732, 104.2), line(1, false, 2.35, 2766600, 98.6), line(2, true, 1.7764, 2760000, 187.0)]
        .join("\n")
}

#[test]
fn a_row_counts_the_seeds_and_spans_the_numbers() {
    let row = row_of("w.jsonl", &sweep()).unwrap();
    assert_eq!(row, "| 4.0.1 | **2/3** | 0, 2 | 1.776-2.350 | 2,751,732-2,766,600 | 0/3 | 99-187 |\n");
}

#[test]
fn a_block_is_rendered_from_its_files_and_the_rest_is_kept() {
    let text = "before\n<!-- results: w.jsonl -->\n| stale |\n<!-- /results -->\nafter\n";
    let read = |name: &str| if name == "w.jsonl" { Ok(sweep()) } else { Err(format!("{name}: no such file")) };
    let rendered = render_with(&Doc::new("d.md", text), &read).unwrap();
    let lines: Vec<&str> = rendered.text.lines().collect();
    assert_eq!(lines[0], "before");
    assert!(lines[2].starts_with("| MuJoCo | succeeded |"), "{}", rendered.text);
    assert!(lines[4].starts_with("| 4.0.1 | **2/3** |"), "{}", rendered.text);
    assert_eq!(&lines[5..], ["<!-- /results -->", "after"]);
    // rendering again changes nothing
    assert_eq!(render_with(&rendered, &read).unwrap().text, rendered.text);
}

#[test]
fn bad_blocks_and_bad_files_are_refused_by_file_and_line() {
    let read = |name: &str| match name {
        "w.jsonl" => Ok(sweep()),
        "two.jsonl" => {
            Ok(format!("{}\n{}", line(0, true, 1.0, 1, 1.0), line(1, true, 1.0, 1, 1.0).replace("4.0.1", "2.2.2")))
        }
        "cut.jsonl" => Ok(r#"{"seed":0,"#.to_string()),
        "old.jsonl" => Ok(line(0, true, 1.0, 1, 1.0).replace(r#""sim_mj_steps":1,"#, "")),
        other => Err(format!("{other}: no such file")),
    };
    for (text, expected) in [
        ("x\n<!-- results: w.jsonl -->\n", "d.md:2: a results block is never closed"),
        ("<!-- /results -->\n", "d.md:1: `<!-- /results -->` closes no block"),
        ("<!-- results: -->\n<!-- /results -->\n", "d.md:1: a results block names no file"),
        ("<!-- results: w.jsonl -->\n<!-- results: w.jsonl -->\n", "d.md:2: a results block opens inside another"),
        ("<!-- results: gone.jsonl -->\n<!-- /results -->\n", "gone.jsonl: no such file"),
        (
            "<!-- results: two.jsonl -->\n<!-- /results -->\n",
            "d.md:1: two.jsonl: lines of more than one MuJoCo release",
        ),
        ("<!-- results: cut.jsonl -->\n<!-- /results -->\n", "d.md:1: cut.jsonl:1: EOF"),
        ("<!-- results: old.jsonl -->\n<!-- /results -->\n", "d.md:1: old.jsonl: a line without `sim_mj_steps`"),
    ] {
        let e = render_with(&Doc::new("d.md", text), &read).unwrap_err();
        assert!(e.contains(expected), "expected `{expected}` in: {e}");
    }
}
