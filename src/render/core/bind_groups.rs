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
///
/// Group 0 holds the frame uniforms and, at bindings 1–6, the environment's maps
/// (`shaders/environment_light.wgsl`): WebGPU guarantees four groups and 1–3 are taken, and
/// the environment is frame-wide light as the lights are. Without an environment they are
/// [`SceneLayouts::neutral_environment`]'s black 1×1 maps.
pub struct SceneLayouts {
    pub frame: wgpu::BindGroupLayout,
    pub object: wgpu::BindGroupLayout,
    pub neutral_environment: NeutralEnvironment,
}

impl SceneLayouts {
    pub(crate) fn new(creator: &mut super::Creator<'_>) -> Self {
        let both = wgpu::ShaderStages::VERTEX_FRAGMENT;
        let frame = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("SceneLayouts::frame"),
            entries: &[
                uniform_entry(0, both, false),
                cube_entry(1, both),
                cube_entry(2, both),
                texture_entry(3, both, true),
                cube_entry(4, both),
                sampler_entry(5, both, wgpu::SamplerBindingType::Filtering),
                cube_entry(6, both),
            ],
        });
        let object = creator.bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("SceneLayouts::object"),
            entries: &[uniform_entry(0, both, true)],
        });
        Self {
            frame,
            object,
            neutral_environment: NeutralEnvironment::new(creator),
        }
    }
}

/// The environment's maps as group 0 binds them (bindings 1–6).
#[derive(Clone, Copy)]
pub struct EnvironmentBinding<'a> {
    /// Cube: E(n).
    pub irradiance: &'a wgpu::TextureView,
    /// Cube with mips: the GGX-prefiltered radiance, α = (mip / last mip)².
    pub prefiltered: &'a wgpu::TextureView,
    /// 2D: the split sum's (A, B).
    pub dfg: &'a wgpu::TextureView,
    /// Cube with mips: the cosine-power lobe averages.
    pub lobe: &'a wgpu::TextureView,
    /// Cube with mips: the image resampled, then box-filtered (the sampled lobes read it).
    pub source: &'a wgpu::TextureView,
    /// Trilinear, clamped.
    pub sampler: &'a wgpu::Sampler,
}

/// Black 1×1 maps (wgpu zero-fills a texture never written) for group 0 without an
/// environment: for the warm-up's draws and every frame before one is prepared.
pub struct NeutralEnvironment {
    cube: wgpu::TextureView,
    flat: wgpu::TextureView,
    sampler: wgpu::Sampler,
}

impl NeutralEnvironment {
    fn new(creator: &mut super::Creator<'_>) -> Self {
        let texture = |creator: &mut super::Creator<'_>, label, layers| {
            creator.texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width: 1,
                    height: 1,
                    depth_or_array_layers: layers,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Rgba16Float,
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            })
        };
        let cube = texture(creator, "NeutralEnvironment::cube", 6).create_view(
            &wgpu::TextureViewDescriptor {
                label: Some("NeutralEnvironment::cube_view"),
                dimension: Some(wgpu::TextureViewDimension::Cube),
                ..Default::default()
            },
        );
        let flat = texture(creator, "NeutralEnvironment::flat", 1).create_view(
            &wgpu::TextureViewDescriptor {
                label: Some("NeutralEnvironment::flat_view"),
                ..Default::default()
            },
        );
        let sampler = creator.sampler(&wgpu::SamplerDescriptor {
            label: Some("NeutralEnvironment::sampler"),
            ..Default::default()
        });
        Self {
            cube,
            flat,
            sampler,
        }
    }

    pub fn binding(&self) -> EnvironmentBinding<'_> {
        EnvironmentBinding {
            irradiance: &self.cube,
            prefiltered: &self.cube,
            dfg: &self.flat,
            lobe: &self.cube,
            source: &self.cube,
            sampler: &self.sampler,
        }
    }
}

/// A cube texture of filterable floats at `binding`.
pub fn cube_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: true },
            view_dimension: wgpu::TextureViewDimension::Cube,
            multisampled: false,
        },
        count: None,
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
