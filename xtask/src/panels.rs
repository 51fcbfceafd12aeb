//! The docs' code panels: each region of the source shown once, in `README.md` or a
//! `docs/*.md` file, with its fingerprint; rendered from the source, and checked
//! against it.

use std::fs;
use std::path::Path;

use crate::regions::{marker, Region};
use crate::{CODE_CHAPTER, DOCS_DIR, README, RENDER_COMMAND};

/// The panel block for `region`, markers included, each line ending in a newline.
pub fn render_panel(region: &Region) -> String {
    let sha = region.sha256();
    let longest_backtick_run = region.text.split(|c| c != '`').map(str::len).max().unwrap_or(0);
    let fence = "`".repeat(longest_backtick_run.max(2) + 1);
    format!(
        "<!-- region: {name} sha256:{sha} src:{file} -->\n\
         *`{name}`* from `{file}`, sha256 `{short}…`\n\
         {fence}rust\n{text}{fence}\n\
         <!-- endregion: {name} -->\n",
        name = region.name,
        file = region.file,
        short = &sha[..12],
        text = region.text,
    )
}

/// One markdown file of the docs: its path relative to the workspace root (with `/`
/// separators), and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Doc {
    pub path: String,
    pub text: String,
}

impl Doc {
    pub fn new(path: impl Into<String>, text: impl Into<String>) -> Self {
        Doc { path: path.into(), text: text.into() }
    }
}

/// The docs' files, relative to `root`: `README.md`, then every `docs/*.md` by name.
pub fn doc_paths(root: &Path) -> Result<Vec<String>, String> {
    let mut paths = vec![README.to_string()];
    let dir = root.join(DOCS_DIR);
    let entries = fs::read_dir(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut chapters = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| format!("{}: {e}", dir.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let is_file = entry.file_type().map_err(|e| format!("{}: {e}", entry.path().display()))?.is_file();
        if is_file && name.ends_with(".md") {
            chapters.push(format!("{DOCS_DIR}/{name}"));
        }
    }
    chapters.sort();
    paths.extend(chapters);
    Ok(paths)
}

/// Every file of [`doc_paths`], read.
pub fn read_docs(root: &Path) -> Result<Vec<Doc>, String> {
    doc_paths(root)?
        .into_iter()
        .map(|path| {
            let text = fs::read_to_string(root.join(&path)).map_err(|e| format!("{path}: {e}"))?;
            Ok(Doc { path, text })
        })
        .collect()
}

/// One panel block found in a doc: its region's name, its lines (0-based, inclusive,
/// markers included), and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Panel {
    pub name: String,
    pub first_line: usize,
    pub last_line: usize,
    pub text: String,
    /// The `sha256:` and `src:` fields of its opening marker, where present.
    pub sha256: Option<String>,
    pub src: Option<String>,
}

/// The panel blocks of `text` (the file `file`, named in messages): from
/// `<!-- region: NAME ... -->` to `<!-- endregion: NAME -->`. The opening marker may
/// carry nothing but the name (a panel not rendered yet).
pub fn parse_panels(file: &str, text: &str) -> Result<Vec<Panel>, String> {
    let mut panels = Vec::new();
    let mut open: Option<Panel> = None;
    for (index, line) in text.split_inclusive('\n').enumerate() {
        if let Some(fields) = marker(line, "<!-- region:", "-->") {
            let mut words = fields.split_whitespace();
            let name = words.next().unwrap_or_default().to_string();
            if let Some(outer) = &open {
                return Err(format!("{file}:{}: panel `{name}` opens inside panel `{}`", index + 1, outer.name));
            }
            let (mut sha256, mut src) = (None, None);
            for word in words {
                if let Some(v) = word.strip_prefix("sha256:") {
                    sha256 = Some(v.to_string());
                } else if let Some(v) = word.strip_prefix("src:") {
                    src = Some(v.to_string());
                }
            }
            open = Some(Panel { name, first_line: index, last_line: index, text: line.to_string(), sha256, src });
        } else if let Some(name) = marker(line, "<!-- endregion:", "-->") {
            let Some(mut panel) = open.take() else {
                return Err(format!("{file}:{}: `endregion: {name}` without a panel open", index + 1));
            };
            if panel.name != name {
                return Err(format!("{file}:{}: `endregion: {name}` closes panel `{}`", index + 1, panel.name));
            }
            panel.last_line = index;
            panel.text.push_str(line);
            panels.push(panel);
        } else if let Some(panel) = &mut open {
            panel.text.push_str(line);
        }
    }
    if let Some(panel) = open {
        return Err(format!("{file}:{}: panel `{}` is never closed", panel.first_line + 1, panel.name));
    }
    Ok(panels)
}

/// The code between the first fence and its closing fence in a panel's text.
fn panel_code(panel_text: &str) -> Option<String> {
    let mut lines = panel_text.split_inclusive('\n');
    let fence = lines.by_ref().find_map(|l| {
        let t = l.trim_end();
        let ticks = t.len() - t.trim_start_matches('`').len();
        (ticks >= 3).then(|| t[..ticks].to_string())
    })?;
    let mut code = String::new();
    for line in lines {
        if line.trim_end() == fence {
            return Some(code);
        }
        code.push_str(line);
    }
    None
}

/// Why a panel of `file` differs from what rendering its region would write.
fn diagnose(file: &str, panel: &Panel, region: &Region) -> String {
    let place = format!("its region in {}:{}-{}", region.file, region.first_line, region.last_line);
    let mut why = Vec::new();
    match panel_code(&panel.text) {
        None => why.push("it holds no complete fenced code block".to_string()),
        Some(code) if code != region.text => {
            let (doc, source): (Vec<_>, Vec<_>) = (code.lines().collect(), region.text.lines().collect());
            let at = doc.iter().zip(&source).position(|(a, b)| a != b).unwrap_or(doc.len().min(source.len()));
            let show = |lines: &[&str]| lines.get(at).map_or("(nothing)".to_string(), |l| format!("`{}`", l.trim()));
            why.push(format!(
                "its code differs from the source at line {} of the region ({file}: {}; source: {})",
                at + 1,
                show(&doc),
                show(&source)
            ));
        }
        Some(_) => {}
    }
    let sha = region.sha256();
    match &panel.sha256 {
        Some(s) if *s == sha => {}
        Some(s) => why.push(format!("its sha256 is {s}, the region's is {sha}")),
        None => why.push(format!("it has no sha256 (the region's is {sha})")),
    }
    match &panel.src {
        Some(s) if *s == region.file => {}
        Some(s) => why.push(format!("it says src:{s}, the region is in {}", region.file)),
        None => why.push(format!("it has no src: (the region is in {})", region.file)),
    }
    if why.is_empty() {
        why.push("its caption or layout differs from the rendered panel".to_string());
    }
    format!(
        "{file}:{}: the panel of region `{}` differs from {place}: {}. Re-render the panels: {RENDER_COMMAND}",
        panel.first_line + 1,
        region.name,
        why.join("; ")
    )
}

/// Every way the panels of `docs` differ from `regions`, one message per problem, each
/// naming its file, line and region and how to re-render: a panel that is not its
/// region's rendering, a panel naming no region, a region's second panel (in the same
/// file or another), and a region with no panel in any of the files. Empty when the
/// docs match the code.
pub fn check_docs(docs: &[Doc], regions: &[Region]) -> Vec<String> {
    let mut problems = Vec::new();
    let mut all: Vec<(&str, Panel)> = Vec::new();
    for doc in docs {
        match parse_panels(&doc.path, &doc.text) {
            Ok(panels) => all.extend(panels.into_iter().map(|p| (doc.path.as_str(), p))),
            Err(e) => problems.push(e),
        }
    }
    if !problems.is_empty() {
        return problems; // a file's panels are unknown: "no panel for region" would mislead
    }
    let known: Vec<&str> = regions.iter().map(|r| r.name.as_str()).collect();
    for (i, (file, panel)) in all.iter().enumerate() {
        if let Some((first_file, first)) = all[..i].iter().find(|(_, p)| p.name == panel.name) {
            problems.push(format!(
                "{file}:{}: region `{}` has a second panel (one panel per region; the first is at {first_file}:{})",
                panel.first_line + 1,
                panel.name,
                first.first_line + 1
            ));
            continue;
        }
        match regions.iter().find(|r| r.name == panel.name) {
            None => problems.push(format!(
                "{file}:{}: the panel `{}` names no region in the source (marked regions: {})",
                panel.first_line + 1,
                panel.name,
                known.join(", ")
            )),
            Some(region) if panel.text != render_panel(region) => problems.push(diagnose(file, panel, region)),
            Some(_) => {}
        }
    }
    let files: Vec<&str> = docs.iter().map(|d| d.path.as_str()).collect();
    for region in regions {
        if !all.iter().any(|(_, p)| p.name == region.name) {
            problems.push(format!(
                "no panel for region `{}` ({}:{}-{}) in any of {}: add the two lines `<!-- region: {} -->` and \
                 `<!-- endregion: {} -->` where it belongs (by default under `# The code, by region` in \
                 {CODE_CHAPTER}), then run: {RENDER_COMMAND}",
                region.name,
                region.file,
                region.first_line,
                region.last_line,
                files.join(", "),
                region.name,
                region.name
            ));
        }
    }
    problems
}

/// `text` (the file `file`) with every panel re-rendered from its region; everything
/// outside the panels is kept byte for byte. A panel naming no region is an error.
pub fn render_doc(file: &str, text: &str, regions: &[Region]) -> Result<String, String> {
    let panels = parse_panels(file, text)?;
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let mut out = String::with_capacity(text.len());
    let mut next = 0;
    for panel in &panels {
        let region = regions.iter().find(|r| r.name == panel.name).ok_or_else(|| {
            format!("{file}:{}: the panel `{}` names no region in the source", panel.first_line + 1, panel.name)
        })?;
        out.push_str(&lines[next..panel.first_line].concat());
        out.push_str(&render_panel(region));
        next = panel.last_line + 1;
    }
    out.push_str(&lines[next..].concat());
    Ok(out)
}

/// Every doc with its panels re-rendered ([`render_doc`]), in the same order.
pub fn render_docs(docs: &[Doc], regions: &[Region]) -> Result<Vec<Doc>, String> {
    docs.iter().map(|d| Ok(Doc::new(d.path.clone(), render_doc(&d.path, &d.text, regions)?))).collect()
}

/// [`check_docs`] on one file, `README.md`.
pub fn check_readme(readme: &str, regions: &[Region]) -> Vec<String> {
    check_docs(&[Doc::new(README, readme)], regions)
}

/// [`render_doc`] on one file, `README.md`.
pub fn render_readme(readme: &str, regions: &[Region]) -> Result<String, String> {
    render_doc(README, readme, regions)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regions::tests::regions;
    use crate::regions::{parse_regions, sha256_hex};

    #[test]
    fn a_rendered_readme_checks_clean_and_renders_to_itself() {
        let readme = "# T\n\nprose\n<!-- region: alpha -->\n<!-- endregion: alpha -->\nmid\n<!-- region: beta -->\nstale\n<!-- endregion: beta -->\nend\n";
        let r = regions();
        assert_eq!(check_readme(readme, &r).len(), 2, "two unrendered panels");
        let rendered = render_readme(readme, &r).unwrap();
        assert!(rendered.starts_with("# T\n\nprose\n<!-- region: alpha sha256:"));
        assert!(rendered.contains("```rust\nfn a() {}\n\nfn b() {}\n```\n<!-- endregion: alpha -->\nmid\n"));
        assert!(rendered.ends_with("<!-- endregion: beta -->\nend\n"));
        assert!(!rendered.contains("stale"));
        assert_eq!(check_readme(&rendered, &r), Vec::<String>::new());
        assert_eq!(render_readme(&rendered, &r).unwrap(), rendered);
    }

    #[test]
    fn drift_is_reported_by_region_name_with_the_render_command() {
        let r = regions();
        let rendered = render_readme("<!-- region: alpha -->\n<!-- endregion: alpha -->\n", &r[..1]).unwrap();

        // the README's code edited by hand
        let edited = rendered.replace("fn b() {}", "fn b() { 1 }");
        let problems = check_readme(&edited, &r[..1]);
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert!(problems[0].contains("region `alpha`"), "{}", problems[0]);
        assert!(problems[0].contains("at line 3 of the region"), "{}", problems[0]);
        assert!(problems[0].contains(RENDER_COMMAND), "{}", problems[0]);

        // the source edited without re-rendering: code and fingerprint are both stale
        let mut changed = r[..1].to_vec();
        changed[0].text = changed[0].text.replace("fn a()", "fn a2()");
        let problems = check_readme(&rendered, &changed);
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert!(problems[0].contains("region `alpha`") && problems[0].contains("sha256"), "{}", problems[0]);

        // a fingerprint edited by hand
        let sha = r[0].sha256();
        let forged = rendered.replacen(&sha, &sha256_hex("forged"), 1);
        let problems = check_readme(&forged, &r[..1]);
        assert!(problems.len() == 1 && problems[0].contains("its sha256 is"), "{problems:?}");

        // a region without a panel, and a panel without a region
        let problems = check_readme(&rendered, &r);
        assert!(problems.len() == 1 && problems[0].contains("no panel for region `beta`"), "{problems:?}");
        let problems = check_readme(&rendered, &r[1..]);
        assert!(problems.iter().any(|p| p.contains("the panel `alpha` names no region")), "{problems:?}");
        assert!(render_readme(&rendered, &r[1..]).is_err());
    }

    #[test]
    fn a_fence_inside_the_code_gets_a_longer_fence() {
        let r = parse_regions("a.rs", "// region: doc\n/// ```\n/// x\n/// ```\n// endregion: doc\n").unwrap();
        let panel = render_panel(&r[0]);
        assert!(panel.contains("\n````rust\n"), "{panel}");
        let readme = render_readme("<!-- region: doc -->\n<!-- endregion: doc -->\n", &r).unwrap();
        assert_eq!(check_readme(&readme, &r), Vec::<String>::new());
    }

    #[test]
    fn panels_may_live_in_any_doc_one_per_region() {
        let r = regions();
        let readme = Doc::new(README, "# T\n<!-- region: alpha -->\n<!-- endregion: alpha -->\n");
        let code = Doc::new(CODE_CHAPTER, "# Code\n\n<!-- region: beta -->\n<!-- endregion: beta -->\nend\n");
        let docs = render_docs(&[readme.clone(), code.clone()], &r).unwrap();
        assert!(docs[0].text.contains("fn a() {}") && !docs[0].text.contains("let y"));
        assert!(docs[1].text.contains("let y = 1;") && docs[1].text.ends_with("<!-- endregion: beta -->\nend\n"));
        assert_eq!(check_docs(&docs, &r), Vec::<String>::new());
        assert_eq!(render_docs(&docs, &r).unwrap(), docs);

        // the unrendered chapter is reported by its own name and line
        let problems = check_docs(&[docs[0].clone(), code.clone()], &r);
        assert!(
            problems.len() == 1 && problems[0].starts_with("docs/code.md:3: the panel of region `beta`"),
            "{problems:?}"
        );

        // a second panel in another file, naming where the first is
        let twice = Doc::new("docs/other.md", docs[0].text.clone());
        let problems = check_docs(&[docs[0].clone(), docs[1].clone(), twice], &r);
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert!(problems[0].starts_with("docs/other.md:2: region `alpha` has a second panel"), "{}", problems[0]);
        assert!(problems[0].contains("the first is at README.md:2"), "{}", problems[0]);

        // a region with a panel in no file
        let problems = check_docs(&docs[..1], &r);
        assert!(problems.len() == 1 && problems[0].contains("no panel for region `beta`"), "{problems:?}");
        assert!(problems[0].contains(CODE_CHAPTER) && problems[0].contains(RENDER_COMMAND), "{}", problems[0]);

        // a malformed file is named, and its unknown panels are not reported missing
        let broken = Doc::new("docs/broken.md", "x\n<!-- region: beta -->\n");
        let problems = check_docs(&[docs[0].clone(), broken], &r);
        assert_eq!(problems, vec!["docs/broken.md:2: panel `beta` is never closed".to_string()]);
        assert!(render_doc("docs/x.md", "<!-- region: gamma -->\n<!-- endregion: gamma -->\n", &r)
            .unwrap_err()
            .starts_with("docs/x.md:1: the panel `gamma` names no region"));
    }
}
