//! The AO textures and bind groups of one target size and resolution, all at SSAO's own
//! resolution (half the target's size by default): made the first time AO draws at that size
//! and resolution, then reused (a split view draws two targets of one size, which share them).

use super::cache::DrawnKey;
use super::passes::{
    AO_DEPTH_FORMAT, AO_FORMAT, AoPipelines, NORMAL_DEPTH_FORMAT, SAMPLE_DEPTH_FORMAT,
};
use crate::render::core::Creator;
use crate::render::core::target::DEPTH_FORMAT;
use crate::scene::AoResolution;

/// One fullscreen AO pass: its label, pipeline, group and target.
pub struct FullscreenPass<'a> {
    pub label: &'static str,
    pub pipeline: &'a wgpu::RenderPipeline,
    pub group: &'a wgpu::BindGroup,
    pub target: &'a wgpu::TextureView,
}

/// The blur's groups: at full resolution the square blur of `raw` into the A the lit models
/// read; at half the separable blur, across into `across`, then down into the A, depth and
/// normal the lit models upsample.
enum Blur {
    Full {
        group: wgpu::BindGroup,
    },
    Half {
        across_group: wgpu::BindGroup,
        across: wgpu::TextureView,
        down_group: wgpu::BindGroup,
    },
}

pub struct SizedAo {
    pub width: u32,
    pub height: u32,
    pub resolution: AoResolution,
    /// The pre-pass's targets and depth buffer, at SSAO's resolution.
    pub normal_depth: wgpu::TextureView,
    pub sample_depth: wgpu::TextureView,
    pub depth: wgpu::TextureView,
    /// SSAO's result before the blur: A and depth (RG32F).
    raw: wgpu::TextureView,
    ssao_group: wgpu::BindGroup,
    blur: Blur,
    /// What the lit models read, at SSAO's resolution: A (R16F) at full; A and depth (RG32F)
    /// at half.
    pub blurred: wgpu::TextureView,
    /// Group 3 of the lit pipelines, with `blurred`.
    pub apply_group: wgpu::BindGroup,
    /// The key `blurred` was last drawn with (see `cache.rs`).
    pub drawn: DrawnKey,
}

/// What a [`SizedAo`] is made from besides its size.
pub struct SizedAoInputs<'a> {
    pub pipelines: &'a AoPipelines,
    pub params: &'a wgpu::Buffer,
    pub apply_layout: &'a wgpu::BindGroupLayout,
    pub apply_buffer: &'a wgpu::Buffer,
}

impl SizedAo {
    pub fn new(
        creator: &mut Creator<'_>,
        (width, height): (u32, u32),
        resolution: AoResolution,
        inputs: &SizedAoInputs<'_>,
    ) -> Self {
        let working = resolution.working_size([width, height]);
        let mut texture = |label: &str, format| {
            creator
                .texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d {
                        width: working[0],
                        height: working[1],
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                        | wgpu::TextureUsages::TEXTURE_BINDING,
                    view_formats: &[],
                })
                .create_view(&Default::default())
        };
        let normal_depth = texture("AmbientOcclusion::normal_depth", NORMAL_DEPTH_FORMAT);
        let sample_depth = texture("AmbientOcclusion::sample_depth", SAMPLE_DEPTH_FORMAT);
        let depth = texture("AmbientOcclusion::prepass_depth", DEPTH_FORMAT);
        let raw = texture("AmbientOcclusion::raw", AO_DEPTH_FORMAT);
        let half = resolution == AoResolution::Half;
        let across = half.then(|| texture("AmbientOcclusion::half_across", AO_DEPTH_FORMAT));
        let blurred = if half {
            texture("AmbientOcclusion::half_smooth", AO_DEPTH_FORMAT)
        } else {
            texture("AmbientOcclusion::blurred", AO_FORMAT)
        };
        // A group of the uniforms then `textures`, bindings 1, 2.
        let mut group = |label, textures: [&wgpu::TextureView; 2]| {
            let [first, second] = textures;
            creator.bind_group(&wgpu::BindGroupDescriptor {
                label: Some(label),
                layout: &inputs.pipelines.pair_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: inputs.params.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::TextureView(first),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::TextureView(second),
                    },
                ],
            })
        };
        let ssao_group = group(
            "AmbientOcclusion::ssao_group",
            [&normal_depth, &sample_depth],
        );
        let blur = match across {
            None => Blur::Full {
                group: group("AmbientOcclusion::blur_group", [&normal_depth, &raw]),
            },
            Some(across) => Blur::Half {
                across_group: group("AmbientOcclusion::blur_across_group", [&normal_depth, &raw]),
                down_group: group(
                    "AmbientOcclusion::blur_down_group",
                    [&normal_depth, &across],
                ),
                across,
            },
        };
        let apply_group = apply_group(creator, inputs.apply_layout, &blurred, inputs.apply_buffer);
        Self {
            width,
            height,
            resolution,
            normal_depth,
            sample_depth,
            depth,
            raw,
            ssao_group,
            blur,
            blurred,
            apply_group,
            drawn: DrawnKey::default(),
        }
    }

    /// The fullscreen passes after the pre-pass, in order: SSAO, then the square blur at full
    /// resolution, the blur across and down at half.
    pub fn fullscreen<'a>(&'a self, pipelines: &'a AoPipelines) -> Vec<FullscreenPass<'a>> {
        let pass = |label, pipeline, group, target| FullscreenPass {
            label,
            pipeline,
            group,
            target,
        };
        let ssao = pass(
            "AmbientOcclusion::ssao",
            &pipelines.ssao,
            &self.ssao_group,
            &self.raw,
        );
        match &self.blur {
            Blur::Full { group } => vec![
                ssao,
                pass(
                    "AmbientOcclusion::blur",
                    &pipelines.blur,
                    group,
                    &self.blurred,
                ),
            ],
            Blur::Half {
                across_group,
                across,
                down_group,
            } => vec![
                ssao,
                pass(
                    "AmbientOcclusion::blur_across",
                    &pipelines.blur_across,
                    across_group,
                    across,
                ),
                pass(
                    "AmbientOcclusion::blur_down",
                    &pipelines.blur_down,
                    down_group,
                    &self.blurred,
                ),
            ],
        }
    }
}

/// The AO group with `ao` as A.
pub fn apply_group(
    creator: &mut Creator<'_>,
    layout: &wgpu::BindGroupLayout,
    ao: &wgpu::TextureView,
    apply: &wgpu::Buffer,
) -> wgpu::BindGroup {
    creator.bind_group(&wgpu::BindGroupDescriptor {
        label: Some("AmbientOcclusion::apply_group"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(ao),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: apply.as_entire_binding(),
            },
        ],
    })
}
