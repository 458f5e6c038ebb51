//! The AO passes' uniforms and the fixed sample kernel. Layouts mirror the structs in
//! `shaders/ambient_occlusion/shared.wgsl` and `shaders/ambient_occlusion.wgsl`; explicit
//! padding keeps them WGSL-uniform compatible, and a naga test below checks them.

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec4};

use crate::scene::{AoSettings, AoTarget, Scene};

/// Kernel entries the uniform holds: the most samples SSAO accepts (`AO_SAMPLES`).
pub const KERNEL_SIZE: usize = 64;
const _: () = assert!(*crate::scene::AO_SAMPLES.end() as usize == KERNEL_SIZE);

/// The pre-pass, SSAO and blur passes' values: `AoParams` in shared.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct AoUniforms {
    /// World to view space (the camera's view matrix).
    pub view: Mat4,
    /// View to clip space: projects the samples, and (its diagonal) reconstructs positions.
    pub projection: Mat4,
    pub radius: f32,
    /// Kernel entries used, 4..=64.
    pub samples: u32,
    /// Blur radius in SSAO's pixels, 0..=8.
    pub blur: u32,
    /// Target pixels per SSAO pixel along each axis: 1 (full resolution) or 2 (half).
    pub step: u32,
    /// The target's size in pixels.
    pub target_size: [f32; 2],
    pub _pad0: u32,
    pub _pad1: u32,
    /// The view-space ray through target pixel `p` at depth 1: `p · ray.xy + ray.zw` (so the
    /// shaders reconstruct a position with two multiply-adds, not four divisions).
    pub ray: Vec4,
    /// xyz: a sample offset in the unit hemisphere around +z (the normal); w: 0.
    pub kernel: [Vec4; KERNEL_SIZE],
}

impl AoUniforms {
    /// For a target of `size`; `kernel`: [`kernel`] for the scene's sample count.
    pub fn new(scene: &Scene, size: [u32; 2], kernel: &[Vec4; KERNEL_SIZE]) -> Self {
        let ao = &scene.settings.ambient_occlusion;
        let [width, height] = size.map(|s| s.max(1) as f32);
        let projection = scene.camera.projection(width / height);
        Self {
            view: scene.camera.view(),
            projection,
            radius: ao.radius,
            samples: ao.samples.min(KERNEL_SIZE as u32),
            blur: ao.blur,
            step: ao.resolution.step(),
            target_size: [width, height],
            _pad0: 0,
            _pad1: 0,
            ray: ray(scene, size),
            kernel: *kernel,
        }
    }
}

/// The view-space ray through target pixel `p` at depth 1 for a target of `size`:
/// `p · ray.xy + ray.zw`. x_view / depth = x_ndc / P00 with x_ndc = 2·px / W − 1; y likewise,
/// flipped.
fn ray(scene: &Scene, size: [u32; 2]) -> Vec4 {
    let [width, height] = size.map(|s| s.max(1) as f32);
    let projection = scene.camera.projection(width / height);
    let (px, py) = (projection.x_axis.x, projection.y_axis.y);
    Vec4::new(
        2.0 / (width * px),
        -2.0 / (height * py),
        -1.0 / px,
        1.0 / py,
    )
}

/// What the lit models read to apply A (group 3, binding 1), and at half resolution to upsample
/// it: `AoApply` in shaders/ambient_occlusion.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct AoApplyUniforms {
    pub intensity: f32,
    /// 1: `applies_to: all`.
    pub applies_to_all: u32,
    /// Target pixels per AO texel along each axis: 1 or 2 (half resolution, upsampled).
    pub step: u32,
    /// 0.1 · radius: how far (along the view ray) from a fragment's plane an AO texel still
    /// counts as on its surface.
    pub plane_margin: f32,
}

impl Default for AoApplyUniforms {
    /// A read per pixel that darkens nothing (intensity 0).
    fn default() -> Self {
        Self {
            intensity: 0.0,
            applies_to_all: 0,
            step: 1,
            plane_margin: 0.0,
        }
    }
}

impl AoApplyUniforms {
    pub fn new(ao: &AoSettings) -> Self {
        Self {
            intensity: ao.intensity,
            applies_to_all: u32::from(ao.applies_to == AoTarget::All),
            step: ao.resolution.step(),
            plane_margin: 0.1 * ao.radius,
        }
    }
}

/// The fixed, deterministic kernel for `samples` samples (the entries after them are 0):
/// cosine-weighted directions, so the share of occluded samples estimates the cosine-weighted
/// occlusion the traced reference computes, stratified in cos²θ for exactly this count and
/// spread in azimuth by the golden ratio. Lengths lean towards `radius` (0.5..1 of it,
/// √-distributed): a point sample is only occluded once it has passed an occluder's surface,
/// whereas a traced ray of length `radius` counts any hit along it, so long samples match the
/// reference better (at 0.2..1 the floor at a cube's foot came out 0.05–0.1 too open).
pub fn kernel(samples: u32) -> [Vec4; KERNEL_SIZE] {
    const GOLDEN: f32 = 0.618_034;
    const MIN_LENGTH: f32 = 0.5;
    const PLASTIC: f32 = 0.754_877_7;
    let n = samples.clamp(1, KERNEL_SIZE as u32) as usize;
    std::array::from_fn(|i| {
        if i >= n {
            return Vec4::ZERO;
        }
        let u1 = (i as f32 + 0.5) / n as f32;
        let u2 = (0.5 + GOLDEN * i as f32).fract();
        let u3 = (0.5 + PLASTIC * i as f32).fract();
        let r = u1.sqrt();
        let phi = std::f32::consts::TAU * u2;
        let direction = glam::Vec3::new(r * phi.cos(), r * phi.sin(), (1.0 - u1).sqrt());
        let length = MIN_LENGTH + (1.0 - MIN_LENGTH) * u3.sqrt();
        (direction * length).extend(0.0)
    })
}

const _: () =
    assert!(std::mem::size_of::<AoUniforms>() == 64 + 64 + 16 + 16 + 16 + 16 * KERNEL_SIZE);
const _: () = assert!(std::mem::size_of::<AoApplyUniforms>() == 16);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::layout_check::{assert_same_layout, rust_layout as layout};

    #[test]
    fn the_wgsl_structs_have_the_rust_layouts() {
        use crate::render::shaders::{Module, embedded_source};
        let ssao = embedded_source(Module::AoSsao).source;
        let lit = embedded_source(Module::Scene(crate::render::core::PassKind::Lit(
            crate::shading::ShadingModel::Phong,
        )))
        .source;
        let cases = [
            (
                ssao,
                "AoParams",
                layout!(AoUniforms; view, projection, radius, samples, blur, step, target_size, ray, kernel),
            ),
            (
                lit,
                "AoApply",
                layout!(AoApplyUniforms; intensity, applies_to_all, step, plane_margin),
            ),
        ];
        for (source, name, layout) in cases {
            assert_same_layout(&source, name, layout);
        }
    }

    #[test]
    fn the_kernel_fills_the_unit_hemisphere_about_the_normal() {
        for samples in [4, 16, 23, 64] {
            let kernel = kernel(samples);
            let used = &kernel[..samples as usize];
            for k in used {
                let len = k.truncate().length();
                assert!(k.z > 0.0 && (0.5 - 1e-5..=1.0 + 1e-5).contains(&len), "{k}");
            }
            assert!(kernel[samples as usize..].iter().all(|k| *k == Vec4::ZERO));
            // Cosine-weighted directions: E[cos θ] = 2/3.
            let mean_cos: f32 = used
                .iter()
                .map(|k| k.z / k.truncate().length())
                .sum::<f32>()
                / samples as f32;
            assert!(
                (mean_cos - 2.0 / 3.0).abs() < 0.02,
                "{samples} samples: mean cos θ {mean_cos}"
            );
        }
    }
}
