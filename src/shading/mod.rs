//! The shading models' equations in plain Rust: the CPU reference that the GPU shaders in
//! `shaders/` are tested against pixel by pixel, and that explains a pixel's colour.
//!
//! A model is a row of the table in [`model`]: a specular lobe ([`lobes`]), a diffuse form
//! ([`diffuse`]) and where it is evaluated ([`evaluation`]). Each of those parts has one Rust
//! definition here and one WGSL file in `shaders/` with the same equation.

pub mod diffuse;
pub mod evaluation;
pub mod ibl;
pub mod inspect;
mod lighting;
pub mod lobe_plot;
pub mod lobes;
pub mod model;
mod output;
pub mod parameter;
pub mod reference;
pub mod reference_environment;
pub mod shadow_filter;
mod term;
pub mod term_product;
pub mod tone;
pub mod trace;

pub use evaluation::{Evaluated, Evaluation, Site};
pub use lighting::{
    EnvironmentLight, EnvironmentTerm, LightContribution, LightingTerms, Occlusion, ShadingContext,
    SurfaceVertex, TracedVisibility, Triangle, incidence, light_contributions, light_terms,
    reflect, schlick_fresnel, specular_power, sum_terms,
};
pub use model::{ModelSpec, UnknownModel, valid_names};
pub use output::{encode_output, linear_to_srgb, shown_value};
pub use parameter::Parameter;
pub use term::TermView;
// The model's identity is scene data (the choice a scene file makes); its meaning is the table.
pub use crate::scene::ShadingModel;
