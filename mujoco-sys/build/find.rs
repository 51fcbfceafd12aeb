//! Which MuJoCo to bind: where its headers and library are, and which version they are.
//!
//! Shared by the build script and by this crate's unit tests (std only). The order:
//!
//! 1. `MUJOCO_INCLUDE_DIR` (holding `mujoco/mujoco.h`) and `MUJOCO_LIB_DIR` (holding the
//!    library), each on its own;
//! 2. `MUJOCO_DIR`, a folder with `include/mujoco/mujoco.h` and the library, which is
//!    what the `mujoco/` folder of an unpacked `mujoco` (3.x) or `mujoco-core` (4.x)
//!    wheel is;
//! 3. Debian's `libmujoco-dev`: `/usr/include` and the system library folders.
//!
//! The version comes from `mjVERSION_HEADER` in the header; the library must be
//! `libmujoco.so.MAJOR.MINOR.PATCH` of that same version, or a `libmujoco.so` (Debian's
//! links to its versioned file, which is checked the same way).

use std::fmt;
use std::path::{Path, PathBuf};

/// A MuJoCo release, as `mjVERSION_HEADER` encodes it: 222 for 2.2.2 up to 3.3.x, then
/// 3017000 for 3.17.0 and 4000001 for 4.0.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Version {
    pub major: u32,
    pub minor: u32,
    pub patch: u32,
}

impl Version {
    /// The oldest release these bindings support.
    pub const OLDEST: Version = Version { major: 2, minor: 2, patch: 0 };

    /// Decodes `mjVERSION_HEADER` / `mj_version()`.
    pub fn from_number(n: u32) -> Version {
        if n >= 1_000_000 {
            Version { major: n / 1_000_000, minor: n / 1000 % 1000, patch: n % 1000 }
        } else {
            Version { major: n / 100, minor: n / 10 % 10, patch: n % 10 }
        }
    }

    /// Reads `#define mjVERSION_HEADER N` from the text of `mujoco.h`.
    pub fn from_header(text: &str) -> Option<Version> {
        text.lines().find_map(|line| {
            let mut words = line.split_whitespace();
            (words.next() == Some("#define") && words.next() == Some("mjVERSION_HEADER"))
                .then(|| words.next()?.parse().ok().map(Version::from_number))?
        })
    }

    /// The version in a library file name, `libmujoco.so.3.17.0`.
    pub fn from_library_name(name: &str) -> Option<Version> {
        let mut parts = name.strip_prefix("libmujoco.so.")?.split('.').map(|p| p.parse::<u32>().ok());
        let version = Version { major: parts.next()??, minor: parts.next()??, patch: parts.next()?? };
        parts.next().is_none().then_some(version)
    }

    /// The library's file name for this version.
    pub fn library_name(self) -> String {
        format!("libmujoco.so.{self}")
    }
}

impl fmt::Display for Version {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}.{}", self.major, self.minor, self.patch)
    }
}

/// Where the MuJoCo environment variables point (each `None` when unset).
#[derive(Debug, Default, Clone)]
pub struct Settings {
    pub include_dir: Option<PathBuf>,
    pub lib_dir: Option<PathBuf>,
    pub mujoco_dir: Option<PathBuf>,
}

/// How to link the library.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Link {
    /// `-lmujoco`: an unversioned `libmujoco.so` on the search path (Debian's).
    Unversioned,
    /// `-l:libmujoco.so.X.Y.Z`, the only name a wheel ships.
    Verbatim(String),
}

/// The MuJoCo that was found.
#[derive(Debug, Clone)]
pub struct Found {
    pub version: Version,
    /// The folder holding `mujoco/mujoco.h`.
    pub include_dir: PathBuf,
    /// The folder holding the library.
    pub lib_dir: PathBuf,
    pub link: Link,
    /// Whether this is a folder of the user's (a link search path and an rpath are
    /// needed), not the system's.
    pub custom: bool,
}

/// The system folders searched when no variable names a library folder.
pub const SYSTEM_LIB_DIRS: [&str; 4] =
    ["/usr/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib", "/usr/local/lib"];

/// Finds MuJoCo as the module doc describes, or says what was found instead.
pub fn find(settings: &Settings) -> Result<Found, String> {
    let from_dir = settings.mujoco_dir.as_deref();
    if let Some(dir) = from_dir {
        if !dir.is_dir() {
            return Err(format!("MUJOCO_DIR={} is not a folder", dir.display()));
        }
    }
    let include_dir = match (&settings.include_dir, from_dir) {
        (Some(dir), _) => dir.clone(),
        (None, Some(dir)) => dir.join("include"),
        (None, None) => PathBuf::from("/usr/include"),
    };
    let header = include_dir.join("mujoco/mujoco.h");
    let text = std::fs::read_to_string(&header).map_err(|_| match (&settings.include_dir, from_dir) {
        (None, Some(dir)) => {
            format!("MUJOCO_DIR={} has no headers: {} was not found", dir.display(), header.display())
        }
        _ => format!("MuJoCo's header {} was not found", header.display()),
    })?;
    let version = Version::from_header(&text)
        .ok_or_else(|| format!("{} has no `#define mjVERSION_HEADER`: is it MuJoCo's header?", header.display()))?;
    if version < Version::OLDEST {
        return Err(format!(
            "{} is MuJoCo {version}; these bindings need {} or newer",
            header.display(),
            Version::OLDEST
        ));
    }

    let (lib_dirs, custom): (Vec<PathBuf>, bool) = match (&settings.lib_dir, from_dir) {
        (Some(dir), _) => (vec![dir.clone()], true),
        (None, Some(dir)) => (vec![dir.to_path_buf(), dir.join("lib")], true),
        (None, None) => (SYSTEM_LIB_DIRS.iter().map(PathBuf::from).collect(), false),
    };
    let mut others = Vec::new();
    for dir in &lib_dirs {
        let plain = dir.join("libmujoco.so");
        if plain.exists() {
            // Debian's libmujoco.so links to libmujoco.so.2.2.2: check the name it resolves to.
            let target = std::fs::canonicalize(&plain).unwrap_or(plain.clone());
            let name = target.file_name().and_then(|n| n.to_str()).unwrap_or_default();
            match Version::from_library_name(name) {
                Some(lib) if lib != version => others.push(format!("{} ({lib})", plain.display())),
                _ => return Ok(Found { version, include_dir, lib_dir: dir.clone(), link: Link::Unversioned, custom }),
            }
        }
        if dir.join(version.library_name()).is_file() {
            let link = Link::Verbatim(version.library_name());
            return Ok(Found { version, include_dir, lib_dir: dir.clone(), link, custom });
        }
        others.extend(libraries_in(dir).into_iter().map(|p| p.display().to_string()));
    }
    let searched = lib_dirs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", ");
    if others.is_empty() {
        let what = match (&settings.lib_dir, from_dir) {
            (None, Some(dir)) => format!("MUJOCO_DIR={} has no library", dir.display()),
            _ => "MuJoCo's library was not found".to_string(),
        };
        Err(format!("{what}: no {} or libmujoco.so in {searched}", version.library_name()))
    } else {
        others.dedup();
        Err(format!(
            "the headers in {} are MuJoCo {version}, but the library in {searched} is another version: {}",
            include_dir.display(),
            others.join(", ")
        ))
    }
}

/// Every `libmujoco.so.X.Y.Z` in a folder.
fn libraries_in(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else { return Vec::new() };
    let mut found: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.file_name().and_then(|n| n.to_str()).and_then(Version::from_library_name).is_some())
        .collect();
    found.sort();
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A folder laid out as a wheel's `mujoco/`: a header of `version` and the named files.
    fn wheel(header_version: Option<u32>, libraries: &[&str]) -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        if let Some(n) = header_version {
            std::fs::create_dir_all(dir.path().join("include/mujoco")).unwrap();
            let text = format!("// header version\n#define mjVERSION_HEADER {n}\n");
            std::fs::write(dir.path().join("include/mujoco/mujoco.h"), text).unwrap();
        }
        for name in libraries {
            std::fs::write(dir.path().join(name), b"").unwrap();
        }
        dir
    }

    fn from(dir: &Path) -> Result<Found, String> {
        find(&Settings { mujoco_dir: Some(dir.to_path_buf()), ..Settings::default() })
    }

    #[test]
    fn both_encodings_of_the_version_decode() {
        let v = |n| Version::from_number(n).to_string();
        assert_eq!(
            (v(222), v(337), v(3017000), v(4000001)),
            ("2.2.2".into(), "3.3.7".into(), "3.17.0".into(), "4.0.1".into())
        );
        assert_eq!(Version::from_library_name("libmujoco.so.3.17.0"), Some(Version { major: 3, minor: 17, patch: 0 }));
        assert_eq!(Version::from_library_name("libmujoco.so.3.17"), None);
        assert_eq!(Version::from_library_name("libmujoco.so"), None);
    }

    #[test]
    fn a_wheel_folder_links_its_versioned_library() {
        let dir = wheel(Some(4000001), &["libmujoco.so.4.0.1"]);
        let found = from(dir.path()).unwrap();
        assert_eq!(found.version.to_string(), "4.0.1");
        assert_eq!(found.link, Link::Verbatim("libmujoco.so.4.0.1".into()));
        assert!(found.custom);
    }

    #[test]
    fn headers_and_library_of_different_versions_are_refused_naming_both() {
        let dir = wheel(Some(3017000), &["libmujoco.so.4.0.1"]);
        let error = from(dir.path()).unwrap_err();
        assert!(error.contains("MuJoCo 3.17.0") && error.contains("libmujoco.so.4.0.1"), "{error}");
    }

    #[test]
    fn a_folder_without_headers_or_without_library_says_which() {
        let no_headers = wheel(None, &["libmujoco.so.4.0.1"]);
        let error = from(no_headers.path()).unwrap_err();
        assert!(error.contains("has no headers"), "{error}");
        let no_library = wheel(Some(4000001), &[]);
        let error = from(no_library.path()).unwrap_err();
        assert!(error.contains("has no library") && error.contains("libmujoco.so.4.0.1"), "{error}");
        let error = from(&no_library.path().join("missing")).unwrap_err();
        assert!(error.contains("is not a folder"), "{error}");
    }

    #[test]
    fn a_release_older_than_2_2_is_refused() {
        let dir = wheel(Some(210), &["libmujoco.so.2.1.0"]);
        let error = from(dir.path()).unwrap_err();
        assert!(error.contains("MuJoCo 2.1.0") && error.contains("2.2.0 or newer"), "{error}");
    }

    #[test]
    fn a_header_without_a_version_is_refused() {
        let dir = wheel(Some(222), &["libmujoco.so.2.2.2"]);
        std::fs::write(dir.path().join("include/mujoco/mujoco.h"), "int x;\n").unwrap();
        assert!(from(dir.path()).unwrap_err().contains("no `#define mjVERSION_HEADER`"));
    }
}
