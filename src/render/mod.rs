//! The GPU renderer: pipelines built at start-up, offscreen targets, read-back. No egui here.

mod context;
mod error;
mod mesh_cache;
mod pipelines;
mod readback;
mod renderer;
pub mod shaders;
mod target;
mod uniforms;
mod vertex;

pub use context::{GpuContext, describe_adapter, optional_features};
pub use error::RenderError;
pub use pipelines::PassKind;
pub use readback::read_texture_rgba;
pub use renderer::{MAX_OBJECTS, Renderer};
pub use target::{COLOR_FORMAT, DEPTH_FORMAT, Msaa, RenderTarget};
pub use uniforms::{FrameUniforms, LightUniform, ObjectUniforms};
pub use vertex::GpuVertex;
