//! GPU-side structs. Layouts mirror the structs in `shaders/common.wgsl`; explicit padding
//! keeps them std140/WGSL-uniform compatible, and the size checks below catch drift.

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3, Vec4};

use crate::scene::{Light, MAX_LIGHTS, Material, OutputMode, Scene, Transform};

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct LightUniform {
    pub position: Vec4,
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
}

impl From<&Light> for LightUniform {
    fn from(light: &Light) -> Self {
        Self {
            position: light.position.extend(1.0),
            ambient: light.ambient.extend(0.0),
            diffuse: light.diffuse.extend(0.0),
            specular: light.specular.extend(0.0),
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
    /// 0 = display values, 1 = linear + sRGB encoding (`OUTPUT_*` in common.wgsl).
    pub output_mode: u32,
    pub blinn_factor: f32,
    pub _pad: u32,
}

impl FrameUniforms {
    pub fn new(scene: &Scene, aspect: f32) -> Self {
        let mut lights = [LightUniform::default(); MAX_LIGHTS];
        for (slot, light) in lights.iter_mut().zip(&scene.lights) {
            *slot = light.into();
        }
        Self {
            view_proj: scene.camera.view_projection(aspect),
            camera_position: scene.camera.position.extend(1.0),
            lights,
            light_count: scene.lights.len().min(MAX_LIGHTS) as u32,
            output_mode: match scene.settings.output {
                OutputMode::Display => 0,
                OutputMode::Linear => 1,
            },
            blinn_factor: scene.settings.blinn_factor.value(),
            _pad: 0,
        }
    }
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
    pub _pad: [f32; 3],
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
            _pad: [0.0; 3],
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
        };
        Self::new(transform, &material)
    }
}

const _: () = assert!(std::mem::size_of::<LightUniform>() == 64);
const _: () = assert!(std::mem::size_of::<FrameUniforms>() == 64 + 16 + 64 * MAX_LIGHTS + 16);
const _: () = assert!(std::mem::size_of::<ObjectUniforms>() == 192);
