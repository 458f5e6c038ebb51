//! The shadow maps' GPU structs: what the lit pipelines read at group 2 ([`ShadowUniforms`],
//! `Shadows` in shaders/shadow.wgsl) and what one depth pass reads ([`LayerUniforms`],
//! `ShadowLayer` in shaders/shadow_depth.wgsl). Explicit padding, checked against naga below.

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec4};

pub use crate::scene::MAX_SHADOW_LAYERS;
use crate::scene::{LightView, MAX_LIGHTS};

/// One active light's part of the maps; `ShadowLight` in shadow.wgsl. 32 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct ShadowLightUniform {
    /// xyz: where its views look from; w: their far distance (linear depth is distance / far).
    pub eye_far: Vec4,
    /// Its first layer in the map array (a point light's six faces follow in CUBE_FACES order).
    pub first_layer: u32,
    /// 1: it casts shadows this frame (shadows on and `casts_shadows`); 0: V = 1.
    pub casts: u32,
    /// [`Projection::id`](crate::scene::Projection::id) of its views.
    pub projection: u32,
    pub _pad: u32,
}

/// Everything the lit pass compares with. Group 2, binding 0.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct ShadowUniforms {
    /// Indexed like the frame uniforms' lights (the active ones, in order).
    pub lights: [ShadowLightUniform; MAX_LIGHTS],
    /// Each layer's view-projection.
    pub layers: [Mat4; MAX_SHADOW_LAYERS],
    pub constant_bias: f32,
    pub slope_bias: f32,
    /// [`PcfKernel::id`](crate::scene::PcfKernel::id).
    pub kernel: u32,
    /// 1: the technique is `map` this frame.
    pub enabled: u32,
    /// 1 / resolution: one texel in texture coordinates.
    pub texel_size: f32,
    /// 1: the bounds texture holds each layer's depth bounds (the PCF early-out runs); 0: the
    /// adapter cannot write it (WebGL2 has no storage textures), so every lookup runs its kernel.
    pub early_out: u32,
    pub _pad: [u32; 2],
}

impl ShadowUniforms {
    /// Shadows off: every visibility is 1.
    pub fn off() -> Self {
        Self::zeroed()
    }
}

/// One depth pass's view; `ShadowLayer` in shadow_depth.wgsl. At a dynamic offset.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct LayerUniforms {
    pub view_proj: Mat4,
    pub eye_far: Vec4,
    pub projection: u32,
    pub _pad: [u32; 3],
}

impl From<&LightView> for LayerUniforms {
    fn from(view: &LightView) -> Self {
        Self {
            view_proj: view.view_projection,
            eye_far: view.eye.extend(view.far),
            projection: view.projection.id(),
            _pad: [0; 3],
        }
    }
}

const _: () = assert!(std::mem::size_of::<ShadowLightUniform>() == 32);
const _: () =
    assert!(std::mem::size_of::<ShadowUniforms>() == 32 * MAX_LIGHTS + 64 * MAX_SHADOW_LAYERS + 32);
const _: () = assert!(std::mem::size_of::<LayerUniforms>() == 96);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::layout_check::{assert_same_layout, rust_layout};

    #[test]
    fn the_shadow_structs_have_the_rust_layouts() {
        use crate::render::shaders::{Module, embedded_source};
        let lit = embedded_source(Module::Scene(crate::render::core::PassKind::Lit(
            crate::shading::ShadingModel::Phong,
        )))
        .source;
        assert_same_layout(
            &lit,
            "ShadowLight",
            rust_layout!(ShadowLightUniform; eye_far, first_layer, casts, projection),
        );
        assert_same_layout(
            &lit,
            "Shadows",
            rust_layout!(ShadowUniforms; lights, layers, constant_bias, slope_bias, kernel, enabled, texel_size, early_out),
        );
        let depth = embedded_source(Module::ShadowDepth).source;
        assert_same_layout(
            &depth,
            "ShadowLayer",
            rust_layout!(LayerUniforms; view_proj, eye_far, projection),
        );
    }

    #[test]
    fn a_measured_frame_times_every_shadow_layer_besides_the_scene_and_ssao() {
        // A depth pass per layer, the scene pass and SSAO's three (pre-pass, SSAO, blur): a
        // frame with every light casting still fits, with room for a few new passes.
        const { assert!(MAX_SHADOW_LAYERS as u32 + 1 + 3 <= crate::render::timing::MAX_TIMED_PASSES) };
    }
}
