//! The shading models' equations in plain Rust: the CPU reference that the GPU shaders in
//! `shaders/` are tested against pixel by pixel, and that explains a pixel's colour.

mod blinn_phong;
pub mod cook_torrance;
mod flat;
mod gouraud;
mod gouraud_blinn;
pub mod inspect;
mod lambert;
mod lighting;
pub mod lobe;
mod model;
mod output;
mod phong;
pub mod reference;
mod term;
pub mod toon;

pub use blinn_phong::blinn_phong;
pub use cook_torrance::cook_torrance;
pub use flat::flat;
pub use gouraud::gouraud;
pub use gouraud_blinn::gouraud_blinn;
pub use lambert::lambert;
pub use lighting::{LightingTerms, ShadingContext, SurfaceVertex, Triangle, incidence};
pub use model::{Evaluation, ShadingModel, UnknownModel};
pub use output::{encode_output, linear_to_srgb};
pub use phong::phong;
pub use term::TermView;
pub use toon::toon;
