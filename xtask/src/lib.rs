//! Docs that cannot drift from the code: the source regions the docs show, their
//! sha256 fingerprints, and the code panels rendered from them into the README and the
//! book in `docs/`; and the docs' relative links, which must resolve.
//!
//! A region is the run of lines between two comment lines of one `.rs` file:
//!
//! ```text
//! // region: planner
//! ...the code the docs show...
//! // endregion: planner
//! ```
//!
//! Its text is those lines exactly (each with its newline, markers excluded), and its
//! fingerprint is the sha256 of that text. A panel, in `README.md` or any `docs/*.md`
//! (one panel per region across all of them), is the block
//!
//! ````text
//! <!-- region: planner sha256:<64 hex> src:mpc-core/src/planner.rs -->
//! *`planner`* from `mpc-core/src/planner.rs`, sha256 `<first 12 hex>…`
//! ```rust
//! ...the region's text...
//! ```
//! <!-- endregion: planner -->
//! ````
//!
//! [`render_docs`] rewrites every such block from the source; [`check_docs`] lists
//! every block that differs from what rendering would write, naming its file, line and
//! region, and every region with no panel in any file. [`check_links`] lists every
//! relative link of the docs that names no file, or no heading of a markdown file.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;

use sha2::{Digest, Sha256};

/// The command that re-renders the docs' panels, quoted in every drift message.
pub const RENDER_COMMAND: &str = "cargo run -p xtask -- render";

/// The front door, relative to the workspace root: one of the files panels may live in.
pub const README: &str = "README.md";

/// The book's folder, relative to the workspace root: its `*.md` files (not those of
/// subfolders) may hold panels too.
pub const DOCS_DIR: &str = "docs";

/// The chapter where a new region's panel goes by default.
pub const CODE_CHAPTER: &str = "docs/code.md";

/// Directories never searched for regions: build output, and this tool (its tests hold
/// sample markers).
const SKIP_DIRS: &[&str] = &["target", "xtask"];

/// One marked region of the source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Region {
    pub name: String,
    /// The file, relative to the workspace root, with `/` separators.
    pub file: String,
    /// First and last line of the region's text, 1-based, inclusive (markers excluded).
    pub first_line: usize,
    pub last_line: usize,
    /// The lines between the markers, exactly, each with its newline.
    pub text: String,
}

impl Region {
    /// The sha256 of the region's text, lower-case hex.
    pub fn sha256(&self) -> String {
        sha256_hex(&self.text)
    }
}

/// The sha256 of `text`'s UTF-8 bytes, lower-case hex (64 characters).
pub fn sha256_hex(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    let mut hex = String::with_capacity(64);
    for byte in digest {
        write!(hex, "{byte:02x}").expect("writing to a String cannot fail");
    }
    hex
}

/// The workspace root: the parent of this crate's directory. Cargo names that directory
/// at run time too (`cargo run`, `cargo test`), and that one wins: a target directory
/// shared with another checkout can hold this crate built there, its compile-time path
/// that checkout's.
pub fn workspace_root() -> &'static Path {
    static ROOT: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    ROOT.get_or_init(|| {
        let built = || std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let dir = std::env::var_os("CARGO_MANIFEST_DIR").map_or_else(built, std::path::PathBuf::from);
        dir.parent().expect("xtask/ lives in the workspace root").to_path_buf()
    })
}

fn marker<'a>(line: &'a str, open: &str, close: &str) -> Option<&'a str> {
    line.trim().strip_prefix(open)?.strip_suffix(close).map(str::trim)
}

fn valid_name(name: &str) -> bool {
    !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

/// The regions marked in one source file (`file` is only used in messages and in the
/// regions it returns). Markers must be whole comment lines, regions may not nest, and
/// every region must be closed, by name, in the same file.
pub fn parse_regions(file: &str, source: &str) -> Result<Vec<Region>, String> {
    let mut regions = Vec::new();
    let mut open: Option<(String, usize, String)> = None; // (name, marker line, text so far)
    for (index, line) in source.split_inclusive('\n').enumerate() {
        let number = index + 1;
        if let Some(name) = marker(line, "// region:", "") {
            if !valid_name(name) {
                return Err(format!("{file}:{number}: bad region name `{name}` (letters, digits, `_`, `-`)"));
            }
            if let Some((outer, at, _)) = &open {
                return Err(format!("{file}:{number}: region `{name}` opens inside region `{outer}` (opened at line {at}); regions do not nest"));
            }
            open = Some((name.to_string(), number, String::new()));
        } else if let Some(name) = marker(line, "// endregion:", "") {
            match open.take() {
                Some((opened, at, text)) if opened == name => {
                    if text.is_empty() {
                        return Err(format!("{file}:{at}: region `{name}` is empty"));
                    }
                    regions.push(Region {
                        name: opened,
                        file: file.to_string(),
                        first_line: at + 1,
                        last_line: number - 1,
                        text,
                    });
                }
                Some((opened, at, _)) => {
                    return Err(format!(
                        "{file}:{number}: `endregion: {name}` closes region `{opened}` (opened at line {at})"
                    ));
                }
                None => return Err(format!("{file}:{number}: `endregion: {name}` without a region open")),
            }
        } else if let Some((_, _, text)) = &mut open {
            text.push_str(line);
        }
    }
    if let Some((name, at, _)) = open {
        return Err(format!("{file}:{at}: region `{name}` is never closed in this file (a region spans one file)"));
    }
    Ok(regions)
}

fn rust_files(root: &Path, dir: &Path, files: &mut Vec<String>) -> Result<(), String> {
    let entries = fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for entry in entries {
        let entry = entry.map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        let kind = entry.file_type().map_err(|e| format!("{}: {e}", path.display()))?;
        if kind.is_dir() {
            let top_level_skip = dir == root && SKIP_DIRS.contains(&name.as_str());
            if !name.starts_with('.') && !top_level_skip && name != "target" {
                rust_files(root, &path, files)?;
            }
        } else if kind.is_file() && name.ends_with(".rs") {
            let relative = path.strip_prefix(root).expect("walked from root");
            let parts: Vec<_> = relative.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
            files.push(parts.join("/"));
        }
    }
    Ok(())
}

/// Every region marked in the `.rs` files under `root` (hidden directories, `target`
/// and `xtask/` excepted), by file then line. Region names are unique workspace-wide.
pub fn find_regions(root: &Path) -> Result<Vec<Region>, String> {
    let mut files = Vec::new();
    rust_files(root, root, &mut files)?;
    files.sort();
    let mut regions: Vec<Region> = Vec::new();
    for file in files {
        let source = fs::read_to_string(root.join(&file)).map_err(|e| format!("{file}: {e}"))?;
        for region in parse_regions(&file, &source)? {
            if let Some(first) = regions.iter().find(|r| r.name == region.name) {
                return Err(format!(
                    "region `{}` is marked twice: {}:{} and {}:{}",
                    region.name, first.file, first.first_line, region.file, region.first_line
                ));
            }
            regions.push(region);
        }
    }
    Ok(regions)
}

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

/// `text` with fenced code blocks and inline code spans blanked out (each character
/// but a newline becomes a space), so that line numbers and columns are kept and no
/// link or heading is seen inside code. A code span ends where its paragraph does.
fn blank_code(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut fence: Option<(char, usize)> = None; // the open fence's character and length
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim_start();
        let fence_char = trimmed.chars().next().filter(|c| *c == '`' || *c == '~');
        let run = fence_char.map_or(0, |c| trimmed.len() - trimmed.trim_start_matches(c).len());
        let blank = |s: &str| s.chars().map(|c| if c == '\n' { '\n' } else { ' ' }).collect::<String>();
        match fence {
            Some((c, len)) => {
                if fence_char == Some(c) && run >= len && trimmed[run..].trim().is_empty() {
                    fence = None;
                }
                out.push_str(&blank(line));
            }
            None if run >= 3 => {
                fence = Some((fence_char.expect("a run of fence characters"), run));
                out.push_str(&blank(line));
            }
            None => out.push_str(line),
        }
    }
    // inline code: a run of backticks opens a span that the next run of the same length
    // closes, within one paragraph (a blank line ends an unclosed one: it was literal)
    let mut result = String::with_capacity(out.len());
    for paragraph in out.split_inclusive("\n\n") {
        let chars: Vec<char> = paragraph.chars().collect();
        let mut blanked = chars.clone();
        let mut i = 0;
        while i < chars.len() {
            if chars[i] != '`' {
                i += 1;
                continue;
            }
            let run = chars[i..].iter().take_while(|c| **c == '`').count();
            let mut j = i + run;
            let mut close = None;
            while j < chars.len() {
                if chars[j] == '`' {
                    let other = chars[j..].iter().take_while(|c| **c == '`').count();
                    if other == run {
                        close = Some(j);
                        break;
                    }
                    j += other;
                } else {
                    j += 1;
                }
            }
            match close {
                Some(j) => {
                    for c in &mut blanked[i..j + run] {
                        if *c != '\n' {
                            *c = ' ';
                        }
                    }
                    i = j + run;
                }
                None => i += run,
            }
        }
        result.extend(blanked);
    }
    result
}

/// GitHub's anchor for a heading: its text as rendered (links keep their text, code and
/// emphasis marks go), lower-case, every character but letters, digits, `-`, `_` and
/// spaces dropped, and spaces turned to `-`.
pub fn slug(heading: &str) -> String {
    let mut rendered = String::with_capacity(heading.len());
    let mut rest = heading;
    // `[text](target)` renders as `text`
    while let Some(open) = rest.find('[') {
        let Some(close) = rest[open..].find("](").map(|c| open + c) else { break };
        let Some(end) = rest[close..].find(')').map(|e| close + e) else { break };
        rendered.push_str(&rest[..open]);
        rendered.push_str(&rest[open + 1..close]);
        rest = &rest[end + 1..];
    }
    rendered.push_str(rest);
    rendered
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of `markdown`'s ATX headings (`#` to `######`, outside code), in order,
/// a repeated one numbered as GitHub numbers it (`name`, `name-1`, `name-2`, ...).
pub fn anchors(markdown: &str) -> Vec<String> {
    let mut anchors: Vec<String> = Vec::new();
    for line in blank_code(markdown).lines() {
        let trimmed = line.trim_start();
        let hashes = trimmed.len() - trimmed.trim_start_matches('#').len();
        if !(1..=6).contains(&hashes) || !(trimmed[hashes..].is_empty() || trimmed[hashes..].starts_with(' ')) {
            continue;
        }
        let text = trimmed[hashes..].trim().trim_end_matches('#').trim_end();
        let base = slug(text);
        let mut anchor = base.clone();
        let mut n = 0;
        while anchors.contains(&anchor) {
            n += 1;
            anchor = format!("{base}-{n}");
        }
        anchors.push(anchor);
    }
    anchors
}

/// The targets of `markdown`'s inline links and images, `[text](target)` and
/// `![alt](target "title")` outside code, each with its 1-based line.
pub fn links(markdown: &str) -> Vec<(usize, String)> {
    let mut found = Vec::new();
    for (index, line) in blank_code(markdown).lines().enumerate() {
        let mut rest = line;
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let end = after.find(')').unwrap_or(after.len());
            let inner = after[..end].trim();
            let target = inner.split_whitespace().next().unwrap_or_default();
            let target = target.strip_prefix('<').and_then(|t| t.strip_suffix('>')).unwrap_or(target);
            found.push((index + 1, target.to_string()));
            rest = &after[end..];
        }
    }
    found
}

/// `path` (relative to the workspace root, `/` separators) with `.` and `..` resolved;
/// `None` where it climbs out of the root.
fn normalise(path: &str) -> Option<String> {
    let mut parts: Vec<&str> = Vec::new();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            part => parts.push(part),
        }
    }
    Some(parts.join("/"))
}

/// Every relative link of `docs` (files relative to `root`) that does not resolve, one
/// message each, naming the file and line: a target that names no file or folder (from
/// the linking file's folder), or an `#anchor` that names no heading of the markdown
/// file it points into (the file itself where the link is only `#anchor`). Links with a
/// scheme (`http:`, `https:`, `mailto:`) are not checked. A linked markdown file is read
/// from `docs` where it is one of them, else from disk.
pub fn check_links(root: &Path, docs: &[Doc]) -> Vec<String> {
    let mut problems = Vec::new();
    for doc in docs {
        let folder = doc.path.rsplit_once('/').map_or("", |(folder, _)| folder);
        for (line, target) in links(&doc.text) {
            let lower = target.to_ascii_lowercase();
            if ["http://", "https://", "mailto:"].iter().any(|s| lower.starts_with(s)) {
                continue;
            }
            let (path, anchor) = match target.split_once('#') {
                Some((path, anchor)) => (path, Some(anchor)),
                None => (target.as_str(), None),
            };
            let place = format!("{}:{line}: the link `{target}`", doc.path);
            let resolved = if path.is_empty() {
                doc.path.clone()
            } else {
                let joined = if folder.is_empty() { path.to_string() } else { format!("{folder}/{path}") };
                match normalise(&joined) {
                    Some(resolved) => resolved,
                    None => {
                        problems.push(format!("{place} climbs out of the repository"));
                        continue;
                    }
                }
            };
            if path.is_empty() && anchor.is_none() {
                problems.push(format!("{place} is empty"));
                continue;
            }
            if !root.join(&resolved).exists() && !docs.iter().any(|d| d.path == resolved) {
                problems.push(format!("{place} names no file: {resolved} does not exist"));
                continue;
            }
            let Some(anchor) = anchor else { continue };
            if !resolved.ends_with(".md") {
                continue; // an anchor into source or an image: GitHub's own, not checked
            }
            let text = match docs.iter().find(|d| d.path == resolved) {
                Some(d) => d.text.clone(),
                None => match fs::read_to_string(root.join(&resolved)) {
                    Ok(text) => text,
                    Err(e) => {
                        problems.push(format!("{place}: cannot read {resolved}: {e}"));
                        continue;
                    }
                },
            };
            if !anchors(&text).iter().any(|a| a == anchor) {
                problems.push(format!("{place} names no heading of {resolved}: no heading has the anchor `#{anchor}`"));
            }
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    const SOURCE: &str = "use x;\n// region: alpha\nfn a() {}\n\nfn b() {}\n// endregion: alpha\nfn c() {}\n    // region: beta\n    let y = 1;\n    // endregion: beta\n";

    fn regions() -> Vec<Region> {
        parse_regions("src/demo.rs", SOURCE).unwrap()
    }

    #[test]
    fn regions_are_the_lines_between_their_markers() {
        let r = regions();
        assert_eq!(r.len(), 2);
        assert_eq!((r[0].name.as_str(), r[0].first_line, r[0].last_line), ("alpha", 3, 5));
        assert_eq!(r[0].text, "fn a() {}\n\nfn b() {}\n");
        assert_eq!((r[1].name.as_str(), r[1].text.as_str()), ("beta", "    let y = 1;\n"));
        assert_eq!(r[1].file, "src/demo.rs");
    }

    #[test]
    fn sha256_is_the_standard_one() {
        // FIPS 180-2 test vectors
        assert_eq!(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
        assert_eq!(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        assert_eq!(regions()[0].sha256(), sha256_hex("fn a() {}\n\nfn b() {}\n"));
    }

    #[test]
    fn malformed_markers_are_errors_naming_file_line_and_region() {
        for (source, needle) in [
            ("// region: a\nx\n", "src/demo.rs:1: region `a` is never closed"),
            ("// region: a\n// region: b\n", "src/demo.rs:2: region `b` opens inside region `a`"),
            ("// region: a\nx\n// endregion: b\n", "src/demo.rs:3: `endregion: b` closes region `a`"),
            ("x\n// endregion: a\n", "src/demo.rs:2: `endregion: a` without a region open"),
            ("// region: a\n// endregion: a\n", "region `a` is empty"),
            ("// region: a b\nx\n// endregion: a b\n", "bad region name `a b`"),
        ] {
            let err = parse_regions("src/demo.rs", source).unwrap_err();
            assert!(err.contains(needle), "{err:?} should contain {needle:?}");
        }
    }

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

    #[test]
    fn slugs_follow_githubs_rule() {
        for (heading, anchor) in [
            ("Set up and run (fresh Debian 12)", "set-up-and-run-fresh-debian-12"),
            (
                "The MuJoCo you have: 2.2.2, 3.17 and 4.0 from one source",
                "the-mujoco-you-have-222-317-and-40-from-one-source",
            ),
            (
                "Attacking the ceiling: plan over what you don't know, or learn it while you act",
                "attacking-the-ceiling-plan-over-what-you-dont-know-or-learn-it-while-you-act",
            ),
            ("The code, by region", "the-code-by-region"),
            ("`mpc serve`: a_b  c-d", "mpc-serve-a_b--c-d"),
            ("See [the book](docs/README.md)", "see-the-book"),
        ] {
            assert_eq!(slug(heading), anchor, "{heading}");
        }
        let md = "# A\n## A\n```\n# not a heading\n```\n#not either\n### B ###\n## A\n";
        assert_eq!(anchors(md), ["a", "a-1", "b", "a-2"]);
    }

    #[test]
    fn links_outside_code_are_found_with_their_lines() {
        let md = "see [a](x.md#h) and ![i](p.svg \"title\")\n`[no](code.md)` ``[no](a `b` c)``\n\n```\n[no](fence.md)\n```\n[multi `line\nspan` text](y.md) [b](<z.md>)\n";
        assert_eq!(
            links(md),
            [(1, "x.md#h".to_string()), (1, "p.svg".to_string()), (8, "y.md".to_string()), (8, "z.md".to_string())]
        );
        // an unclosed backtick is literal: the paragraph's links are still seen
        assert_eq!(links("a ` b [c](d.md)\n\n[e](f.md)\n"), [(1, "d.md".to_string()), (3, "f.md".to_string())]);
    }

    #[test]
    fn paths_resolve_relative_to_the_linking_file() {
        assert_eq!(normalise("docs/../README.md").as_deref(), Some("README.md"));
        assert_eq!(normalise("docs/./poster.svg").as_deref(), Some("docs/poster.svg"));
        assert_eq!(normalise("docs/../../x"), None);
    }
}
