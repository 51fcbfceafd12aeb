//! The code panels of the README and the book (`docs/*.md`) against the source, as CI
//! runs them: every panel is its region, byte for byte, with the region's sha256; every
//! region has exactly one panel in one of the files; a panel that drifts fails, naming
//! its file, line and region and the command that re-renders it.

use xtask::{check_docs, find_regions, read_docs, render_docs, workspace_root, Doc, Region, README, RENDER_COMMAND};

fn regions() -> Vec<Region> {
    find_regions(workspace_root()).unwrap_or_else(|e| panic!("the source's region markers: {e}"))
}

fn docs() -> Vec<Doc> {
    read_docs(workspace_root()).unwrap_or_else(|e| panic!("the docs: {e}"))
}

#[test]
fn the_docs_are_the_readme_and_every_chapter() {
    let paths: Vec<String> = docs().into_iter().map(|d| d.path).collect();
    assert_eq!(paths[0], README);
    for chapter in ["docs/README.md", "docs/code.md", "docs/experiments.md"] {
        assert!(paths.iter().any(|p| p == chapter), "{chapter} in {paths:?}");
    }
}

#[test]
fn every_panel_is_its_region_in_the_source() {
    let problems = check_docs(&docs(), &regions());
    assert!(problems.is_empty(), "the docs' code panels drifted from the source:\n{}", problems.join("\n"));
}

#[test]
fn rendering_the_docs_changes_nothing() {
    let docs = docs();
    assert!(render_docs(&docs, &regions()).unwrap() == docs, "stale panels: run {RENDER_COMMAND}");
}

#[test]
fn the_regions_the_docs_show_are_marked_where_the_chapter_puts_them() {
    let regions = regions();
    let find = |name: &str| regions.iter().find(|r| r.name == name).unwrap_or_else(|| panic!("region `{name}`"));
    for (name, file, shows) in [
        (
            "model",
            "mpc-core/src/task/builtin/cartpole.rs",
            &["pub fn wrap_angle", "pub fn upright_cos", "fn state_cost"][..],
        ),
        (
            "planner",
            "mpc-core/src/planner/plan.rs",
            &["pub fn plan<", "pub fn cem_update", "pub fn mppi_update", "weights / total"],
        ),
        ("control", "mpc-core/src/control/episode.rs", &["pub fn run_mpc<", "pub fn run_random<"]),
    ] {
        let region = find(name);
        assert_eq!(region.file, file, "region `{name}`");
        for text in shows {
            assert!(region.text.contains(text), "region `{name}` shows `{text}`");
        }
    }
}

#[test]
fn a_drifted_panel_fails_and_names_its_file_and_region() {
    let (docs, regions) = (docs(), regions());
    for region in &regions {
        // the file holding the region's panel, wherever it is
        let opening = format!("<!-- region: {} ", region.name);
        let holding: Vec<usize> = (0..docs.len()).filter(|&i| docs[i].text.contains(&opening)).collect();
        assert_eq!(holding.len(), 1, "region `{}` has one panel, in one file", region.name);
        let i = holding[0];
        let text = &docs[i].text;

        // a line of the panel edited by hand
        let line = region.text.lines().find(|l| l.contains("fn ")).expect("a region shows a function");
        let panel_start = text.find(&opening).expect("a panel per region");
        let at = panel_start + text[panel_start..].find(line).expect("the panel holds the line");
        let mut edited = docs.clone();
        edited[i].text.insert_str(at + line.len(), " // edited");
        let problems = check_docs(&edited, &regions);
        assert_eq!(problems.len(), 1, "{problems:?}");
        let p = &problems[0];
        let panel_line = text[..panel_start].lines().count() + 1;
        assert!(p.starts_with(&format!("{}:{panel_line}: ", docs[i].path)), "{p}");
        assert!(p.contains(&format!("region `{}`", region.name)) && p.contains(&region.file), "{p}");
        assert!(p.contains("its code differs") && p.contains(RENDER_COMMAND), "{p}");

        // the region edited in the source, the docs not re-rendered
        let mut changed = regions.clone();
        let r = changed.iter_mut().find(|r| r.name == region.name).unwrap();
        r.text = r.text.replacen(line, &format!("{line} // edited"), 1);
        let problems = check_docs(&docs, &changed);
        assert_eq!(problems.len(), 1, "{problems:?}");
        let p = &problems[0];
        assert!(p.starts_with(&docs[i].path) && p.contains(&format!("region `{}`", region.name)), "{p}");
        assert!(p.contains("sha256"), "{p}");
        let rendered = render_docs(&docs, &changed).unwrap();
        assert!(rendered[i].text.contains(&format!("{line} // edited")));
        for (j, (before, after)) in docs.iter().zip(&rendered).enumerate() {
            assert!(j == i || before == after, "rendering one region touched only its file");
        }

        // the panel removed: the region has none anywhere
        let mut without = docs.clone();
        let end = format!("<!-- endregion: {} -->\n", region.name);
        let panel_end = text.find(&end).expect("the panel closes") + end.len();
        without[i].text.replace_range(panel_start..panel_end, "");
        let problems = check_docs(&without, &regions);
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert!(problems[0].contains(&format!("no panel for region `{}`", region.name)), "{}", problems[0]);
    }
}
