//! The GPU renderer: pipelines built at start-up, offscreen targets, read-back. No egui here.

mod ambient_occlusion;
mod composite;
mod context;
pub mod draw_constants;
mod draw_mode;
pub mod driver;
mod error;
pub mod gpu_errors;
mod hemicube;
#[cfg(test)]
mod layout_check;
mod markers;
mod mesh_cache;
mod pipeline_warmup;
mod pipelines;
mod radiosity_view;
mod readback;
mod renderer;
mod resources;
mod shader_reload;
pub mod shader_source;
pub mod shaders;
mod shadow;
pub mod shadow_preview;
mod specialised;
pub mod split;
mod target;
mod timing;
mod uniforms;
mod vertex;
mod wireframe;

pub use composite::{CompositeMode, Compositor};
pub use context::{GpuContext, describe_adapter, optional_features};
pub use draw_constants::{DrawConstants, Specialisation};
pub use draw_mode::DrawMode;
pub use error::RenderError;
pub use hemicube::{HemicubeFormFactors, SHOOTER_SAMPLES as HEMICUBE_SHOOTER_SAMPLES};
pub use pipelines::PassKind;
pub use readback::{read_texel, read_texture_rgba};
pub use renderer::{MAX_OBJECTS, Renderer};
pub use resources::ResourceCounts;
pub use shader_reload::ShaderReload;
pub use shader_source::ShaderSet;
pub use shadow::{
    LayerUniforms, MAX_SHADOW_LAYERS, ShadowLightLayers, ShadowLightUniform, ShadowMapView,
    ShadowUniforms,
};
pub use specialised::{CAPACITY as SPECIALISED_CAPACITY, SpecialisedStats};
pub use target::{COLOR_FORMAT, COLOR_SRGB_FORMAT, DEPTH_FORMAT, Msaa, PassOps, RenderTarget};
pub use timing::{
    GpuSpan, GpuTime, MAX_TIMED_PASSES, MEASUREMENT_RING, MeasurementId, MeasurementSupport,
    PassMeasurement, PassTimestamps, PipelineCounts, PipelineStats, SCENE_SPAN,
};
pub use uniforms::{FrameUniforms, LightUniform, ObjectUniforms};
pub use vertex::GpuVertex;
pub use wireframe::WireframeKind;
