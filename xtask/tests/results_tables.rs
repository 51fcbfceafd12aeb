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

/// One `mpc sweep --json` line of the cartpole, as the seed table reads it.
fn run(method: &str, brk: Option<&str>, seed: u32, cost: f64, first: Option<u32>, random: f64) -> String {
    let brk = brk.map_or("null".to_string(), |b| format!("\"{b}\""));
    let first = first.map_or("null".to_string(), |t| t.to_string());
    format!(
        r#"{{"method":"{method}","break":{brk},"seed":{seed},"mpc":{{"mean_cost":{cost},"upright_frac":1.0,"first_upright_step":{first}}},"random":{{"mean_cost":{random},"upright_frac":0.0,"first_upright_step":null}}}}"#
    )
}

#[test]
fn a_seed_table_has_a_row_a_method_and_the_baseline_before_the_broken_ones() {
    let lines = [
        run("cem", None, 0, 1.2861, Some(75), 2.136),
        run("cem", None, 1, 1.294, Some(74), 1.99),
        run("mppi", None, 0, 1.269, Some(80), 2.136),
        run("cem", Some("horizon"), 0, 2.0, None, 2.136),
    ]
    .join("\n");
    let table = xtask::seed_table(&[("r.jsonl", lines)]).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows[0], "| | seed 0 | seed 1 |");
    assert_eq!(rows[2], "| CEM | 1.286 / 1.00 / 75 | 1.294 / 1.00 / 74 |");
    assert_eq!(rows[3], "| MPPI | 1.269 / 1.00 / 80 | not run |");
    assert_eq!(rows[4], "| random (no plan) | 2.136 / 0.00 | 1.990 / 0.00 |");
    assert_eq!(rows[5], "| CEM `--break horizon` | 2.000 / 1.00 / never | not run |");
    // a block of this layout renders so, and again to the same text
    let text = "<!-- results by seed: r.jsonl -->\n| stale |\n<!-- /results -->\n";
    let read = |_: &str| Ok([run("ps", None, 3, 1.3, Some(73), 2.0)].join("\n"));
    let rendered = render_with(&Doc::new("d.md", text), &read).unwrap();
    assert!(
        rendered.text.contains("| PS | 1.300 / 1.00 / 73 |\n| random (no plan) | 2.000 / 0.00 |"),
        "{}",
        rendered.text
    );
    assert_eq!(render_with(&rendered, &read).unwrap().text, rendered.text);
}

#[test]
fn a_seed_whose_baseline_differs_between_runs_is_refused() {
    let lines = [run("cem", None, 0, 1.0, Some(1), 2.0), run("mppi", None, 0, 1.0, Some(1), 2.5)].join("\n");
    let error = xtask::seed_table(&[("r.jsonl", lines)]).unwrap_err();
    assert!(error.contains("r.jsonl:2") && error.contains("seed 0's random baseline differs"), "{error}");
}

/// One line of `mpc sweep --json` as the by-method layout reads it.
fn cell(task: &str, method: &str, seed: u64, won: bool, cost: f64, random: f64, extra: &str) -> String {
    format!(
        r#"{{"task":"{task}","seed":{seed},"method":"{method}","knots":3{extra},"mujoco":"2.2.2","mpc":{{"mean_cost":{cost}}},"random":{{"mean_cost":{random}}},"success":{won},"random_success":false,"sim_mj_steps":{},"wall_s":1.0}}"#,
        1_600_000 + seed
    )
}

#[test]
fn a_method_table_has_a_row_a_file_labelled_by_the_flags_it_differs_in() {
    let defaults = [
        cell("particle", "cem", 0, true, 0.75, 9.5, ""),
        cell("particle", "cem", 1, true, 0.77, 10.5, ""),
        cell("particle", "ps", 0, false, 0.8, 9.5, ""),
        cell("particle", "ps", 1, true, 0.78, 10.5, ""),
    ]
    .join("\n");
    let other = [
        cell("particle", "cem", 0, true, 12.0, 9.5, r#","gradient_iters":1,"nominal":true"#),
        cell("particle", "ps", 0, false, 123.45, 9.5, r#","gradient_iters":1,"nominal":true"#),
    ]
    .join("\n")
    .replace(r#""knots":3"#, r#""knots":0"#);
    let table = xtask::method_table(&[("a.jsonl", defaults), ("b.jsonl", other)]).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(
        rows[0],
        "| task (MuJoCo 2.2.2) | CEM | PS | random | mean cost CEM / PS / random | planner's mj_steps an episode |"
    );
    assert_eq!(rows[2], "| particle | **2/2** | 1/2 | 0/2 | 0.760 / 0.790 / 10.00 | 1,600,000-1,600,001 |");
    assert_eq!(
        rows[3],
        "| particle, `--gradient-iters 1 --knots 0 --nominal` | **1/1** | 0/1 | 0/1 | 12.00 / 123.5 / 9.500 | 1,600,000 |"
    );
    // the planner's physics is three flags, and a row names only the ones it changes
    let physics = |timestep: f64| format!(r#","plan_physics":{{"timestep":{timestep},"cone":"pyramidal"}}"#);
    let coarse = xtask::method_table(&[
        ("a.jsonl", cell("go1-walk", "ps", 0, true, 2.9, 55.2, &physics(0.01))),
        ("b.jsonl", cell("go1-walk", "ps", 0, false, 5.0, 55.2, &physics(0.02))),
    ])
    .unwrap();
    assert!(coarse.contains("| go1-walk, `--plan-timestep 0.02` | 0/1 |"), "{coarse}");
    // a run's outcomes are not its flags: real time is `--realtime`, a latency its own flag
    let clock = xtask::method_table(&[
        (
            "a.jsonl",
            cell("go1-walk", "ps", 0, true, 2.9, 55.2, r#","realtime":null,"latency":{"fixed_steps":1,"plans":900}"#),
        ),
        ("b.jsonl", cell("go1-walk", "ps", 0, false, 5.0, 55.2, r#","realtime":{"plans":710},"latency":null"#)),
        (
            "c.jsonl",
            cell("go1-walk", "ps", 0, false, 5.0, 55.2, r#","realtime":null,"latency":{"fixed_steps":2,"plans":450}"#),
        ),
    ])
    .unwrap();
    assert!(clock.contains("| go1-walk, `--realtime` | 0/1 |"), "{clock}");
    assert!(clock.contains("| go1-walk, `--latency-steps 2` | 0/1 |"), "{clock}");
    // a block of this layout renders so, and again to the same text
    let text = "<!-- results by method: a.jsonl -->\n| stale |\n<!-- /results -->\n";
    let read = |_: &str| Ok(cell("acrobot", "ps", 4, true, 4.8, 31.36, ""));
    let rendered = render_with(&Doc::new("d.md", text), &read).unwrap();
    assert!(
        rendered.text.contains("| acrobot | **1/1** | 0/1 | 4.800 / 31.36 | 1,600,004 |\n<!-- /results -->"),
        "{}",
        rendered.text
    );
    assert_eq!(render_with(&rendered, &read).unwrap().text, rendered.text);
}

#[test]
fn a_row_without_an_opt_in_setting_its_first_row_has_names_the_setting_off() {
    // a report leaves an opt-in setting out while it is off: `wide_std` absent is 0
    let wide = cell("go1-walk", "ps", 0, true, 1.9, 55.2, r#","wide_std":0.5"#);
    let narrow = cell("go1-walk", "ps", 0, false, 2.4, 55.2, "");
    let table = xtask::method_table(&[("a.jsonl", wide.clone()), ("b.jsonl", narrow)]).unwrap();
    assert!(table.contains("| go1-walk, `--wide-std 0` | 0/1 |"), "{table}");
    // a key the first row has and no report leaves out is refused, not guessed
    let other = cell("go1-walk", "ps", 0, true, 1.9, 55.2, r#","noise":"colored""#);
    let plain = cell("go1-walk", "ps", 0, false, 2.4, 55.2, "");
    let error = xtask::method_table(&[("a.jsonl", other), ("b.jsonl", plain)]).unwrap_err();
    assert!(error.contains("b.jsonl:1") && error.contains("no `noise`"), "{error}");
}

#[test]
fn a_method_table_refuses_a_baseline_that_differs_and_a_row_that_repeats_its_task() {
    let lines =
        [cell("walker", "cem", 0, true, 1.0, 2.0, ""), cell("walker", "mppi", 0, true, 1.0, 2.5, "")].join("\n");
    let error = xtask::method_table(&[("w.jsonl", lines)]).unwrap_err();
    assert!(error.contains("w.jsonl:2") && error.contains("seed 0's random baseline differs"), "{error}");
    let same = cell("walker", "ps", 0, true, 1.0, 2.0, "");
    let error = xtask::method_table(&[("w.jsonl", same.clone()), ("v.jsonl", same)]).unwrap_err();
    assert!(error.contains("v.jsonl:1") && error.contains("the same settings"), "{error}");
}

#[test]
fn a_budget_table_has_a_row_a_line_in_its_order() {
    let lines = [
        r#"{"method":"cem","preset":"default","iters":2,"samples":64,"model_mj_steps":768000,"share_of_default":1.0,"mean_cost":1.29454,"first_upright_mean":75.0,"wall_ms_mean":577.4,"seeds":10}"#,
        r#"{"method":"ps","preset":"icem","iters":1,"samples":4,"model_mj_steps":24000,"share_of_default":0.03125,"mean_cost":1.2971,"first_upright_mean":76.3,"wall_ms_mean":19.44,"seeds":10}"#,
    ]
    .join("\n");
    let table = xtask::budget_table(&[("b.jsonl", lines)]).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows[2], "| CEM | default | 2 | 64 | 768,000 | 100.0% | 1.295 | 75.0 |");
    assert_eq!(rows[3], "| PS | icem | 1 | 4 | 24,000 | 3.1% | 1.297 | 76.3 |");
    let error = xtask::budget_table(&[("b.jsonl", r#"{"method":"cem"}"#.to_string())]).unwrap_err();
    assert!(error.contains("b.jsonl:1") && error.contains("preset"), "{error}");
}

/// A run with a latency, as `mpc sweep --json` writes it (the keys the latency table reads).
fn late(method: &str, preset: &str, seed: u32, latency: &str, success: bool, frac: f64, cost: f64) -> String {
    format!(
        r#"{{"task":"cartpole","method":"{method}","preset":{preset},"seed":{seed},"compensate_latency":false,"latency":{latency},"mpc":{{"mean_cost":{cost},"upright_frac":{frac}}},"success":{success}}}"#
    )
}

#[test]
fn a_latency_table_has_a_row_a_latency_and_a_column_a_method() {
    let steps = |l: u32| format!(r#"{{"fixed_steps":{l},"us_per_mj_step":null,"max_steps":{l}}}"#);
    let lines = [
        late("cem", "null", 0, &steps(2), true, 1.0, 1.3),
        late("cem", "null", 1, &steps(2), false, 0.5, 1.5),
        late("cem", "\"icem\"", 0, &steps(2), true, 1.0, 1.25),
        late("cem", "null", 0, &steps(0), true, 1.0, 1.2),
    ]
    .join("\n");
    let table = xtask::latency_table(&[("l.jsonl", lines.clone())]).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows[0], "| L (control steps) | cartpole CEM | cartpole icem |");
    assert_eq!(rows[2], "| 0 | 1.000 (1/1) / 1.200 | not run |");
    assert_eq!(rows[3], "| 2 | 0.750 (1/2) / 1.400 | 1.000 (1/1) / 1.250 |");
    // from the work: the most steps a plan took, and no mixing of the two kinds
    let work = |us: f64, most: u32| format!(r#"{{"fixed_steps":null,"us_per_mj_step":{us},"max_steps":{most}}}"#);
    let lines2 = [
        late("mppi", "null", 0, &work(10.0, 4), false, 0.2, 1.7),
        late("mppi", "null", 1, &work(10.0, 3), false, 0.1, 1.6),
    ]
    .join("\n");
    let table = xtask::latency_table(&[("w.jsonl", lines2.clone())]).unwrap();
    assert_eq!(table.lines().nth(2), Some("| 10 | 0.150 (0/2) / 1.650, L 4 |"));
    let error = xtask::latency_table(&[("l.jsonl", lines), ("w.jsonl", lines2)]).unwrap_err();
    assert!(error.contains("w.jsonl:1") && error.contains("not `L (control steps)`"), "{error}");
    let compensated = late("cem", "null", 3, &steps(2), true, 1.0, 1.0)
        .replace("\"compensate_latency\":false", "\"compensate_latency\":true");
    let mixed = [late("cem", "null", 0, &steps(2), true, 1.0, 1.3), compensated].join("\n");
    let error = xtask::latency_table(&[("m.jsonl", mixed)]).unwrap_err();
    assert!(error.contains("m.jsonl:2") && error.contains("`L (control steps), compensated`"), "{error}");
    let error =
        xtask::latency_table(&[("n.jsonl", r#"{"task":"cartpole","method":"cem","latency":null}"#.to_string())])
            .unwrap_err();
    assert!(error.contains("n.jsonl:1") && error.contains("no `latency`"), "{error}");
}

#[test]
fn a_model_error_table_has_a_row_a_factor_of_one_parameter() {
    let run = |method: &str, seed: u32, error: &str, frac: f64, cost: f64| {
        format!(
            r#"{{"task":"cartpole","method":"{method}","preset":null,"seed":{seed},"model_error":{error},"mpc":{{"mean_cost":{cost},"upright_frac":{frac}}},"success":{}}}"#,
            frac >= 1.0
        )
    };
    let lines = [
        run("cem", 0, r#"["pole-length=2"]"#, 1.0, 1.1),
        run("cem", 1, r#"["pole-length=2"]"#, 0.5, 1.3),
        run("ps", 0, r#"["pole-length=0.25"]"#, 0.0, 2.0),
    ]
    .join("\n");
    let table = xtask::model_error_table(&[("e.jsonl", lines)]).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows[0], "| pole-length factor | cartpole CEM | cartpole PS |");
    assert_eq!(rows[2], "| 0.25 | not run | 0.000 (0/1) / 2.000 |");
    assert_eq!(rows[3], "| 2 | 0.750 (1/2) / 1.200 | not run |");
    let other = [run("cem", 0, r#"["pole-length=2"]"#, 1.0, 1.1), run("cem", 0, r#"["gear=2"]"#, 1.0, 1.1)].join("\n");
    let error = xtask::model_error_table(&[("e.jsonl", other)]).unwrap_err();
    assert!(error.contains("e.jsonl:2") && error.contains("`gear factor`"), "{error}");
    let two = run("cem", 0, r#"["gear=2","damping=2"]"#, 1.0, 1.1);
    let error = xtask::model_error_table(&[("e.jsonl", two)]).unwrap_err();
    assert!(error.contains("e.jsonl:1") && error.contains("2 model errors, not one"), "{error}");
}

#[test]
fn an_init_std_table_has_a_row_a_sampling_width() {
    let run = |std: f64, seed: u32, won: bool| {
        format!(
            r#"{{"task":"go1-walk","method":"ps","preset":null,"seed":{seed},"init_std":{std},"mpc":{{"mean_cost":2.0,"upright_frac":0.5}},"success":{won}}}"#
        )
    };
    let lines = [run(0.5, 0, true), run(0.5, 1, false), run(0.18, 0, true), run(0.18, 1, true)].join("\n");
    let table = xtask::init_std_table(&[("s.jsonl", lines)]).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows[0], "| `--init-std` | go1-walk PS |");
    assert_eq!(rows[2], "| 0.18 | 0.500 (2/2) / 2.000 |");
    assert_eq!(rows[3], "| 0.5 | 0.500 (1/2) / 2.000 |");
    let error = xtask::init_std_table(&[("n.jsonl", r#"{"task":"go1-walk","method":"ps"}"#.to_string())]).unwrap_err();
    assert!(error.contains("n.jsonl:1") && error.contains("no `init_std`"), "{error}");
}

/// One `--realtime` run's line: the clock's figures beside the outcome.
fn clocked(seed: u32, won: bool, per_s: f64, p50: u32, p99: u32, extra: &str) -> String {
    format!(
        r#"{{"task":"go1-walk","seed":{seed},"method":"ps","samples":16{extra},"mujoco":"4.0.1","mpc":{{"mean_cost":2.5}},"success":{won},"sim_mj_steps":690000,"realtime":{{"plans":900,"plans_per_s":{per_s},"plan_age_p50":{p50},"plan_age_p99":{p99},"late_ticks":0}}}}"#
    )
}

#[test]
fn a_real_time_table_counts_the_wins_whose_plans_stayed_young() {
    let base = [clocked(0, true, 50.1, 0, 1, ""), clocked(1, true, 49.7, 0, 2, ""), clocked(2, false, 50.0, 0, 1, "")]
        .join("\n");
    let more = clocked(0, true, 48.0, 1, 2, "").replace(r#""samples":16"#, r#""samples":24"#);
    let first = clocked(3, true, 50.0, 0, 1, "");
    let files = [("a.jsonl", base), ("b.jsonl", more.clone()), ("c.jsonl", more), ("d.jsonl", first)];
    let table = xtask::realtime_table(&files).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert!(rows[4].starts_with("| go1-walk, the same again | **1/1** |"), "a batch run again: {table}");
    assert!(rows[5].starts_with("| go1-walk, row 1's settings again | **1/1** |"), "the first row's again: {table}");
    assert!(
        rows[0].starts_with("| run (MuJoCo 4.0.1) | succeeded | seeds that succeed | succeeded at p99 plan age <= 1 |")
    );
    let row2 =
        "| go1-walk | 2/3 | 0, 1 | 1/3 | 49.7-50.1 | not recorded | 0 / 1-2 | not recorded | 0 | 2.500 | 690,000 |";
    assert_eq!(rows[2], row2, "runs of a build before the state's age and a plan's work were reported");
    assert_eq!(
        rows[3],
        "| go1-walk, `--samples 24` | **1/1** | 0 | 0/1 | 48.0 | not recorded | 1 / 2 | not recorded | 0 | 2.500 | 690,000 |"
    );
    // a compensating plan's state is older than the plan by its lead
    let aged = |p50: u32, p99: u32| {
        let line = clocked(0, true, 50.0, 0, 1, "");
        line.replace(r#""late_ticks":0}"#, &format!(r#""late_ticks":0,"state_age_p50":{p50},"state_age_p99":{p99}}}"#))
    };
    let table = xtask::realtime_table(&[("s.jsonl", [aged(1, 2), aged(1, 3)].join("\n"))]).unwrap();
    assert!(table.lines().nth(2).unwrap().contains("| 0 / 1 | 1 / 2-3 | 0 |"), "{table}");
    // each plan's work, at p50 and p99, spanned over the runs
    let timed = |p50: f64, p99: f64| {
        let line = clocked(0, true, 50.0, 0, 1, "");
        line.replace(r#""late_ticks":0}"#, &format!(r#""late_ticks":0,"plan_ms_p50":{p50},"plan_ms_p99":{p99}}}"#))
    };
    let table = xtask::realtime_table(&[("t.jsonl", [timed(13.04, 17.5), timed(14.96, 23.0)].join("\n"))]).unwrap();
    assert!(table.lines().nth(2).unwrap().contains("| 50.0 | 13.0-15.0 / 17.5-23.0 | 0 / 1 |"), "{table}");
    // one file of one run for each of several flags: a row for each set of settings
    let probes =
        [clocked(0, false, 20.1, 4, 7, ""), clocked(0, true, 48.7, 1, 2, r#","derivative_skip":17"#)].join("\n");
    let table = xtask::realtime_table(&[("p.jsonl", probes)]).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows.len(), 4, "{table}");
    assert!(rows[2].starts_with("| go1-walk | 0/1 | none | 0/1 | 20.1 | not recorded | 4 / 7 |"), "{table}");
    assert!(
        rows[3].starts_with("| go1-walk, `--derivative-skip 17` | **1/1** | 0 | 0/1 | 48.7 | not recorded | 1 / 2 |"),
        "{table}"
    );
    // a run of another method is a row of its own, named by its method
    let mppi = clocked(0, true, 50.0, 1, 1, "").replace(r#""method":"ps""#, r#""method":"mppi""#);
    let table = xtask::realtime_table(&[("a.jsonl", clocked(0, true, 50.0, 1, 1, "")), ("m.jsonl", mppi)]).unwrap();
    assert!(table.lines().nth(3).unwrap().starts_with("| go1-walk, `--method mppi` | **1/1** |"), "{table}");
    // a lock-step line is refused by its place
    let lock_step = clocked(0, true, 50.0, 0, 1, "").replace(r#""realtime":{"#, r#""realtime":null,"x":{"#);
    let error = xtask::realtime_table(&[("c.jsonl", lock_step)]).unwrap_err();
    assert!(error.contains("c.jsonl:1") && error.contains("not a real-time run"), "{error}");
}
