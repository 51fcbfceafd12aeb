//! The regions of the source that the docs show: the lines between two marker comments
//! of one `.rs` file, found workspace-wide, and their sha256 fingerprints.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;

use sha2::{Digest, Sha256};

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

/// The trimmed text between `open` and `close` when `line`, trimmed, is exactly such a
/// marker (a region's comment here, a panel's HTML comment in the docs).
pub(crate) fn marker<'a>(line: &'a str, open: &str, close: &str) -> Option<&'a str> {
    line.trim().strip_prefix(open)?.strip_suffix(close).map(str::trim)
}

pub(crate) fn valid_name(name: &str) -> bool {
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

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) const SOURCE: &str = "use x;\n// region: alpha\nfn a() {}\n\nfn b() {}\n// endregion: alpha\nfn c() {}\n    // region: beta\n    let y = 1;\n    // endregion: beta\n";

    pub(crate) fn regions() -> Vec<Region> {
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
}
