//! Everything Rerun (built with the `rerun` feature): the layout a recording opens to
//! (`blueprint.rs`), what the live view and the whole recording log alike
//! (`series.rs`), the model's geoms as Rerun primitives (`geom_drawing.rs`) and its mesh
//! geoms as Rerun meshes (`mesh_drawing.rs`), the live
//! view streamed during the episode (`live.rs`), and the whole recording, written to a
//! file or sent to a viewer (`whole_run.rs`).

mod blueprint;
mod geom_drawing;
mod live;
mod mesh_drawing;
mod series;
mod whole_run;

pub use live::LiveView;
pub use whole_run::{send, viewer, write, RunData};
