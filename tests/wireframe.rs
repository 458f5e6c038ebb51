//! The wireframe overlay shows the triangles' edges, with line polygon mode and with the
//! barycentric-edge shader used where the adapter lacks it.

mod common;

use shadelab::render::{Msaa, RenderTarget, Renderer, WireframeKind};
use shadelab::scene::{MeshKind, Scene};
use shadelab::shading::ShadingModel;

fn wire_pixels(image: &image::RgbaImage) -> usize {
    // WIRE_COLOUR in wireframe.wgsl is (0.35, 1.0, 0.55).
    image
        .pixels()
        .filter(|p| p[1] > 240 && p[0] < 110 && p[2] > 120 && p[2] < 160)
        .count()
}

fn check(renderer: &mut Renderer, device: &wgpu::Device, queue: &wgpu::Queue) {
    let target = RenderTarget::new(device, 200, 150, Msaa::Off).expect("target");
    let mut scene = Scene::default();
    scene.objects[0].mesh = MeshKind::Cube { subdivisions: 4 };
    for model in [
        ShadingModel::Phong,
        ShadingModel::Gouraud,
        ShadingModel::Flat,
    ] {
        scene.settings.wireframe = false;
        renderer.render(&scene, model, &target).expect("render");
        let plain = target.read_rgba(device, queue).expect("read");
        scene.settings.wireframe = true;
        renderer.render(&scene, model, &target).expect("render");
        let wired = target.read_rgba(device, queue).expect("read");
        assert_eq!(
            wire_pixels(&plain),
            0,
            "{model}: wire colour without the overlay"
        );
        // A 4×4 grid on three visible faces: many edge pixels.
        let n = wire_pixels(&wired);
        assert!(
            n > 300,
            "{model} ({:?}): only {n} edge pixels",
            renderer.wireframe_kind()
        );
    }
}

#[test]
fn wireframe_with_line_polygon_mode() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    assert!(
        gpu.device
            .features()
            .contains(wgpu::Features::POLYGON_MODE_LINE),
        "llvmpipe has line polygon mode; this test expects an adapter that does"
    );
    assert_eq!(renderer.wireframe_kind(), WireframeKind::Lines);
    check(&mut renderer, &gpu.device, &gpu.queue);
}

#[test]
fn wireframe_with_the_edge_shader_where_lines_are_missing() {
    let gpu = common::gpu();
    // A second device without the feature, as on adapters that lack it.
    let (device, queue) = pollster::block_on(gpu.adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("wireframe::no_line_mode"),
        required_features: wgpu::Features::empty(),
        ..Default::default()
    }))
    .expect("device without line mode");
    let mut renderer = Renderer::new(&device, &queue);
    assert_eq!(renderer.wireframe_kind(), WireframeKind::Edges);
    check(&mut renderer, &device, &queue);
}
