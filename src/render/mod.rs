//! The GPU renderer: pipelines built at start-up, offscreen targets, read-back. No egui here.
//!
//! - [`core`]: the vocabulary every part speaks (pass kinds, bind-group numbers and layout
//!   entries, the pipeline descriptor style, targets, the counting creator, stages); it
//!   imports no feature.
//! - [`shaders`]: every WGSL file, the catalogue of modules made of them, live editing's source.
//! - `frame/`: the prepared frame's geometry and the [`Feature`](frame::Feature) trait.
//! - The features, one folder or file each: `shadow/`, `ambient_occlusion/`,
//!   `radiosity_view/`, `wireframe.rs`, `tone/` (the scene target and the tone-mapping post
//!   pass); each declares its passes and their stage.
//! - `renderer/`: prepares a frame and records it, walking the features stage by stage.
//! - Beside them: the hemicube (radiosity's form factors), the compositor and split view, the
//!   shadow-map preview, GPU timing, read-back.

mod ambient_occlusion;
mod composite;
mod context;
pub mod core;
pub mod draw_constants;
mod draw_mode;
pub mod driver;
pub mod environment;
mod environment_light;
mod error;
mod frame;
pub mod gpu_errors;
mod hemicube;
#[cfg(test)]
mod layout_check;
mod markers;
pub mod memory_budget;
mod mesh_cache;
mod pending_read;
mod pipeline_warmup;
mod pipelines;
mod radiosity_view;
mod readback;
mod renderer;
pub mod shaders;
mod shadow;
pub mod shadow_preview;
mod specialised;
pub mod split;
mod timing;
mod tone;
mod uniforms;
mod wireframe;

pub use composite::CompositeMode;
pub use context::{GpuContext, backend_label, describe_adapter, optional_features};
pub use core::PassKind;
pub use core::resources::ResourceCounts;
pub use core::scene_target::SceneFormat;
pub use core::target::{
    COLOR_FORMAT, COLOR_SRGB_FORMAT, DEPTH_FORMAT, Msaa, PassOps, RenderTarget,
};
pub use core::vertex::GpuVertex;
pub use draw_constants::{DrawConstants, Specialisation};
pub use draw_mode::DrawMode;
pub use environment_light::{SKY_HEIGHT, SkyUniforms};
pub use error::RenderError;
pub use frame::FramePlan;
pub use hemicube::{HemicubeFormFactors, SHOOTER_SAMPLES as HEMICUBE_SHOOTER_SAMPLES};
pub use memory_budget::{GpuMemoryBudget, GpuMemoryEstimate, OverBudget, ViewPlan};
pub use pending_read::{PendingImage, PendingTexel};
pub use readback::{read_depth_layer, read_layer_bytes, read_texel, read_texture_rgba};
pub use renderer::{MAX_OBJECTS, Renderer};
pub use shaders::{ShaderReload, ShaderSet};
pub use shadow::{
    CasterSet, LayerUniforms, MAX_SHADOW_LAYERS, ShadowDepthPass, ShadowLightLayers,
    ShadowLightUniform, ShadowMapView, ShadowUniforms,
};
pub use specialised::{CAPACITY as SPECIALISED_CAPACITY, SpecialisedStats};
pub use timing::{
    GpuSpan, GpuTime, MAX_TIMED_PASSES, MEASUREMENT_RING, MeasurementId, MeasurementSupport,
    PassMeasurement, PassTimestamps, PipelineCounts, PipelineStats, SCENE_SPAN, SkippedSpan,
};
pub use tone::{TONE_SPAN, ToneUniforms};
pub use uniforms::{EnvironmentUniform, FrameUniforms, LightUniform, ObjectUniforms};
pub use wireframe::WireframeKind;
