//! Recording a preparation's slices ([`super::slices`]): each a pass over some rows of its
//! target (a scissor) and the copy of those rows into the cube, timed under one span
//! ([`super::ENVIRONMENT_SPAN`]). Nothing is made here.

use std::ops::Range;

use super::ENVIRONMENT_SPAN;
use super::pipelines::Pipelines;
use super::settings::{DFG_TABLE_SIZE, LOBE_FIRST_BLOCKS};
use super::slices::{Slice, Step};
use super::textures::SizedMaps;
use super::uniforms::SLOT;
use crate::render::timing::SpanRecorder;

/// What a slice draws into and with.
pub(super) struct Targets<'a> {
    pub pipelines: &'a Pipelines,
    /// The DFG table's view and group.
    pub dfg: (&'a wgpu::TextureView, &'a wgpu::BindGroup),
    /// The image's maps (none for a plan of the DFG table alone).
    pub maps: Option<&'a SizedMaps>,
}

/// One pass into `target`'s rows `rows`: for each face in `faces`, a viewport of `extent` at
/// x = face·width, the slot `slot(face)`'s uniforms, one triangle; the scissor keeps the rows.
/// The rest of the target is kept (a slice draws a part of it).
#[allow(clippy::too_many_arguments)]
fn strip_pass(
    encoder: &mut wgpu::CommandEncoder,
    spans: &mut SpanRecorder<'_>,
    label: &str,
    target: &wgpu::TextureView,
    pipeline: &wgpu::RenderPipeline,
    group: &wgpu::BindGroup,
    extent: [u32; 2],
    faces: Range<u32>,
    rows: &Range<u32>,
    slot: impl Fn(u32) -> u32,
) {
    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: target,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Load,
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: spans.pass(ENVIRONMENT_SPAN),
        occlusion_query_set: None,
        multiview_mask: None,
    });
    pass.set_pipeline(pipeline);
    let [w, h] = extent;
    pass.set_scissor_rect(0, rows.start, faces.end * w, rows.end - rows.start);
    for face in faces {
        pass.set_viewport((face * w) as f32, 0.0, w as f32, h as f32, 0.0, 1.0);
        pass.set_bind_group(0, group, &[(u64::from(slot(face)) * SLOT) as u32]);
        pass.draw(0..3, 0..1);
    }
}

/// Copies rows `rows` of the six faces of `strip`'s mip `mip` into the cube `cube`'s layers at
/// that mip.
fn copy_faces(
    encoder: &mut wgpu::CommandEncoder,
    strip: &wgpu::Texture,
    cube: &wgpu::Texture,
    side: u32,
    mip: u32,
    rows: &Range<u32>,
) {
    for face in 0..6 {
        encoder.copy_texture_to_texture(
            wgpu::TexelCopyTextureInfo {
                texture: strip,
                mip_level: mip,
                origin: wgpu::Origin3d {
                    x: face * side,
                    y: rows.start,
                    z: 0,
                },
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyTextureInfo {
                texture: cube,
                mip_level: mip,
                origin: wgpu::Origin3d {
                    x: 0,
                    y: rows.start,
                    z: face,
                },
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::Extent3d {
                width: side,
                height: rows.end - rows.start,
                depth_or_array_layers: 1,
            },
        );
    }
}

/// Records `slice`: its rows of its step's pass and their copy (the steps of the irradiance
/// cube, the source cube's chain, the prefiltered chain and the lobe chain, from the uploaded
/// equirect, and the DFG table).
pub(super) fn record_slice(
    encoder: &mut wgpu::CommandEncoder,
    spans: &mut SpanRecorder<'_>,
    targets: &Targets<'_>,
    slice: &Slice,
) {
    let pipelines = targets.pipelines;
    let rows = &slice.rows;
    if slice.step == Step::Dfg {
        let (view, group) = targets.dfg;
        let size = DFG_TABLE_SIZE;
        strip_pass(
            encoder,
            spans,
            "EnvironmentMaps::dfg_pass",
            view,
            &pipelines.dfg,
            group,
            [size, size],
            0..1,
            rows,
            |_| 0,
        );
        return;
    }
    let Some(maps) = targets.maps else {
        return;
    };
    let sizes = maps.sizes;
    let slots = maps.slots;
    let s = sizes.specular;
    match slice.step {
        Step::Dfg => {}
        Step::Moments => strip_pass(
            encoder,
            spans,
            "EnvironmentMaps::moments_pass",
            &maps.moments_view,
            &pipelines.moments,
            &maps.equirect_group,
            [3 * sizes.blocks[0], sizes.blocks[1]],
            0..1,
            rows,
            |_| slots.moments(),
        ),
        Step::Irradiance => {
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
                rows,
                |f| slots.irradiance(f),
            );
            copy_faces(
                encoder,
                &maps.irradiance_strip,
                &maps.irradiance,
                i,
                0,
                rows,
            );
        }
        Step::ToCube => {
            strip_pass(
                encoder,
                spans,
                "EnvironmentMaps::to_cube_pass",
                &maps.strip_views[0],
                &pipelines.to_cube,
                &maps.equirect_group,
                [s, s],
                0..6,
                rows,
                |f| slots.source_face(f),
            );
            copy_faces(encoder, &maps.strip, &maps.source, s, 0, rows);
        }
        Step::Downsample(mip) => {
            strip_pass(
                encoder,
                spans,
                "EnvironmentMaps::downsample_pass",
                &maps.strip_views[mip as usize],
                &pipelines.downsample,
                &maps.downsample_groups[mip as usize - 1],
                [s >> mip; 2],
                0..6,
                rows,
                |f| slots.downsample(mip, f),
            );
            copy_faces(encoder, &maps.strip, &maps.source, s >> mip, mip, rows);
        }
        Step::Mirror => {
            // α = 0 is the mirror: the source itself, copied (a filtered read at a texel's
            // centre may still weigh a neighbour by up to 1/256 on hardware with 8-bit filter
            // weights).
            let origin = wgpu::Origin3d {
                x: 0,
                y: rows.start,
                z: 0,
            };
            encoder.copy_texture_to_texture(
                wgpu::TexelCopyTextureInfo {
                    origin,
                    ..maps.source.as_image_copy()
                },
                wgpu::TexelCopyTextureInfo {
                    origin,
                    ..maps.prefiltered.as_image_copy()
                },
                wgpu::Extent3d {
                    width: s,
                    height: rows.end - rows.start,
                    depth_or_array_layers: 6,
                },
            );
        }
        Step::Prefilter(mip) => {
            strip_pass(
                encoder,
                spans,
                "EnvironmentMaps::prefilter_pass",
                &maps.strip_views[mip as usize],
                &pipelines.prefilter,
                &maps.prefilter_group,
                [s >> mip; 2],
                0..6,
                rows,
                |f| slots.prefilter(mip, f),
            );
            copy_faces(encoder, &maps.strip, &maps.prefiltered, s >> mip, mip, rows);
        }
        Step::Lobe(mip) => {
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
                rows,
                |f| slots.lobe(mip, f),
            );
            copy_faces(encoder, &maps.strip, &maps.lobe, side, mip, rows);
        }
    }
}
