//! The pixel inspector's numbers for the sampled specular ([`SpecularMethod::Sampled`]): the
//! lobe sampled as the GPU samples it, over the renderer's source cube rebuilt on the CPU
//! (`CubeImage::source_of`, checked against the GPU's by tests/environment_maps/source.rs).
//! `SplitSumMaps::specular`'s sampled branches, in their parts.
//!
//! [`SpecularMethod::Sampled`]: crate::scene::environment::SpecularMethod::Sampled

use glam::Vec3;

use super::super::dfg::{DFG_SAMPLES, dfg_importance_sampled, samples_at};
use super::super::equirect::rotate_y;
use super::super::sampled_lobe::{
    SAMPLED_SPECULAR_SAMPLES, SampledLobe, SampledSource, lobe_sample, sample_point,
    sampled_specular, source_texel_solid_angle,
};
use super::super::split_sum::EnvironmentLobe;
use super::{Look, SpecularParts};
use crate::scene::Material;
use crate::shading::ShadingContext;
use crate::shading::lobes::ggx_alpha;

impl Look<'_> {
    /// The sampled lobe's parts, where the specular is sampled and the lobe can be (the toon
    /// spot and Lambert cannot: `None`). `SplitSumMaps::specular`'s sampled branches.
    pub(super) fn sampled_parts(
        &self,
        lobe: EnvironmentLobe,
        n: Vec3,
        v: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> Option<SpecularParts> {
        let source = self.source.as_ref()?;
        let ks = material.specular;
        let n_dot_v = n.dot(v);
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
                let x = n_dot_v.clamp(0.0, 1.0);
                let [a, b] = dfg_importance_sampled(x, alpha, samples_at(x, DFG_SAMPLES));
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
                let m = 1.0 - n_dot_v.max(0.0);
                (blinn(), ks + (Vec3::ONE - ks) * m.powi(5), 0.0, 0.0)
            }
            EnvironmentLobe::None | EnvironmentLobe::ToonSpot => return None,
        };
        let samples = SAMPLED_SPECULAR_SAMPLES;
        let back_facing = n_dot_v <= 0.0 && lobe != EnvironmentLobe::Phong;
        let read = |l: Vec3, mip: f32| {
            source.sample(rotate_y(l, -self.rotation_deg), mip) * self.intensity
        };
        let cube = SampledSource {
            read: &read,
            texel_solid_angle: source_texel_solid_angle(source.side()),
            last_mip: (source.mip_count() - 1) as f32,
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
}
