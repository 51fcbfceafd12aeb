//! The exercises' tests run the `mpc` binary that `mpc-cli` builds into the same
//! profile directory. OUT_DIR is `<target>/<profile>/build/<pkg>-<hash>/out`; its third
//! ancestor is that profile directory, which the tests find through `MPC_PROFILE_DIR`.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    // A moved target directory moves the binary: re-derive the path.
    println!("cargo:rerun-if-env-changed=CARGO_TARGET_DIR");
    println!("cargo:rerun-if-env-changed=CARGO_BUILD_TARGET_DIR");
    let out_dir = std::path::PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let profile_dir = out_dir.ancestors().nth(3).expect("OUT_DIR is <target>/<profile>/build/<pkg>-<hash>/out");
    println!("cargo:rustc-env=MPC_PROFILE_DIR={}", profile_dir.display());
}
