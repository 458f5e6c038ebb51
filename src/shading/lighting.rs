use std::f32::consts::PI;

use glam::Vec3;

use super::diffuse::DiffuseSpec;
use super::lobes::{LobeInput, LobeSpec};
use crate::scene::{AoTarget, Light, LightKind, Material, OutputMode, RenderSettings, TermView};

/// Where shadows and ambient occlusion come from: the traced reference
/// ([`super::trace::Tracer`]), or anything else that can answer for a surface point (a shadow
/// map read back, for the inspector). The shading code applies the rules of when they count
/// (a light that casts no shadows, an object that receives none, the attached shadow where
/// N·L ≤ 0); a source only answers what reaches the point.
pub trait Occlusion: Sync {
    /// Whether the source shadows lights at all; `false`: V = 1 everywhere.
    fn shadows_on(&self) -> bool;
    /// Whether it occludes the ambient light at all; `false`: A = 1 everywhere.
    fn ambient_occlusion_on(&self) -> bool;
    /// Light `light`'s visibility V ∈ [0, 1] at `point` with unit normal `normal`; `active` is
    /// its place among [`Light::active`] (its slot on the GPU).
    fn light_visibility(&self, active: usize, light: &Light, point: Vec3, normal: Vec3) -> f32;
    /// The AO factor A ∈ [0, 1] at `point` (1: nothing nearby hides the sky).
    fn ambient_occlusion(&self, point: Vec3, normal: Vec3) -> f32;
    /// How the environment's light is traced, where the source traces it (the reference's
    /// [`super::trace::Tracer`]); `None`: the environment is seen from everywhere.
    fn environment_visibility(&self) -> Option<TracedVisibility<'_>> {
        None
    }
}

/// The environment's visibility as an [`Occlusion`] source traces it.
#[derive(Clone, Copy)]
pub struct TracedVisibility<'a> {
    pub visibility: &'a dyn super::ibl::Visibility,
    /// How far rays start off the surface along the normal.
    pub ray_offset: f32,
    /// Monte Carlo samples per evaluation site.
    pub samples: u32,
}

impl std::fmt::Debug for dyn EnvironmentTerm + '_ {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("EnvironmentTerm")
    }
}

impl std::fmt::Debug for dyn Occlusion + '_ {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Occlusion {{ shadows: {}, ambient_occlusion: {} }}",
            self.shadows_on(),
            self.ambient_occlusion_on()
        )
    }
}

/// The environment's light at a surface point through a model's own BRDF: the CPU reference's
/// Monte Carlo estimate (`ibl::EnvironmentReference`), or anything else that can answer.
pub trait EnvironmentTerm: Sync {
    /// The environment's diffuse and specular at `site` (unit normal) for `spec`'s diffuse
    /// form and lobe, the eye at `ctx.camera_position`. A site it cannot estimate (a zero
    /// normal where interpolated normals cancel) gives 0 there, never a panic.
    fn light(
        &self,
        spec: &super::model::ModelSpec,
        site: SurfaceVertex,
        material: &Material,
        ctx: &ShadingContext,
    ) -> EnvironmentLight;
}

/// What an [`EnvironmentTerm`] found at one site.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnvironmentLight {
    pub diffuse: Vec3,
    pub specular: Vec3,
    /// One σ of `diffuse + specular` per channel (0 for an exact source).
    pub sigma: Vec3,
    /// Whether the environment's visibility was traced (rays against the scene): then the
    /// trace is what AO approximates, and AO does not darken these terms again.
    pub traced: bool,
}

/// What every model needs besides the surface: the lights, the eye, and the settings that
/// change the equations.
#[derive(Clone, Copy, Debug)]
pub struct ShadingContext<'a> {
    pub lights: &'a [Light],
    pub camera_position: Vec3,
    /// Blinn-Phong's exponent multiplier k (exponent = shininess × k).
    pub blinn_factor: f32,
    /// Scale Phong's lobe by (n+2)/(2π) and Blinn-Phong's by (e+8)/(8π), e = n·k.
    pub energy_normalised: bool,
    /// Cook–Torrance's GGX α for every material; `None`: from each material's shininess
    /// (see [`super::lobes::ggx_alpha`]).
    pub roughness: Option<f32>,
    /// Toon: the number of diffuse bands, 2..=16.
    pub toon_bands: u32,
    /// Which term the models output.
    pub term: TermView,
    /// Shadows and AO; `None`: nothing is occluded (V = 1, A = 1), as with both off.
    pub occlusion: Option<&'a dyn Occlusion>,
    /// Whether the surface being shaded receives shadows (`Object::receives_shadows`); false:
    /// V = 1 for every light (AO still applies).
    pub receives_shadows: bool,
    /// The environment's light; `None`: no environment (its terms stay 0).
    pub environment: Option<&'a dyn EnvironmentTerm>,
    /// AO's `intensity`: what is drawn is `1 − intensity · (1 − A)`.
    pub ao_intensity: f32,
    /// What AO darkens: the ambient term, or all three.
    pub ao_applies_to: AoTarget,
    /// The most a per-vertex model's vertex colour may be: fixed-function OpenGL's clamp to
    /// 1, on the display's scale — the radiance that shows as white at the tone exposure,
    /// 2^-EV — for light; 1 for the normals, shadow and AO views.
    pub vertex_white: f32,
}

impl Default for ShadingContext<'_> {
    /// No lights, the eye at the origin, and the default settings.
    fn default() -> Self {
        Self::new(&[], Vec3::ZERO, &RenderSettings::default())
    }
}

impl<'a> ShadingContext<'a> {
    /// The context the renderer draws `settings` with (`FrameUniforms::new` is its GPU twin).
    pub fn new(lights: &'a [Light], camera_position: Vec3, settings: &RenderSettings) -> Self {
        Self {
            lights,
            camera_position,
            blinn_factor: settings.blinn_factor.value(),
            energy_normalised: settings.energy_normalised,
            roughness: settings.roughness,
            toon_bands: settings.toon_bands(),
            term: settings.term,
            occlusion: None,
            receives_shadows: true,
            environment: None,
            ao_intensity: settings.ambient_occlusion.intensity,
            ao_applies_to: settings.ambient_occlusion.applies_to,
            vertex_white: if settings.term.encoding(OutputMode::Linear) == OutputMode::Linear {
                1.0 / settings.tone.exposure_ev.exp2()
            } else {
                1.0
            },
        }
    }

    /// Light `light`'s visibility V at `point`, by the shared rules: 1 without shadows, for a
    /// light that casts none and on a surface that receives none; 0 in the attached shadow
    /// (N·L ≤ 0); else what the occlusion source traces.
    pub fn visibility(&self, active: usize, light: &Light, point: Vec3, n: Vec3) -> f32 {
        match self.occlusion {
            Some(source) if source.shadows_on() && light.casts_shadows && self.receives_shadows => {
                let (l, _) = incidence(light, point);
                if n.dot(l) <= 0.0 {
                    0.0
                } else {
                    source.light_visibility(active, light, point, n)
                }
            }
            _ => 1.0,
        }
    }

    /// The AO factor A at `point`: 1 without AO.
    pub fn ambient_occlusion(&self, point: Vec3, n: Vec3) -> f32 {
        match self.occlusion {
            Some(source) if source.ambient_occlusion_on() => source.ambient_occlusion(point, n),
            _ => 1.0,
        }
    }

    /// `terms` darkened by the AO factor `a`: `1 − intensity · (1 − a)` times the ambient term,
    /// or all three (`applies_to: all`).
    pub fn apply_ambient_occlusion(&self, terms: LightingTerms, a: f32) -> LightingTerms {
        let d = 1.0 - self.ao_intensity * (1.0 - a);
        match self.ao_applies_to {
            // The environment's diffuse is light from everywhere, as the ambient is.
            AoTarget::Ambient => LightingTerms {
                ambient: d * terms.ambient,
                env_diffuse: d * terms.env_diffuse,
                ..terms
            },
            AoTarget::All => terms.scaled(d),
        }
    }

    /// Phong's lobe factor: (n+2)/(2π) when energy-normalised, else 1.
    pub fn phong_normalisation(&self, shininess: f32) -> f32 {
        if self.energy_normalised {
            (shininess + 2.0) / (2.0 * PI)
        } else {
            1.0
        }
    }

    /// Blinn-Phong's lobe factor for the exponent e = n·k actually used: (e+8)/(8π) when
    /// energy-normalised, else 1.
    pub fn blinn_normalisation(&self, exponent: f32) -> f32 {
        if self.energy_normalised {
            (exponent + 8.0) / (8.0 * PI)
        } else {
            1.0
        }
    }
}

/// A point on a surface in world space, with its unit normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceVertex {
    pub position: Vec3,
    pub normal: Vec3,
}

/// A world-space triangle, as the rasteriser sees it.
pub type Triangle = [SurfaceVertex; 3];

/// The three terms of a Phong-style model, summed over all lights.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightingTerms {
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
    /// The environment's diffuse and specular (zero without one).
    pub env_diffuse: Vec3,
    pub env_specular: Vec3,
}

impl LightingTerms {
    pub fn total(&self) -> Vec3 {
        self.ambient + self.diffuse + self.specular + self.env_diffuse + self.env_specular
    }

    /// Each term times `weight` (a vertex's share of a pixel).
    pub fn scaled(self, weight: f32) -> Self {
        Self {
            ambient: weight * self.ambient,
            diffuse: weight * self.diffuse,
            specular: weight * self.specular,
            env_diffuse: weight * self.env_diffuse,
            env_specular: weight * self.env_specular,
        }
    }
}

impl std::ops::Add for LightingTerms {
    type Output = Self;

    fn add(self, other: Self) -> Self {
        Self {
            ambient: self.ambient + other.ambient,
            diffuse: self.diffuse + other.diffuse,
            specular: self.specular + other.specular,
            env_diffuse: self.env_diffuse + other.env_diffuse,
            env_specular: self.env_specular + other.env_specular,
        }
    }
}

impl std::iter::Sum for LightingTerms {
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::default(), |sum, t| sum + t)
    }
}

/// `max(cos, 0)^exponent`, with a zero lobe for a surface facing away; `pow(0, 0)` stays 0 so
/// an exponent of 0 does not light the back of the lobe.
pub fn specular_power(cos: f32, exponent: f32) -> f32 {
    if cos <= 0.0 { 0.0 } else { cos.powf(exponent) }
}

/// Where light `light` comes from at `point` and how much of it arrives: the unit vector L
/// towards the light and the factor that scales all three of its terms.
///
/// - point: `L = normalize(position − p)`, factor `I / (kc + kl·d + kq·d²)`, d = |position − p|,
///   I the light's intensity;
/// - directional: `L = −normalize(direction)`, factor I;
/// - spot: as point, times `clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1)^falloff`
///   with `cos θ = dot(−L, normalize(direction))`.
///
/// `incidence` in `shaders/common.wgsl` is the same function.
pub fn incidence(light: &Light, point: Vec3) -> (Vec3, f32) {
    if light.kind == LightKind::Directional {
        return (-light.unit_direction(), light.intensity);
    }
    let to_light = light.position - point;
    let l = to_light.normalize_or_zero();
    let mut factor = light.intensity * light.attenuation.factor(to_light.length());
    if light.kind == LightKind::Spot {
        factor *= light.spot_factor((-l).dot(light.unit_direction()));
    }
    (l, factor)
}

/// One light's share of the lighting at a point: where it comes from, how much of it arrives,
/// and the three terms it adds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightContribution {
    /// Its index in the scene's light list.
    pub light: usize,
    /// Unit vector towards the light.
    pub l: Vec3,
    pub n_dot_l: f32,
    /// The [`incidence`] factor f (intensity, attenuation and spot cone) that scales all three
    /// terms.
    pub factor: f32,
    /// Its visibility V ([`ShadingContext::visibility`]): it scales diffuse and specular only.
    pub visibility: f32,
    /// What the diffuse form made of N·L (N·L itself for Lambert), 0 where N·L ≤ 0.
    pub diffuse_factor: f32,
    /// The lobe's reflectance per channel ([`LobeSpec::eval`]), 0 where N·L ≤ 0.
    pub lobe: Vec3,
    pub terms: LightingTerms,
}

/// Each enabled light's contribution at `point` with unit normal `n`, for the lobe and
/// diffuse form given. Ambient is `f·Ka·La`, as in OpenGL's fixed function (attenuated too);
/// diffuse `f·V·diffuse(N·L)·Kd·Ld` and specular `f·V·lobe·Ls` only count where N·L > 0, so a
/// face turned away from a light gets none of its highlight; V is the light's visibility
/// (shadows), which leaves its ambient alone. `light_terms` in
/// `shaders/lighting.wgsl` is the same loop.
pub fn light_contributions(
    point: Vec3,
    n: Vec3,
    material: &Material,
    ctx: &ShadingContext,
    lobe: &LobeSpec,
    diffuse: &DiffuseSpec,
) -> Vec<LightContribution> {
    let v = (ctx.camera_position - point).normalize_or_zero();
    Light::active_indexed(ctx.lights)
        .enumerate()
        .map(|(active, (index, light))| {
            let (l, factor) = incidence(light, point);
            let n_dot_l = n.dot(l);
            let (diffuse_factor, lobe) = if n_dot_l > 0.0 {
                let input = LobeInput {
                    n,
                    l,
                    v,
                    material,
                    ctx,
                };
                ((diffuse.eval)(n_dot_l, ctx), (lobe.eval)(&input))
            } else {
                (0.0, Vec3::ZERO)
            };
            let visibility = ctx.visibility(active, light, point, n);
            let lit = factor * visibility;
            LightContribution {
                light: index,
                l,
                n_dot_l,
                factor,
                visibility,
                diffuse_factor,
                lobe,
                terms: LightingTerms {
                    ambient: factor * material.ambient * light.ambient,
                    diffuse: lit * diffuse_factor * material.diffuse * light.diffuse,
                    specular: lit * lobe * light.specular,
                    ..LightingTerms::default()
                },
            }
        })
        .collect()
}

/// The three terms summed over the lights ([`light_contributions`]).
pub fn light_terms(
    point: Vec3,
    n: Vec3,
    material: &Material,
    ctx: &ShadingContext,
    lobe: &LobeSpec,
    diffuse: &DiffuseSpec,
) -> LightingTerms {
    sum_terms(&light_contributions(point, n, material, ctx, lobe, diffuse))
}

/// The lights' terms added up.
pub fn sum_terms(contributions: &[LightContribution]) -> LightingTerms {
    contributions.iter().map(|c| c.terms).sum()
}

/// Schlick's Fresnel approximation per channel, `F0 + (1 − F0)·(1 − V·H)^5`, with H the half
/// vector (`V·H` clamped at 0; a zero H, light exactly opposite the eye, gives V·H = 0).
pub fn schlick_fresnel(f0: Vec3, l: Vec3, v: Vec3) -> Vec3 {
    let h = (l + v).normalize_or_zero();
    let v_dot_h = v.dot(h).max(0.0);
    let m = 1.0 - v_dot_h;
    let m2 = m * m;
    f0 + (Vec3::ONE - f0) * (m2 * m2 * m)
}

/// `v − 2(n·v)n`, as GLSL and WGSL define `reflect`.
pub fn reflect(v: Vec3, n: Vec3) -> Vec3 {
    v - 2.0 * n.dot(v) * n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Attenuation, LightKind, MAX_LIGHTS};
    use crate::shading::diffuse::LAMBERT;
    use crate::shading::lobes::NONE;

    /// Ka = Kd = 1, no specular: the terms are the light's colours times its factor and N·L.
    fn matte() -> Material {
        Material {
            name: "matte".into(),
            ambient: Vec3::ONE,
            diffuse: Vec3::ONE,
            specular: Vec3::ZERO,
            shininess: 1.0,
            emission: glam::Vec3::ZERO,
        }
    }

    fn terms_at(light: Light, point: Vec3) -> LightingTerms {
        let lights = [light];
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 5.0, 5.0),
            ..ShadingContext::default()
        };
        light_terms(point, Vec3::Y, &matte(), &ctx, &NONE, &LAMBERT)
    }

    /// A spot 2 units above the origin, shining straight down, inner 30°, outer 60°.
    fn spot(falloff: f32, attenuation: Attenuation) -> Light {
        Light {
            kind: LightKind::Spot,
            position: Vec3::new(0.0, 2.0, 0.0),
            direction: Vec3::new(0.0, -3.0, 0.0),
            ambient: Vec3::splat(0.5),
            diffuse: Vec3::ONE,
            inner_cone: 30.0,
            outer_cone: 60.0,
            falloff,
            attenuation,
            ..Light::default()
        }
    }

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() < 1e-5
    }

    #[test]
    fn point_attenuation_by_hand() {
        // Light 2 units above the surface, head on: N·L = 1, d = 2.
        // factor = 1 / (1 + 0.5·2 + 0.25·2²) = 1 / 3.
        // ambient = 0.3 / 3 = 0.1 (attenuated, as in OpenGL); diffuse = 1 · 1 / 3.
        let light = Light {
            position: Vec3::new(0.0, 2.0, 0.0),
            ambient: Vec3::splat(0.3),
            diffuse: Vec3::ONE,
            attenuation: Attenuation {
                constant: 1.0,
                linear: 0.5,
                quadratic: 0.25,
            },
            ..Light::default()
        };
        let t = terms_at(light, Vec3::ZERO);
        assert!(close(t.ambient.x, 0.1), "{t:?}");
        assert!(close(t.diffuse.x, 1.0 / 3.0), "{t:?}");
    }

    #[test]
    fn default_attenuation_leaves_light_undimmed() {
        // (1, 0, 0): factor 1 at any distance; 10 units away, head on, diffuse = 1.
        let light = Light {
            position: Vec3::new(0.0, 10.0, 0.0),
            ..Light::default()
        };
        let t = terms_at(light, Vec3::ZERO);
        assert!(close(t.diffuse.x, 1.0), "{t:?}");
        assert!(close(t.ambient.x, 1.0), "{t:?}");
    }

    #[test]
    fn directional_ignores_position_and_attenuation() {
        // direction (0, −1, −1): L = (0, 1, 1)/√2, N·L = 1/√2 = 0.707107 anywhere; the
        // attenuation (0, 0, 1) would be 1/d² for a point light but does not apply.
        let light = Light {
            kind: LightKind::Directional,
            position: Vec3::new(50.0, 50.0, 50.0),
            direction: Vec3::new(0.0, -1.0, -1.0),
            ambient: Vec3::splat(0.2),
            attenuation: Attenuation {
                constant: 0.0,
                linear: 0.0,
                quadratic: 1.0,
            },
            ..Light::default()
        };
        for point in [Vec3::ZERO, Vec3::new(100.0, -50.0, 3.0)] {
            let t = terms_at(light.clone(), point);
            assert!(close(t.diffuse.x, std::f32::consts::FRAC_1_SQRT_2), "{t:?}");
            assert!(close(t.ambient.x, 0.2), "{t:?}");
        }
    }

    #[test]
    fn spot_cone_by_hand() {
        let none = Attenuation::default();
        // Straight below: θ = 0, inside the inner cone: spot = 1, N·L = 1.
        let t = terms_at(spot(1.0, none), Vec3::ZERO);
        assert!(close(t.diffuse.x, 1.0) && close(t.ambient.x, 0.5), "{t:?}");
        // (1, 0, 0): tan θ = 1/2, θ = 26.57° < 30°: spot = 1, N·L = cos θ = 2/√5 = 0.894427.
        let t = terms_at(spot(1.0, none), Vec3::new(1.0, 0.0, 0.0));
        assert!(close(t.diffuse.x, 0.894_427), "{t:?}");
        // (2, 0, 0): θ = 45°, between the cones:
        // spot = (cos 45° − cos 60°) / (cos 30° − cos 60°) = (0.707107 − 0.5) / (0.866025 − 0.5)
        //      = 0.565826; diffuse = N·L · spot = 0.707107 · 0.565826 = 0.400100;
        // ambient = 0.5 · 0.565826 = 0.282913.
        let t = terms_at(spot(1.0, none), Vec3::new(2.0, 0.0, 0.0));
        assert!(close(t.diffuse.x, 0.400_100), "{t:?}");
        assert!(close(t.ambient.x, 0.282_913), "{t:?}");
        // falloff 2: spot = 0.565826² = 0.320159; diffuse = 0.707107 · 0.320159 = 0.226387.
        let t = terms_at(spot(2.0, none), Vec3::new(2.0, 0.0, 0.0));
        assert!(close(t.diffuse.x, 0.226_387), "{t:?}");
        // (4, 0, 0): tan θ = 2, θ = 63.4° > 60°: nothing at all, not even ambient.
        let t = terms_at(spot(1.0, none), Vec3::new(4.0, 0.0, 0.0));
        assert_eq!(t, LightingTerms::default());
    }

    #[test]
    fn spot_is_attenuated_like_a_point_light() {
        // (2, 0, 0) again: d = 2√2, d² = 8; factor = 1 / (1 + 0.125 · 8) = 0.5;
        // diffuse = 0.400100 · 0.5 = 0.200050.
        let attenuation = Attenuation {
            constant: 1.0,
            linear: 0.0,
            quadratic: 0.125,
        };
        let t = terms_at(spot(1.0, attenuation), Vec3::new(2.0, 0.0, 0.0));
        assert!(close(t.diffuse.x, 0.200_050), "{t:?}");
    }

    #[test]
    fn equal_cones_give_a_hard_edge() {
        // inner = outer = 45°: full light at θ just under 45° (x = 1.9), none just over (2.1).
        let light = Light {
            inner_cone: 45.0,
            outer_cone: 45.0,
            ..spot(1.0, Attenuation::default())
        };
        let inside = terms_at(light.clone(), Vec3::new(1.9, 0.0, 0.0));
        assert!(close(inside.ambient.x, 0.5), "{inside:?}");
        let outside = terms_at(light, Vec3::new(2.1, 0.0, 0.0));
        assert_eq!(outside, LightingTerms::default());
    }

    #[test]
    fn disabled_lights_add_nothing_and_take_no_slot() {
        let off = Light {
            enabled: false,
            ..Light::default()
        };
        assert_eq!(terms_at(off.clone(), Vec3::ZERO), LightingTerms::default());
        // One disabled light and MAX_LIGHTS enabled ones: all enabled ones shine.
        let mut lights = vec![off];
        lights.extend((0..MAX_LIGHTS).map(|_| Light::default()));
        assert_eq!(Light::active(&lights).count(), MAX_LIGHTS);
        assert!(Light::active(&lights).all(|l| l.enabled));
    }
}
