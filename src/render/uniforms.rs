//! GPU-side structs. Layouts mirror the structs in `shaders/common.wgsl`; explicit padding
//! keeps them std140/WGSL-uniform compatible, and the size checks below catch drift.

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3, Vec4};

use crate::scene::{Light, MAX_LIGHTS, Material, OutputMode, Scene, Transform};

/// One enabled light; `Light` in common.wgsl. 112 bytes: six vec4s and four scalars.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct LightUniform {
    /// xyz: position (point, spot); w: 1.
    pub position: Vec4,
    /// xyz: unit direction the light shines in (directional, spot); w: 0.
    pub direction: Vec4,
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    /// x, y, z: constant, linear, quadratic attenuation; w: the light's intensity (the shader
    /// scales the incidence factor by it).
    pub attenuation: Vec4,
    /// `LIGHT_*` in the WGSL prelude: [`LightKind::id`](crate::scene::LightKind::id).
    pub kind: u32,
    /// Spot: cos of the inner and outer cone half-angles, and the fall-off exponent.
    pub cos_inner: f32,
    pub cos_outer: f32,
    pub falloff: f32,
}

impl From<&Light> for LightUniform {
    fn from(light: &Light) -> Self {
        let (cos_inner, cos_outer) = light.cone_cosines();
        Self {
            position: light.position.extend(1.0),
            direction: light.unit_direction().extend(0.0),
            ambient: light.ambient.extend(0.0),
            diffuse: light.diffuse.extend(0.0),
            specular: light.specular.extend(0.0),
            attenuation: Vec3::from_array(light.attenuation.to_array()).extend(light.intensity),
            kind: light.kind.id(),
            cos_inner,
            cos_outer,
            falloff: light.falloff,
        }
    }
}

/// Per-frame values: camera, lights and settings. Group 0, binding 0.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct FrameUniforms {
    pub view_proj: Mat4,
    pub camera_position: Vec4,
    pub lights: [LightUniform; MAX_LIGHTS],
    pub light_count: u32,
    /// `OUTPUT_*` in the WGSL prelude: [`OutputMode::id`](crate::scene::OutputMode::id).
    pub output_mode: u32,
    pub blinn_factor: f32,
    /// 1: scale the Phong and Blinn-Phong lobes by their energy normalisation.
    pub energy_normalised: u32,
    /// Cook–Torrance's GGX α, already clamped; negative: derive it from each shininess.
    pub roughness: f32,
    /// Toon: diffuse bands, already clamped to 2..=16.
    pub toon_bands: u32,
    /// `TERM_*` in the WGSL prelude: [`TermView::id`](crate::scene::TermView::id).
    pub term: u32,
    /// `settings.radiosity.exposure`: what the radiosity views multiply B by.
    pub radiosity_exposure: f32,
    /// The most a per-vertex model's vertex colour may be: the radiance that shows as white at
    /// the tone exposure (2^-EV) for light, 1 for the normals, shadow and AO views.
    pub vertex_white: f32,
    pub _pad0: u32,
    pub _pad1: u32,
    pub _pad2: u32,
    /// Off here; the environment feature writes its own over it once it knows whether its
    /// maps are bound ([`FrameUniforms::ENVIRONMENT_OFFSET`]).
    pub environment: EnvironmentUniform,
}

/// How the lit models read the environment's maps; `EnvironmentLight` in common.wgsl.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct EnvironmentUniform {
    /// x, y: cos and sin of the rotation about +Y; z: the intensity; w: the prefiltered
    /// chain's last mip.
    pub turn: Vec4,
    /// x: the lobe cube's last mip; y: log2 of its mip 0's exponent; z: the source cube's
    /// last mip; w: log2 of a source mip-0 texel's mean solid angle, 4π / (6·side²).
    pub lobe: Vec4,
    /// 1: an environment lights the scene.
    pub on: u32,
    /// 1: the diffuse's irradiance from [`EnvironmentUniform::sh`], 0: the irradiance cube.
    pub sh9: u32,
    /// 1: the specular is the model's lobe sampled
    /// ([`crate::scene::environment::SpecularMethod::Sampled`]).
    pub sampled: u32,
    pub _pad: u32,
    /// The SH9 coefficients of the unturned environment, each already times its band's
    /// factor Â_l (so E(n) = Σ sh_k·Y_k(n)); xyz per channel.
    pub sh: [Vec4; 9],
}

impl FrameUniforms {
    pub fn new(scene: &Scene, aspect: f32) -> Self {
        // Only the enabled lights go to the GPU (the ones the CPU reference loops over).
        let mut lights = [LightUniform::default(); MAX_LIGHTS];
        let mut light_count = 0;
        for (slot, light) in lights.iter_mut().zip(Light::active(&scene.lights)) {
            *slot = light.into();
            light_count += 1;
        }
        Self {
            view_proj: scene.camera.view_projection(aspect),
            camera_position: scene.camera.position.extend(1.0),
            lights,
            light_count,
            output_mode: scene.settings.output.id(),
            blinn_factor: scene.settings.blinn_factor.value(),
            energy_normalised: u32::from(scene.settings.energy_normalised),
            roughness: scene.settings.roughness().unwrap_or(-1.0),
            toon_bands: scene.settings.toon_bands(),
            term: scene.settings.term.id(),
            radiosity_exposure: scene.settings.radiosity.exposure,
            vertex_white: if scene.settings.term.encoding(OutputMode::Linear) == OutputMode::Linear
            {
                (-scene.settings.tone.exposure_ev).exp2()
            } else {
                1.0
            },
            _pad0: 0,
            _pad1: 0,
            _pad2: 0,
            environment: EnvironmentUniform::default(),
        }
    }

    /// Where [`FrameUniforms::environment`] starts in the buffer.
    pub const ENVIRONMENT_OFFSET: u64 = std::mem::offset_of!(FrameUniforms, environment) as u64;
}

/// Per-object values: transform and material. Group 1, binding 0, at a dynamic offset.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct ObjectUniforms {
    pub model: Mat4,
    /// Inverse transpose of the model matrix's 3×3 part, stored as a 4×4 to avoid mat3 padding.
    pub normal_matrix: Mat4,
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub shininess: f32,
    /// 1: shadows fall on it; 0: V = 1 for every light (`receives_shadows: false`).
    pub receives_shadows: u32,
    pub _pad: [f32; 2],
}

impl ObjectUniforms {
    pub fn new(transform: &Transform, material: &Material) -> Self {
        Self {
            model: transform.matrix(),
            normal_matrix: Mat4::from_mat3(transform.normal_matrix()),
            ambient: material.ambient.extend(0.0),
            diffuse: material.diffuse.extend(0.0),
            specular: material.specular.extend(0.0),
            shininess: material.shininess,
            receives_shadows: 1,
            _pad: [0.0; 2],
        }
    }

    /// An unlit object of one colour (light markers); unlit.wgsl reads `ambient`.
    pub fn unlit(transform: &Transform, colour: Vec3) -> Self {
        let material = Material {
            name: String::new(),
            ambient: colour,
            diffuse: Vec3::ZERO,
            specular: Vec3::ZERO,
            shininess: 0.0,
            emission: glam::Vec3::ZERO,
        };
        Self::new(transform, &material)
    }
}

const _: () = assert!(std::mem::size_of::<LightUniform>() == 112);
const _: () = assert!(std::mem::offset_of!(LightUniform, attenuation) == 80);
const _: () = assert!(std::mem::offset_of!(LightUniform, kind) == 96);
const _: () = assert!(std::mem::offset_of!(LightUniform, falloff) == 108);
const _: () = assert!(
    std::mem::size_of::<FrameUniforms>() == 64 + 16 + 112 * MAX_LIGHTS + 16 + 16 + 16 + 192
);
const _: () = assert!(std::mem::size_of::<EnvironmentUniform>() == 48 + 144);
const _: () =
    assert!(std::mem::offset_of!(FrameUniforms, roughness) == 64 + 16 + 112 * MAX_LIGHTS + 16);
const _: () = assert!(std::mem::size_of::<ObjectUniforms>() == 192);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::layout_check::{assert_same_layout, rust_layout as layout};

    #[test]
    fn the_wgsl_structs_have_the_rust_layouts() {
        use crate::render::shaders::{Module, embedded_source};
        let source = embedded_source(Module::Scene(crate::render::core::PassKind::Lit(
            crate::shading::ShadingModel::CookTorrance,
        )))
        .source;
        let rust = [
            (
                "Light",
                layout!(LightUniform; position, direction, ambient, diffuse, specular,
                    attenuation, kind, cos_inner, cos_outer, falloff),
            ),
            (
                "Frame",
                layout!(FrameUniforms; view_proj, camera_position, lights, light_count,
                    output_mode, blinn_factor, energy_normalised, roughness, toon_bands, term,
                    radiosity_exposure, vertex_white, environment),
            ),
            (
                "EnvironmentLight",
                layout!(EnvironmentUniform; turn, lobe, on, sh9, sampled, sh),
            ),
            (
                "Object",
                layout!(ObjectUniforms; model, normal_matrix, ambient, diffuse, specular,
                    shininess, receives_shadows),
            ),
        ];
        for (name, layout) in rust {
            assert_same_layout(&source, name, layout);
        }
    }
    use crate::scene::{Attenuation, LightKind, TermView};

    #[test]
    fn only_enabled_lights_reach_the_gpu() {
        let scene = Scene {
            lights: vec![
                Light {
                    enabled: false,
                    ..Light::default()
                },
                Light {
                    kind: LightKind::Spot,
                    direction: Vec3::new(0.0, -2.0, 0.0),
                    inner_cone: 60.0,
                    outer_cone: 90.0,
                    falloff: 3.0,
                    attenuation: Attenuation {
                        constant: 0.5,
                        linear: 0.25,
                        quadratic: 0.125,
                    },
                    ..Light::default()
                },
            ],
            ..Scene::default()
        };
        let frame = FrameUniforms::new(&scene, 1.0);
        assert_eq!(frame.light_count, 1);
        let spot = frame.lights[0];
        assert_eq!(spot.kind, 2);
        // Normalised: (0, −2, 0) → (0, −1, 0); cos 60° = 0.5, cos 90° = 0.
        assert_eq!(spot.direction, Vec4::new(0.0, -1.0, 0.0, 0.0));
        assert!((spot.cos_inner - 0.5).abs() < 1e-6 && spot.cos_outer.abs() < 1e-6);
        // w: the intensity (1 by default).
        assert_eq!(spot.attenuation, Vec4::new(0.5, 0.25, 0.125, 1.0));
        assert_eq!(spot.falloff, 3.0);
    }

    #[test]
    fn settings_reach_the_frame_uniforms() {
        let mut scene = Scene::default();
        let frame = FrameUniforms::new(&scene, 1.0);
        assert_eq!(
            (
                frame.energy_normalised,
                frame.roughness,
                frame.toon_bands,
                frame.term
            ),
            (0, -1.0, 4, 0),
            "defaults: unnormalised, α from shininess, 4 bands, full"
        );
        scene.settings.energy_normalised = true;
        scene.settings.roughness = Some(5.0);
        scene.settings.toon_bands = 1;
        scene.settings.term = TermView::Normals;
        let frame = FrameUniforms::new(&scene, 1.0);
        assert_eq!(
            (
                frame.energy_normalised,
                frame.roughness,
                frame.toon_bands,
                frame.term
            ),
            (1, 1.0, 2, 4)
        );
    }
}
