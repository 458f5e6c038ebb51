//! The shadow-map preview pass on depth arrays filled here with known depths: each layer comes
//! out as the grey its depth stands for, inverted when asked, the layer asked for and no other;
//! the output texture is made once per size.

use crate::common;

use shadelab::render::read_texture_rgba;
use shadelab::render::shadow_preview::{
    DepthShading, PREVIEW_MAX_SIDE, ShadowPreview, ShadowPreviewError,
};

const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// A depth-only pass that draws the left half of the target at depth 0.5.
const LEFT_HALF: &str = r"
@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // Two triangles covering x in -1..0.
    var corners = array<vec2<f32>, 6>(
        vec2(-1.0, -1.0), vec2(0.0, -1.0), vec2(0.0, 1.0),
        vec2(-1.0, -1.0), vec2(0.0, 1.0), vec2(-1.0, 1.0),
    );
    return vec4<f32>(corners[i], 0.5, 1.0);
}
";

/// A `side`² depth array whose layer i is cleared to `clears[i]`; layers listed in `left_half`
/// then get depth 0.5 on their left half.
fn depth_array(side: u32, clears: &[f32], left_half: &[u32]) -> wgpu::TextureView {
    let gpu = common::gpu();
    let device = &gpu.device;
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("test depth array"),
        size: wgpu::Extent3d {
            width: side,
            height: side,
            depth_or_array_layers: clears.len() as u32,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: DEPTH_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    });
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("test left half"),
        source: wgpu::ShaderSource::Wgsl(LEFT_HALF.into()),
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("test left half"),
        layout: None,
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Always),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        fragment: None,
        multiview_mask: None,
        cache: None,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    for (layer, &depth) in clears.iter().enumerate() {
        let layer = layer as u32;
        let view = texture.create_view(&wgpu::TextureViewDescriptor {
            label: Some("test depth layer"),
            dimension: Some(wgpu::TextureViewDimension::D2),
            base_array_layer: layer,
            array_layer_count: Some(1),
            ..Default::default()
        });
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("test depth fill"),
            color_attachments: &[],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(depth),
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            ..Default::default()
        });
        if left_half.contains(&layer) {
            pass.set_pipeline(&pipeline);
            pass.draw(0..6, 0..1);
        }
    }
    gpu.queue.submit([encoder.finish()]);
    texture.create_view(&wgpu::TextureViewDescriptor {
        label: Some("test depth array view"),
        dimension: Some(wgpu::TextureViewDimension::D2Array),
        ..Default::default()
    })
}

/// The preview of `layer`, read back.
fn preview(
    pass: &mut ShadowPreview,
    maps: &wgpu::TextureView,
    layer: u32,
    shading: DepthShading,
) -> image::RgbaImage {
    let gpu = common::gpu();
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    let side = pass
        .encode(&gpu.device, &gpu.queue, &mut encoder, maps, layer, shading)
        .expect("the preview pass records");
    gpu.queue.submit([encoder.finish()]);
    let texture = pass.output_texture().expect("an output after encode");
    read_texture_rgba(&gpu.device, &gpu.queue, texture, side, side).expect("read back")
}

fn grey_at(image: &image::RgbaImage, x: u32, y: u32) -> u8 {
    let [r, g, b, a] = image.get_pixel(x, y).0;
    assert!(
        r == g && g == b && a == 255,
        "not opaque grey: {r} {g} {b} {a}"
    );
    r
}

fn assert_near(actual: u8, expected: u8, what: &str) {
    assert!(
        actual.abs_diff(expected) <= 1,
        "{what}: grey {actual}, expected {expected} ± 1"
    );
}

#[test]
fn each_layer_shows_its_own_depths_as_grey() {
    let gpu = common::gpu();
    let maps = depth_array(64, &[0.25, 0.75, 1.0], &[2]);
    let mut pass = ShadowPreview::new(&gpu.device);
    // Depth 0.25 is 0.25 × 255 = 63.75 → 64; 0.75 → 191.25 → 191.
    let layer0 = preview(&mut pass, &maps, 0, DepthShading::NearDark);
    assert_eq!(layer0.dimensions(), (64, 64));
    assert_near(grey_at(&layer0, 10, 10), 64, "layer 0");
    assert_near(grey_at(&layer0, 60, 50), 64, "layer 0");
    let layer1 = preview(&mut pass, &maps, 1, DepthShading::NearDark);
    assert_near(grey_at(&layer1, 10, 10), 191, "layer 1");
    // Layer 2: left half drawn at 0.5 (127.5 → 128), right half cleared to 1 (white).
    let layer2 = preview(&mut pass, &maps, 2, DepthShading::NearDark);
    assert_near(grey_at(&layer2, 8, 32), 128, "layer 2, left");
    assert_eq!(grey_at(&layer2, 56, 32), 255, "layer 2, right");
    // Inverted: 1 − 0.25 = 0.75.
    let inverted = preview(&mut pass, &maps, 0, DepthShading::NearLight);
    assert_near(grey_at(&inverted, 10, 10), 191, "layer 0 inverted");
    let inverted2 = preview(&mut pass, &maps, 2, DepthShading::NearLight);
    assert_eq!(grey_at(&inverted2, 56, 32), 0, "far is black when inverted");
    // Five previews of one array: one output texture, one bind group.
    assert_eq!(pass.textures_created(), 1);
    assert_eq!(pass.bind_groups_created(), 1);
}

#[test]
fn a_large_map_is_shown_scaled_down_and_a_new_size_makes_one_new_texture() {
    let gpu = common::gpu();
    let mut pass = ShadowPreview::new(&gpu.device);
    let small = depth_array(256, &[0.25], &[]);
    let first = preview(&mut pass, &small, 0, DepthShading::NearDark);
    assert_eq!(first.dimensions(), (256, 256));
    let large = depth_array(1024, &[1.0], &[0]);
    let shown = preview(&mut pass, &large, 0, DepthShading::NearDark);
    assert_eq!(shown.dimensions(), (PREVIEW_MAX_SIDE, PREVIEW_MAX_SIDE));
    // The left half of the map is the left half of the preview.
    assert_near(grey_at(&shown, 10, 200), 128, "scaled, left");
    assert_eq!(
        grey_at(&shown, PREVIEW_MAX_SIDE - 10, 200),
        255,
        "scaled, right"
    );
    preview(&mut pass, &large, 0, DepthShading::NearDark);
    assert_eq!(pass.textures_created(), 2, "one texture per size");
    assert_eq!(
        pass.bind_groups_created(),
        2,
        "one bind group per depth array"
    );
}

#[test]
fn a_layer_beyond_the_array_is_refused_with_the_count() {
    let gpu = common::gpu();
    let maps = depth_array(32, &[0.5, 0.5], &[]);
    let mut pass = ShadowPreview::new(&gpu.device);
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    let refused = pass.encode(
        &gpu.device,
        &gpu.queue,
        &mut encoder,
        &maps,
        2,
        DepthShading::NearDark,
    );
    assert_eq!(
        refused,
        Err(ShadowPreviewError::NoSuchLayer {
            layer: 2,
            layers: 2
        })
    );
    assert!(pass.output().is_none(), "nothing made for a refused layer");
}
