//! Finds MuJoCo (see `build/find.rs` for the order), links it, generates its bindings with
//! bindgen and builds the error shim.
//!
//! Debian 12: `apt-get install libmujoco-dev libclang-dev` and nothing else. Another
//! MuJoCo (2.2 or newer): `MUJOCO_DIR=path/to/site-packages/mujoco` for an unpacked
//! `mujoco` 3.x or `mujoco-core` 4.x wheel, or `MUJOCO_INCLUDE_DIR` / `MUJOCO_LIB_DIR`.

use std::env;
use std::path::{Path, PathBuf};

#[path = "build/find.rs"]
mod find;

use find::{Found, Link, Settings};

const INSTALL_HINT: &str =
    "install MuJoCo and libclang: `apt-get update && apt-get install -y libmujoco-dev libclang-dev`, \
     or point MUJOCO_DIR at the `mujoco` folder of a pip-installed `mujoco` (3.x) or `mujoco-core` (4.x) \
     (or MUJOCO_INCLUDE_DIR / MUJOCO_LIB_DIR at another MuJoCo 2.2 or newer)";

/// One clear message, then a failed build (a build script's panic would add a backtrace).
fn fail(what: &str) -> ! {
    eprintln!("error: mujoco-sys: {what}\nerror: mujoco-sys: {INSTALL_HINT}");
    std::process::exit(1);
}

fn settings() -> Settings {
    let dir = |name: &str| env::var_os(name).filter(|v| !v.is_empty()).map(PathBuf::from);
    Settings { include_dir: dir("MUJOCO_INCLUDE_DIR"), lib_dir: dir("MUJOCO_LIB_DIR"), mujoco_dir: dir("MUJOCO_DIR") }
}

/// Links the library. A user's folder is also linked into OUT_DIR: `cargo test` and
/// `cargo run` put build-script search paths inside the target folder on the loader's
/// path, so tests find a wheel's library without LD_LIBRARY_PATH.
fn link(found: &Found, out_dir: &Path) {
    if found.custom {
        let libs = out_dir.join("mujoco-lib");
        let _ = std::fs::remove_dir_all(&libs);
        std::fs::create_dir_all(&libs).unwrap_or_else(|e| fail(&format!("cannot make {}: {e}", libs.display())));
        let name = match &found.link {
            Link::Verbatim(name) => name.clone(),
            Link::Unversioned => "libmujoco.so".into(),
        };
        let target = std::fs::canonicalize(found.lib_dir.join(&name)).unwrap_or_else(|e| fail(&format!("{name}: {e}")));
        // The name linked against, and the file's own name (which a `libmujoco.so` link's
        // target usually is, and its soname, which the loader looks for).
        let mut names = vec![name];
        names.extend(target.file_name().and_then(|n| n.to_str()).map(String::from));
        names.dedup();
        for name in names {
            std::os::unix::fs::symlink(&target, libs.join(&name))
                .unwrap_or_else(|e| fail(&format!("cannot link {} into {}: {e}", target.display(), libs.display())));
        }
        println!("cargo:rustc-link-search=native={}", libs.display());
        // For binaries run outside cargo (mpc-cli's build script adds it as an rpath).
        println!("cargo:lib_dir={}", found.lib_dir.display());
    }
    match &found.link {
        Link::Unversioned => println!("cargo:rustc-link-lib=dylib=mujoco"),
        Link::Verbatim(name) => println!("cargo:rustc-link-lib=dylib:+verbatim={name}"),
    }
}

fn main() {
    for var in ["MUJOCO_DIR", "MUJOCO_INCLUDE_DIR", "MUJOCO_LIB_DIR"] {
        println!("cargo:rerun-if-env-changed={var}");
    }
    for file in ["shim/shim.c", "shim/shim.h", "build/find.rs"] {
        println!("cargo:rerun-if-changed={file}");
    }
    let found = find::find(&settings()).unwrap_or_else(|e| fail(&e));
    let header = found.include_dir.join("mujoco/mujoco.h");
    println!("cargo:rerun-if-changed={}", header.display());
    let out_dir = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    link(&found, &out_dir);
    println!("cargo:include={}", found.include_dir.display());
    println!("cargo:version={}", found.version);
    println!("cargo:rustc-env=MUJOCO_SYS_VERSION={}", found.version);

    // What moved between releases, told to the shim by what the headers declare.
    let declares = |file: &str, what: &str| {
        std::fs::read_to_string(found.include_dir.join("mujoco").join(file)).is_ok_and(|t| t.contains(what))
    };
    let mut shim = cc::Build::new();
    shim.file("shim/shim.c").include(&found.include_dir).include("shim").flag_if_supported("-std=c11").warnings(true);
    if declares("mujoco.h", "mj_addBufferVFS") {
        shim.define("MJSHIM_BUFFER_VFS", None);
    }
    if declares("mjmodel.h", "nactuator;") {
        shim.define("MJSHIM_NACTUATOR", None);
    }
    // Texture roles (3.x and 4.x): mjtype.h declares them in 3.17 and 4.0.1.
    if declares("mjtype.h", "mjNTEXROLE") || declares("mjmodel.h", "mjNTEXROLE") {
        shim.define("MJSHIM_TEXTURE_ROLES", None);
    }
    shim.compile("mujoco_shim");

    // bindgen loads libclang at run time and panics when it is missing: turn that into
    // the same one-line message as the other missing pieces.
    let builder = bindgen::Builder::default()
        .header("shim/shim.h")
        .clang_arg(format!("-I{}", found.include_dir.display()))
        .clang_arg("-Ishim")
        .allowlist_function("mj_.*|mju_.*|mjshim_.*")
        .allowlist_type("mj.*")
        .allowlist_var("mj.*")
        // `mjOBJ_JOINT`, not `mjtObj__mjOBJ_JOINT`: 4.x renamed the enum tags, the
        // constants kept their names.
        .prepend_enum_name(false)
        // A shallow copy of these structs is a double free (they own heap buffers), and
        // mjVFS is ~2 MB in 2.x, too big for a stack: no Copy, Clone or Default.
        .no_copy("mjModel_|mjData_|mjVFS_")
        .no_default("mjModel_|mjData_|mjVFS_")
        .derive_default(true)
        .layout_tests(false)
        .generate_comments(false)
        .parse_callbacks(Box::new(bindgen::CargoCallbacks::new()));
    std::panic::set_hook(Box::new(|_| {}));
    let bindings = std::panic::catch_unwind(std::panic::AssertUnwindSafe(move || builder.generate()))
        .unwrap_or_else(|_| fail("bindgen could not load libclang"));
    let _ = std::panic::take_hook();
    let bindings = bindings.unwrap_or_else(|e| fail(&format!("bindgen failed on {}: {e}", header.display())));
    let out = out_dir.join("bindings.rs");
    bindings.write_to_file(&out).unwrap_or_else(|e| fail(&format!("cannot write {}: {e}", out.display())));
}
