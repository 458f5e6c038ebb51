//! The renderer's shared vocabulary: what every feature (shadow maps, SSAO, the radiosity views,
//! the wireframe) and the scene passes speak, and nothing that belongs to one of them. It imports
//! no feature, so features can all import it and the dependency runs one way.
//!
//! - [`pass_kind`]: what a scene pipeline draws ([`PassKind`]);
//! - [`bind_groups`]: the scene pass's bind-group numbers and layout-entry helpers;
//! - [`pipeline_style`]: how a scene pipeline is described ([`PipelineStyle`], [`descriptor`]);
//! - [`resources`]: the counting GPU-object [`Creator`];
//! - [`target`]: offscreen colour + depth targets and their formats;
//! - [`scene_target`]: the scene pass's linear (float) colour, which the tone pass reads;
//! - [`vertex`]: the mesh vertex as the GPU reads it;
//! - [`stage`]: where in a frame a feature's passes run, and what they are handed.

pub mod bind_groups;
pub mod pass_kind;
pub mod pipeline_style;
pub mod resources;
pub mod scene_target;
pub mod stage;
pub mod target;
pub mod vertex;

pub use pass_kind::PassKind;
pub use pipeline_style::{PipelineStyle, descriptor};
pub(crate) use resources::Creator;
pub use resources::ResourceCounts;
