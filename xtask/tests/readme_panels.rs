//! The README's code panels against the source, as CI runs them: every panel is its
//! region, byte for byte, with the region's sha256; a panel that drifts fails, naming
//! its region and the command that re-renders it.

use std::fs;

use xtask::{check_readme, find_regions, render_readme, workspace_root, Region, README, RENDER_COMMAND};

fn regions() -> Vec<Region> {
    find_regions(workspace_root()).unwrap_or_else(|e| panic!("the source's region markers: {e}"))
}

fn readme() -> String {
    fs::read_to_string(workspace_root().join(README)).expect("the README")
}

#[test]
fn every_readme_panel_is_its_region_in_the_source() {
    let problems = check_readme(&readme(), &regions());
    assert!(problems.is_empty(), "the README's code panels drifted from the source:\n{}", problems.join("\n"));
}

#[test]
fn rendering_the_readme_changes_nothing() {
    let readme = readme();
    assert!(render_readme(&readme, &regions()).unwrap() == readme, "stale panels: run {RENDER_COMMAND}");
}

#[test]
fn the_regions_the_docs_show_are_marked_where_the_chapter_puts_them() {
    let regions = regions();
    let find = |name: &str| regions.iter().find(|r| r.name == name).unwrap_or_else(|| panic!("region `{name}`"));
    for (name, file, shows) in [
        ("model", "mpc-core/src/tasks/cartpole.rs", &["pub fn wrap_angle", "pub fn upright_cos", "fn state_cost"][..]),
        (
            "planner",
            "mpc-core/src/planner.rs",
            &["pub fn plan<", "pub fn cem_update", "pub fn mppi_update", "weights / total"],
        ),
        ("control", "mpc-core/src/episode.rs", &["pub fn run_mpc<", "pub fn run_random<"]),
    ] {
        let region = find(name);
        assert_eq!(region.file, file, "region `{name}`");
        for text in shows {
            assert!(region.text.contains(text), "region `{name}` shows `{text}`");
        }
    }
}

#[test]
fn a_drifted_panel_fails_and_names_its_region() {
    let (readme, regions) = (readme(), regions());
    for region in &regions {
        // a line of the README's panel edited by hand
        let line = region.text.lines().find(|l| l.contains("fn ")).expect("a region shows a function");
        let panel_start = readme.find(&format!("<!-- region: {} ", region.name)).expect("a panel per region");
        let at = panel_start + readme[panel_start..].find(line).expect("the panel holds the line");
        let mut edited = readme.clone();
        edited.insert_str(at + line.len(), " // edited");
        let problems = check_readme(&edited, &regions);
        assert_eq!(problems.len(), 1, "{problems:?}");
        let p = &problems[0];
        assert!(p.contains(&format!("region `{}`", region.name)) && p.contains(&region.file), "{p}");
        assert!(p.contains("its code differs") && p.contains(RENDER_COMMAND), "{p}");

        // the region edited in the source, the README not re-rendered
        let mut changed = regions.clone();
        let r = changed.iter_mut().find(|r| r.name == region.name).unwrap();
        r.text = r.text.replacen(line, &format!("{line} // edited"), 1);
        let problems = check_readme(&readme, &changed);
        assert_eq!(problems.len(), 1, "{problems:?}");
        let p = &problems[0];
        assert!(p.contains(&format!("region `{}`", region.name)) && p.contains("sha256"), "{p}");
        assert!(render_readme(&readme, &changed).unwrap().contains(&format!("{line} // edited")));
    }
}
