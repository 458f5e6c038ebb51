//! Scene files, the material library, the shaders' validation and the code's own structure, as
//! one test binary (each file linked alone cost CI about 40 s of its two cores).

#[path = "../common/mod.rs"]
mod common;

mod architecture;
mod import_graph;
mod materials;
mod scene_files;
mod shader_validation;
mod strict_files;
