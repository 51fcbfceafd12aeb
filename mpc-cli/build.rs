//! Gives the `mpc` binary an rpath to a MuJoCo outside the system's folders.
//!
//! mujoco-sys links such a MuJoCo (a pip wheel's, through `MUJOCO_DIR`) and says where it
//! is (`DEP_MUJOCO_LIB_DIR`). `cargo run` and `cargo test` find it on their own; the rpath
//! lets `target/release/mpc` run by itself too. Debian's MuJoCo needs none.
fn main() {
    if let Ok(dir) = std::env::var("DEP_MUJOCO_LIB_DIR") {
        println!("cargo:rustc-link-arg-bins=-Wl,-rpath,{dir}");
    }
}
