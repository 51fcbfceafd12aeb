//! Gives the extension module an rpath to a MuJoCo outside the system's folders.
//!
//! Built with `MUJOCO_DIR=<site-packages>/mujoco` (pip's `mujoco` 3.x or `mujoco-core`
//! 4.x), mujoco-sys links that wheel's `libmujoco.so.X.Y.Z` by its exact file name and
//! says where it is (`DEP_MUJOCO_LIB_DIR`). Installed, the module sits in
//! `<site-packages>/mpc_py/`, so `$ORIGIN/../mujoco` is the wheel's folder; the build
//! folder itself comes second, for a module used where it was built. Debian's MuJoCo
//! needs none.
fn main() {
    println!("cargo:rerun-if-env-changed=MUJOCO_DIR");
    if let Ok(dir) = std::env::var("DEP_MUJOCO_LIB_DIR") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-rpath,$ORIGIN/../mujoco:{dir}");
    }
}
