//! The pixel inspector's numbers for the sampled specular ([`SpecularMethod::Sampled`]): the
//! lobe sampled as the GPU samples it, over the renderer's source cube rebuilt on the CPU
//! (`CubeImage::source_of`, checked against the GPU's by tests/environment_maps/source.rs).
//! `SplitSumMaps::specular`'s sampled branches, in their parts.
//!
//! [`SpecularMethod::Sampled`]: crate::scene::environment::SpecularMethod::Sampled

use glam::Vec3;

use super::cube_image::CubeImage;
use super::dfg::{DFG_SAMPLES, dfg_importance_sampled, samples_at};
use super::equirect::rotate_y;
use super::inspect_environment::SpecularParts;
use super::sampled_lobe::{
    SAMPLED_SPECULAR_SAMPLES, SampledLobe, SampledSource, lobe_sample, sample_point,
    sampled_specular, source_texel_solid_angle,
};
use super::split_sum::EnvironmentLobe;
use crate::scene::Material;
use crate::shading::ShadingContext;
use crate::shading::lobes::ggx_alpha;

/// The source cube as the GPU reads it: turned by −rotation, scaled by the intensity.
pub struct TurnedSource<'a> {
    pub cube: &'a CubeImage,
    pub rotation_deg: f32,
    pub intensity: f32,
}

/// The sampled lobe's parts at unit `n` seen along unit `v`, where the lobe can be sampled (the
/// toon spot and Lambert cannot: `None`). All zero where the eye is below the surface, but for
/// Phong, whose lobe about R the GPU samples there too.
pub fn sampled_parts(
    source: &TurnedSource,
    lobe: EnvironmentLobe,
    n: Vec3,
    v: Vec3,
    material: &Material,
    ctx: &ShadingContext,
) -> Option<SpecularParts> {
    let ks = material.specular;
    let n_dot_v = n.dot(v);
    let back_facing = n_dot_v <= 0.0 && lobe != EnvironmentLobe::Phong;
    let blinn = || {
        let exponent = (material.shininess * ctx.blinn_factor).max(0.0);
        SampledLobe::Blinn {
            exponent,
            normalisation: ctx.blinn_normalisation(exponent),
        }
    };
    let (sampled, scale, a, b) = match lobe {
        EnvironmentLobe::Microfacet => {
            let alpha = ggx_alpha(ctx.roughness, material.shininess);
            let [a, b] = if back_facing {
                [0.0, 0.0]
            } else {
                let x = n_dot_v.min(1.0);
                dfg_importance_sampled(x, alpha, samples_at(x, DFG_SAMPLES))
            };
            (SampledLobe::Ggx { alpha }, ks * a + Vec3::splat(b), a, b)
        }
        EnvironmentLobe::Phong => {
            let exponent = material.shininess.max(0.0);
            let normalisation = ctx.phong_normalisation(exponent);
            let lobe = SampledLobe::Phong {
                exponent,
                normalisation,
            };
            (lobe, ks, 0.0, 0.0)
        }
        EnvironmentLobe::Blinn => (blinn(), ks, 0.0, 0.0),
        EnvironmentLobe::BlinnFresnel => {
            // Schlick's F at the mirror direction, as the prefiltered method takes it.
            let m = 1.0 - n_dot_v.max(0.0);
            (blinn(), ks + (Vec3::ONE - ks) * m.powi(5), 0.0, 0.0)
        }
        EnvironmentLobe::None | EnvironmentLobe::ToonSpot => return None,
    };
    let samples = SAMPLED_SPECULAR_SAMPLES;
    let read = |l: Vec3, mip: f32| {
        source.cube.sample(rotate_y(l, -source.rotation_deg), mip) * source.intensity
    };
    let cube = SampledSource {
        read: &read,
        texel_solid_angle: source_texel_solid_angle(source.cube.side()),
        last_mip: (source.cube.mip_count() - 1) as f32,
    };
    let (estimate, above) = if back_facing {
        (Vec3::ZERO, 0)
    } else {
        let above = (0..samples)
            .filter(|&i| lobe_sample(sampled, n, v, sample_point(i, samples)).is_some())
            .count() as u32;
        (sampled_specular(sampled, n, v, &cube), above)
    };
    Some(SpecularParts::Sampled {
        lobe: sampled,
        samples,
        above,
        estimate,
        scale,
        a,
        b,
    })
}
