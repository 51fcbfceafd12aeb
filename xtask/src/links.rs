//! The docs' relative links, which must resolve: every link and image of `README.md`
//! and `docs/*.md` names a file of the repository, and an `#anchor` into a markdown
//! file names one of its headings. The markdown is read by `pulldown-cmark`, as GitHub
//! reads it (CommonMark with GitHub's tables), so nothing inside code is taken for a
//! link or a heading.

use std::collections::HashMap;
use std::fs;
use std::path::Path;

use pulldown_cmark::{Event, LinkType, Options, Parser, Tag, TagEnd};

use crate::panels::Doc;

/// The markdown events of `text`, each with its byte range, as GitHub renders it.
fn events(text: &str) -> impl Iterator<Item = (Event<'_>, std::ops::Range<usize>)> {
    let options = Options::ENABLE_TABLES | Options::ENABLE_STRIKETHROUGH | Options::ENABLE_TASKLISTS;
    Parser::new_ext(text, options).into_offset_iter()
}

/// GitHub's anchor for a heading whose rendered text is `text` (links keep their text,
/// code and emphasis marks are gone): lower-case, every character but letters, digits,
/// `-`, `_` and spaces dropped, and spaces turned to `-`.
pub fn slug(text: &str) -> String {
    text.trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of `markdown`'s headings, in order, a repeated one numbered as GitHub
/// numbers it (`name`, `name-1`, `name-2`, ...).
pub fn anchors(markdown: &str) -> Vec<String> {
    let mut anchors: Vec<String> = Vec::new();
    let mut heading: Option<String> = None; // the rendered text of the heading open
    for (event, _) in events(markdown) {
        match event {
            Event::Start(Tag::Heading { .. }) => heading = Some(String::new()),
            Event::Text(text) | Event::Code(text) => heading.iter_mut().for_each(|h| h.push_str(&text)),
            Event::End(TagEnd::Heading(_)) => {
                let base = slug(&heading.take().unwrap_or_default());
                let mut anchor = base.clone();
                let mut n = 0;
                while anchors.contains(&anchor) {
                    n += 1;
                    anchor = format!("{base}-{n}");
                }
                anchors.push(anchor);
            }
            _ => {}
        }
    }
    anchors
}

/// The targets of `markdown`'s links and images (inline or by reference; not e-mail
/// autolinks), each with the 1-based line where it starts.
pub fn links(markdown: &str) -> Vec<(usize, String)> {
    let line_of = |offset: usize| markdown[..offset].matches('\n').count() + 1;
    events(markdown)
        .filter_map(|(event, range)| match event {
            Event::Start(Tag::Link { link_type: LinkType::Email, .. }) => None,
            Event::Start(Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. }) => {
                Some((line_of(range.start), dest_url.to_string()))
            }
            _ => None,
        })
        .collect()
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
    // each linked markdown file's anchors, read and parsed once however many links name it
    let mut headings: HashMap<String, Result<Vec<String>, String>> = HashMap::new();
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
            let known =
                headings.entry(resolved.clone()).or_insert_with(|| match docs.iter().find(|d| d.path == resolved) {
                    Some(d) => Ok(anchors(&d.text)),
                    None => {
                        fs::read_to_string(root.join(&resolved)).map(|text| anchors(&text)).map_err(|e| e.to_string())
                    }
                });
            match known {
                Err(e) => problems.push(format!("{place}: cannot read {resolved}: {e}")),
                Ok(known) if !known.iter().any(|a| a == anchor) => problems
                    .push(format!("{place} names no heading of {resolved}: no heading has the anchor `#{anchor}`")),
                Ok(_) => {}
            }
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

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
            ("*Emphasis* and **strong**", "emphasis-and-strong"),
        ] {
            assert_eq!(anchors(&format!("## {heading}\n")), [anchor], "{heading}");
        }
        let md = "# A\n## A\n```\n# not a heading\n```\n#not either\n### B ###\n## A\nC\n-\n";
        assert_eq!(anchors(md), ["a", "a-1", "b", "a-2", "c"]);
    }

    #[test]
    fn links_outside_code_are_found_with_their_lines() {
        let md = "see [a](x.md#h) and ![i](p.svg \"title\")\n`[no](code.md)` ``[no](a `b` c)``\n\n```\n[no](fence.md)\n```\n[multi `line\nspan` text](y.md) [b](<z.md>)\n\n    [no](indented.md)\n\n[by reference][r] <me@example.org>\n\n[r]: w.md\n";
        assert_eq!(
            links(md),
            [
                (1, "x.md#h".to_string()),
                (1, "p.svg".to_string()),
                (7, "y.md".to_string()),
                (8, "z.md".to_string()),
                (12, "w.md".to_string())
            ]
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
