//! Links libmujoco, generates its bindings with bindgen and builds the error shim.
//!
//! Where MuJoCo lives: `MUJOCO_INCLUDE_DIR` (the directory holding `mujoco/mujoco.h`,
//! default `/usr/include`) and `MUJOCO_LIB_DIR` (the directory holding `libmujoco.so`,
//! default: the linker's search path). Debian 12: `apt-get install libmujoco-dev libclang-dev`.

use std::env;
use std::path::{Path, PathBuf};

const INSTALL_HINT: &str =
    "install MuJoCo and libclang: `apt-get update && apt-get install -y libmujoco-dev libclang-dev` \
     (or point MUJOCO_INCLUDE_DIR / MUJOCO_LIB_DIR at another MuJoCo 2.2 install)";

/// One clear message, then a failed build (a build script's panic would add a backtrace).
fn fail(what: &str) -> ! {
    eprintln!("error: mujoco-sys: {what}\nerror: mujoco-sys: {INSTALL_HINT}");
    std::process::exit(1);
}

fn library_dirs(lib_dir: Option<&Path>) -> Vec<PathBuf> {
    match lib_dir {
        Some(dir) => vec![dir.to_path_buf()],
        None => ["/usr/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib", "/usr/local/lib"]
            .iter()
            .map(PathBuf::from)
            .collect(),
    }
}

fn main() {
    println!("cargo:rerun-if-env-changed=MUJOCO_INCLUDE_DIR");
    println!("cargo:rerun-if-env-changed=MUJOCO_LIB_DIR");
    println!("cargo:rerun-if-changed=shim/shim.c");
    println!("cargo:rerun-if-changed=shim/shim.h");

    let include_dir = PathBuf::from(env::var("MUJOCO_INCLUDE_DIR").unwrap_or_else(|_| "/usr/include".into()));
    let lib_dir = env::var_os("MUJOCO_LIB_DIR").map(PathBuf::from);
    let header = include_dir.join("mujoco/mujoco.h");
    if !header.is_file() {
        fail(&format!("MuJoCo's header {} was not found", header.display()));
    }
    if !library_dirs(lib_dir.as_deref()).iter().any(|d| d.join("libmujoco.so").exists()) {
        fail("MuJoCo's library libmujoco.so was not found");
    }
    if let Some(dir) = &lib_dir {
        println!("cargo:rustc-link-search=native={}", dir.display());
    }
    println!("cargo:rustc-link-lib=dylib=mujoco");
    println!("cargo:include={}", include_dir.display());

    cc::Build::new()
        .file("shim/shim.c")
        .include(&include_dir)
        .include("shim")
        .flag_if_supported("-std=c11")
        .warnings(true)
        .compile("mujoco_shim");

    // bindgen loads libclang at run time and panics when it is missing: turn that into
    // the same one-line message as the other missing pieces.
    let builder = bindgen::Builder::default()
        .header("shim/shim.h")
        .clang_arg(format!("-I{}", include_dir.display()))
        .clang_arg("-Ishim")
        .allowlist_function("mj_.*|mju_.*|mjshim_.*")
        .allowlist_type("mj.*")
        .allowlist_var("mj.*")
        // A shallow copy of these structs is a double free (they own heap buffers), and
        // mjVFS is ~2 MB, too big for a stack: no Copy, Clone or Default.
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
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("bindings.rs");
    bindings.write_to_file(&out).unwrap_or_else(|e| fail(&format!("cannot write {}: {e}", out.display())));
}
