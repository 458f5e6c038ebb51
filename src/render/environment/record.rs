//! Recording a preparation: every pass, in order, each timed under one span
//! ([`super::ENVIRONMENT_SPAN`]). Nothing is made here.

use super::ENVIRONMENT_SPAN;
use super::pipelines::Pipelines;
use super::settings::LOBE_FIRST_BLOCKS;
use super::textures::SizedMaps;
use super::uniforms::SLOT;
use crate::render::timing::SpanRecorder;

/// One pass into `target`: for each face in `faces`, a viewport of `extent` at
/// x = face·width, the slot `slot(face)`'s uniforms, one triangle.
#[allow(clippy::too_many_arguments)]
fn strip_pass(
    encoder: &mut wgpu::CommandEncoder,
    spans: &mut SpanRecorder<'_>,
    label: &str,
    target: &wgpu::TextureView,
    pipeline: &wgpu::RenderPipeline,
    group: &wgpu::BindGroup,
    extent: [u32; 2],
    faces: std::ops::Range<u32>,
    slot: impl Fn(u32) -> u32,
) {
    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: target,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: spans.pass(ENVIRONMENT_SPAN),
        occlusion_query_set: None,
        multiview_mask: None,
    });
    pass.set_pipeline(pipeline);
    for face in faces {
        let [w, h] = extent;
        pass.set_viewport((face * w) as f32, 0.0, w as f32, h as f32, 0.0, 1.0);
        pass.set_bind_group(0, group, &[(u64::from(slot(face)) * SLOT) as u32]);
        pass.draw(0..3, 0..1);
    }
}

/// Copies the six faces of `strip`'s mip `mip` into the cube `cube`'s layers at that mip.
fn copy_faces(
    encoder: &mut wgpu::CommandEncoder,
    strip: &wgpu::Texture,
    cube: &wgpu::Texture,
    side: u32,
    mip: u32,
) {
    for face in 0..6 {
        encoder.copy_texture_to_texture(
            wgpu::TexelCopyTextureInfo {
                texture: strip,
                mip_level: mip,
                origin: wgpu::Origin3d {
                    x: face * side,
                    y: 0,
                    z: 0,
                },
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyTextureInfo {
                texture: cube,
                mip_level: mip,
                origin: wgpu::Origin3d {
                    x: 0,
                    y: 0,
                    z: face,
                },
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::Extent3d {
                width: side,
                height: side,
                depth_or_array_layers: 1,
            },
        );
    }
}

/// The irradiance cube, the source cube's chain, the prefiltered chain and the lobe chain, from
/// the uploaded equirect: 3 + (source mips − 1) + (specular mips − 1) + lobe mips passes.
pub(super) fn record_maps(
    encoder: &mut wgpu::CommandEncoder,
    spans: &mut SpanRecorder<'_>,
    pipelines: &Pipelines,
    maps: &SizedMaps,
) {
    let sizes = maps.sizes;
    let slots = maps.slots;
    strip_pass(
        encoder,
        spans,
        "EnvironmentMaps::moments_pass",
        &maps.moments_view,
        &pipelines.moments,
        &maps.equirect_group,
        [3 * sizes.blocks[0], sizes.blocks[1]],
        0..1,
        |_| slots.moments(),
    );
    let i = sizes.irradiance;
    strip_pass(
        encoder,
        spans,
        "EnvironmentMaps::irradiance_pass",
        &maps.irradiance_strip_view,
        &pipelines.irradiance,
        &maps.moments_group,
        [i, i],
        0..6,
        |f| slots.irradiance(f),
    );
    copy_faces(encoder, &maps.irradiance_strip, &maps.irradiance, i, 0);
    let s = sizes.specular;
    strip_pass(
        encoder,
        spans,
        "EnvironmentMaps::to_cube_pass",
        &maps.strip_views[0],
        &pipelines.to_cube,
        &maps.equirect_group,
        [s, s],
        0..6,
        |f| slots.source_face(f),
    );
    copy_faces(encoder, &maps.strip, &maps.source, s, 0);
    for mip in 1..sizes.source_mips {
        strip_pass(
            encoder,
            spans,
            "EnvironmentMaps::downsample_pass",
            &maps.strip_views[mip as usize],
            &pipelines.downsample,
            &maps.downsample_groups[mip as usize - 1],
            [s >> mip; 2],
            0..6,
            |f| slots.downsample(mip, f),
        );
        copy_faces(encoder, &maps.strip, &maps.source, s >> mip, mip);
    }
    // α = 0 is the mirror: the source itself, copied (a filtered read at a texel's centre may
    // still weigh a neighbour by up to 1/256 on hardware with 8-bit filter weights).
    encoder.copy_texture_to_texture(
        maps.source.as_image_copy(),
        maps.prefiltered.as_image_copy(),
        wgpu::Extent3d {
            width: s,
            height: s,
            depth_or_array_layers: 6,
        },
    );
    for mip in 1..sizes.specular_mips {
        strip_pass(
            encoder,
            spans,
            "EnvironmentMaps::prefilter_pass",
            &maps.strip_views[mip as usize],
            &pipelines.prefilter,
            &maps.prefilter_group,
            [s >> mip; 2],
            0..6,
            |f| slots.prefilter(mip, f),
        );
        copy_faces(encoder, &maps.strip, &maps.prefiltered, s >> mip, mip);
    }
    for mip in 0..sizes.lobe_mips {
        let side = sizes.lobe >> mip;
        let (pipeline, group) = if mip == 0 {
            (&pipelines.lobe_grid, &maps.prefilter_group)
        } else if mip < LOBE_FIRST_BLOCKS {
            (&pipelines.lobe_texels, &maps.equirect_group)
        } else {
            (&pipelines.lobe_blocks, &maps.moments_group)
        };
        strip_pass(
            encoder,
            spans,
            "EnvironmentMaps::lobe_pass",
            &maps.strip_views[mip as usize],
            pipeline,
            group,
            [side; 2],
            0..6,
            |f| slots.lobe(mip, f),
        );
        copy_faces(encoder, &maps.strip, &maps.lobe, side, mip);
    }
}

/// The DFG table: one pass, once per [`super::EnvironmentMaps`] (it depends on no image).
pub(super) fn record_dfg(
    encoder: &mut wgpu::CommandEncoder,
    spans: &mut SpanRecorder<'_>,
    pipelines: &Pipelines,
    view: &wgpu::TextureView,
    group: &wgpu::BindGroup,
    size: u32,
) {
    strip_pass(
        encoder,
        spans,
        "EnvironmentMaps::dfg_pass",
        view,
        &pipelines.dfg,
        group,
        [size, size],
        0..1,
        |_| 0,
    );
}
