//! The AO textures and bind groups of one target size and resolution: made the first time AO
//! draws at that size and resolution, then reused (a split view draws two targets of one size,
//! which share them).

use super::passes::{
    AO_DEPTH_FORMAT, AO_FORMAT, AoPipelines, HALF_DEPTH_FORMAT, NORMAL_DEPTH_FORMAT,
};
use crate::render::core::Creator;
use crate::render::core::target::DEPTH_FORMAT;
use crate::scene::AoResolution;

/// One fullscreen AO pass: its label, pipeline, group and targets (one, or the downsample's
/// two).
pub struct FullscreenPass<'a> {
    pub label: &'static str,
    pub pipeline: &'a wgpu::RenderPipeline,
    pub group: &'a wgpu::BindGroup,
    pub targets: [Option<&'a wgpu::TextureView>; 2],
}

/// What follows the pre-pass besides SSAO: at full resolution the square blur, of `raw` into
/// `blurred`; at half the downsample, the separable blur and the upsample.
enum Filter {
    Full { blur_group: wgpu::BindGroup },
    Half(Box<HalfPath>),
}

/// What only the half-resolution path has: the half-size guide, the separable blur's two
/// half-size results and the groups of its passes.
struct HalfPath {
    downsample_group: wgpu::BindGroup,
    /// Normal and depth of each SSAO pixel's source texel (RGBA32F), and the depth alone.
    guide: wgpu::TextureView,
    guide_depth: wgpu::TextureView,
    across_group: wgpu::BindGroup,
    /// After the blur along rows.
    across: wgpu::TextureView,
    down_group: wgpu::BindGroup,
    /// After the blur along columns: the smoothed half-resolution A, its depth and normal
    /// (RGBA32F), what the upsample reads.
    smooth: wgpu::TextureView,
    upsample_group: wgpu::BindGroup,
}

pub struct SizedAo {
    pub width: u32,
    pub height: u32,
    pub resolution: AoResolution,
    /// The pre-pass's target, always at the target's size (the upsample's guide at half).
    pub normal_depth: wgpu::TextureView,
    pub depth: wgpu::TextureView,
    /// SSAO's result before the blur, at SSAO's resolution.
    raw: wgpu::TextureView,
    ssao_group: wgpu::BindGroup,
    filter: Filter,
    /// The A the lit models read, at the target's size.
    pub blurred: wgpu::TextureView,
    /// Group 3 of the lit pipelines, with `blurred`.
    pub apply_group: wgpu::BindGroup,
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
        let full = [width, height];
        let working = resolution.working_size(full);
        let mut texture = |label: &str, [width, height]: [u32; 2], format| {
            creator
                .texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: wgpu::Extent3d {
                        width,
                        height,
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
        let normal_depth = texture("AmbientOcclusion::normal_depth", full, NORMAL_DEPTH_FORMAT);
        let depth = texture("AmbientOcclusion::prepass_depth", full, DEPTH_FORMAT);
        let raw = texture("AmbientOcclusion::raw", working, AO_FORMAT);
        let blurred = texture("AmbientOcclusion::blurred", full, AO_FORMAT);
        let half_textures = (resolution == AoResolution::Half).then(|| {
            [
                texture("AmbientOcclusion::half_guide", working, NORMAL_DEPTH_FORMAT),
                texture(
                    "AmbientOcclusion::half_guide_depth",
                    working,
                    HALF_DEPTH_FORMAT,
                ),
                texture("AmbientOcclusion::half_across", working, AO_FORMAT),
                texture("AmbientOcclusion::half_smooth", working, AO_DEPTH_FORMAT),
            ]
        });
        let layouts = inputs.pipelines;
        // A group of the uniforms then `textures`, bindings 1, 2, …
        let mut group =
            |label, layout, textures: &[&wgpu::TextureView]| {
                let mut entries = vec![wgpu::BindGroupEntry {
                    binding: 0,
                    resource: inputs.params.as_entire_binding(),
                }];
                entries.extend(textures.iter().zip(1..).map(|(view, binding)| {
                    wgpu::BindGroupEntry {
                        binding,
                        resource: wgpu::BindingResource::TextureView(view),
                    }
                }));
                creator.bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(label),
                    layout,
                    entries: &entries,
                })
            };
        let pair = &layouts.pair_layout;
        let (ssao_group, filter) = match half_textures {
            None => (
                // The samples read the depth in the normal/depth texture's w.
                group(
                    "AmbientOcclusion::ssao_group",
                    pair,
                    &[&normal_depth, &normal_depth],
                ),
                Filter::Full {
                    blur_group: group("AmbientOcclusion::blur_group", pair, &[&normal_depth, &raw]),
                },
            ),
            Some([guide, guide_depth, across, smooth]) => (
                group(
                    "AmbientOcclusion::ssao_group",
                    pair,
                    &[&guide, &guide_depth],
                ),
                Filter::Half(Box::new(HalfPath {
                    downsample_group: group(
                        "AmbientOcclusion::downsample_group",
                        &layouts.single_layout,
                        &[&normal_depth],
                    ),
                    across_group: group(
                        "AmbientOcclusion::blur_across_group",
                        pair,
                        &[&guide, &raw],
                    ),
                    down_group: group(
                        "AmbientOcclusion::blur_down_group",
                        pair,
                        &[&guide, &across],
                    ),
                    upsample_group: group(
                        "AmbientOcclusion::upsample_group",
                        pair,
                        &[&normal_depth, &smooth],
                    ),
                    guide,
                    guide_depth,
                    across,
                    smooth,
                })),
            ),
        };
        let apply_group = apply_group(creator, inputs.apply_layout, &blurred, inputs.apply_buffer);
        Self {
            width,
            height,
            resolution,
            normal_depth,
            depth,
            raw,
            ssao_group,
            filter,
            blurred,
            apply_group,
        }
    }

    /// The fullscreen passes after the pre-pass, in order: SSAO and the square blur at full
    /// resolution; the downsample, SSAO, the blur across and down, and the upsample at half.
    pub fn fullscreen<'a>(&'a self, pipelines: &'a AoPipelines) -> [Option<FullscreenPass<'a>>; 5] {
        let pass = |label, pipeline, group, target| {
            Some(FullscreenPass {
                label,
                pipeline,
                group,
                targets: [Some(target), None],
            })
        };
        let ssao = pass(
            "AmbientOcclusion::ssao",
            &pipelines.ssao,
            &self.ssao_group,
            &self.raw,
        );
        match &self.filter {
            Filter::Full { blur_group } => [
                ssao,
                pass(
                    "AmbientOcclusion::blur",
                    &pipelines.blur,
                    blur_group,
                    &self.blurred,
                ),
                None,
                None,
                None,
            ],
            Filter::Half(half) => [
                Some(FullscreenPass {
                    label: "AmbientOcclusion::downsample",
                    pipeline: &pipelines.downsample,
                    group: &half.downsample_group,
                    targets: [Some(&half.guide), Some(&half.guide_depth)],
                }),
                ssao,
                pass(
                    "AmbientOcclusion::blur_across",
                    &pipelines.blur_across,
                    &half.across_group,
                    &half.across,
                ),
                pass(
                    "AmbientOcclusion::blur_down",
                    &pipelines.blur_down,
                    &half.down_group,
                    &half.smooth,
                ),
                pass(
                    "AmbientOcclusion::upsample",
                    &pipelines.upsample,
                    &half.upsample_group,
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
