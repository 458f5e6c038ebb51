//! The shading models' equations in plain Rust: the CPU reference that the GPU shaders in
//! `shaders/` are tested against pixel by pixel, and that explains a pixel's colour.

mod blinn_phong;
mod flat;
mod gouraud;
pub mod inspect;
mod lighting;
pub mod lobe;
mod model;
mod output;
mod phong;
pub mod reference;

pub use blinn_phong::blinn_phong;
pub use flat::flat;
pub use gouraud::gouraud;
pub use lighting::{LightingTerms, ShadingContext, SurfaceVertex, Triangle, incidence};
pub use model::{Evaluation, ShadingModel, UnknownModel};
pub use output::{encode_output, linear_to_srgb};
pub use phong::phong;
