//! The scene pass's bind groups, by number, and the layout entries the features build theirs
//! from. A feature that the lit pass reads owns its group's layout and bind groups and hands the
//! layout up to the scene pipelines' layout ([`SceneLayouts`]); nothing below it reaches back.

/// The scene pass's bind groups. The WGSL side declares the same numbers: `common.wgsl` (frame,
/// object), `shadow.wgsl` (shadow maps), `ambient_occlusion.wgsl` (SSAO).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum SceneGroup {
    /// The frame uniforms: camera, lights, settings.
    Frame = 0,
    /// One object's uniforms, at a dynamic offset.
    Object = 1,
    /// The shadow maps the lit models compare with.
    Shadows = 2,
    /// The SSAO result the lit models darken by.
    AmbientOcclusion = 3,
}

impl SceneGroup {
    /// The groups a feature may own, in order after frame and object.
    pub const FEATURES: [SceneGroup; 2] = [SceneGroup::Shadows, SceneGroup::AmbientOcclusion];

    pub const fn index(self) -> u32 {
        self as u32
    }
}

/// The layouts every scene pipeline is made with: the renderer's own groups 0 and 1, and the
/// features' groups from 2 on, each handed in by the feature that owns it.
pub struct SceneLayouts {
    pub frame: wgpu::BindGroupLayout,
    pub object: wgpu::BindGroupLayout,
}

impl SceneLayouts {
    pub(crate) fn new(creator: &mut super::Creator<'_>) -> Self {
        let mut uniform = |label, dynamic| {
            creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(label),
                entries: &[uniform_entry(
                    0,
                    wgpu::ShaderStages::VERTEX_FRAGMENT,
                    dynamic,
                )],
            })
        };
        Self {
            frame: uniform("SceneLayouts::frame", false),
            object: uniform("SceneLayouts::object", true),
        }
    }
}

/// A uniform buffer at `binding`.
pub fn uniform_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
    has_dynamic_offset: bool,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset,
            min_binding_size: None,
        },
        count: None,
    }
}

/// A 2D array of depth textures at `binding`: the shadow maps, read by the lit pass, the PCF
/// bounds' compute pass and the shadow-map preview.
pub fn depth_array_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Depth,
            view_dimension: wgpu::TextureViewDimension::D2Array,
            multisampled: false,
        },
        count: None,
    }
}

/// A storage texture of `format` at `binding` that a compute pass writes.
pub fn write_storage_entry(
    binding: u32,
    format: wgpu::TextureFormat,
    view_dimension: wgpu::TextureViewDimension,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::StorageTexture {
            access: wgpu::StorageTextureAccess::WriteOnly,
            format,
            view_dimension,
        },
        count: None,
    }
}

/// A 2D float texture at `binding`; `filterable: false` for one read with `textureLoad` (32-bit
/// floats then need no filtering feature).
pub fn texture_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
    filterable: bool,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

/// A sampler at `binding`.
pub fn sampler_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
    kind: wgpu::SamplerBindingType,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Sampler(kind),
        count: None,
    }
}
