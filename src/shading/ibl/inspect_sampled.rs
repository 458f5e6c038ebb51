//! The pixel inspector's numbers for the sampled specular ([`SpecularMethod::Sampled`]): the
//! lobe sampled as the GPU samples it, over the renderer's source cube rebuilt on the CPU
//! (`CubeImage::source_of`, checked against the GPU's by tests/environment_maps/source.rs).
//! The lobe, the zero below the surface and the scale are `split_sum`'s own; only the DFG
//! factors differ: the integral itself here, as the inspector's prefiltered rows take it.
//!
//! [`SpecularMethod::Sampled`]: crate::scene::environment::SpecularMethod::Sampled

use glam::{Vec2, Vec3};

use super::cube_image::CubeImage;
use super::dfg::{DFG_SAMPLES, dfg_importance_sampled, samples_at};
use super::equirect::rotate_y;
use super::inspect_environment::SpecularParts;
use super::sampled_lobe::{
    SAMPLED_SPECULAR_SAMPLES, SampledEstimate, SampledLobe, SampledSource, sampled_specular,
    source_texel_solid_angle,
};
use super::split_sum::{EnvironmentLobe, sampled_is_zero, sampled_lobe, sampled_scale};
use crate::scene::Material;
use crate::shading::ShadingContext;

/// The source cube as the GPU reads it: turned by −rotation, scaled by the intensity.
pub struct TurnedSource<'a> {
    pub cube: &'a CubeImage,
    pub rotation_deg: f32,
    pub intensity: f32,
}

/// The sampled lobe's parts at unit `n` seen along unit `v`, where the lobe can be sampled (the
/// toon spot and Lambert cannot: `None`).
pub fn sampled_parts(
    source: &TurnedSource,
    lobe: EnvironmentLobe,
    n: Vec3,
    v: Vec3,
    material: &Material,
    ctx: &ShadingContext,
) -> Option<SpecularParts> {
    let sampled = sampled_lobe(lobe, material, ctx)?;
    let n_dot_v = n.dot(v);
    let zero = sampled_is_zero(lobe, n_dot_v);
    let ab = match sampled {
        SampledLobe::Ggx { alpha } if !zero => {
            let x = n_dot_v.min(1.0);
            Vec2::from(dfg_importance_sampled(x, alpha, samples_at(x, DFG_SAMPLES)))
        }
        _ => Vec2::ZERO,
    };
    let estimate = if zero {
        SampledEstimate {
            radiance: Vec3::ZERO,
            above: 0,
        }
    } else {
        let read = |l: Vec3, mip: f32| {
            source.cube.sample(rotate_y(l, -source.rotation_deg), mip) * source.intensity
        };
        let cube = SampledSource {
            read: &read,
            texel_solid_angle: source_texel_solid_angle(source.cube.side()),
            last_mip: (source.cube.mip_count() - 1) as f32,
        };
        sampled_specular(sampled, n, v, &cube)
    };
    Some(SpecularParts::Sampled {
        lobe: sampled,
        samples: SAMPLED_SPECULAR_SAMPLES,
        above: estimate.above,
        estimate: estimate.radiance,
        scale: sampled_scale(lobe, material.specular, n_dot_v, ab),
        a: ab.x,
        b: ab.y,
    })
}
