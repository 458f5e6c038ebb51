//! Split and difference views composite exactly what the single-model renders show. Every
//! frame here is drawn as the window's viewport draws it (`app/viewport/callback.rs`): the
//! renderer's `prepare`, then `ViewTargets::record` (A and B) and `set_mode`, and the
//! composite through the same `ViewTargets::draw` the window's paint calls, into an image.

mod common;

use std::sync::Arc;

use glam::Vec3;
use shadelab::radiosity::{PatchMesh, RadiosityFrame, Solution};
use shadelab::render::split::{CpuImage, SideB, ViewTargets, difference_stats};
use shadelab::render::{COLOR_FORMAT, CompositeMode, DrawMode, Msaa, Renderer};
use shadelab::scene::{RadiosityView, Scene};
use shadelab::shading::ShadingModel;

const W: u32 = 160;
const H: u32 = 100;

/// A and B at W×H, composited into an RGBA image.
fn view_targets() -> ViewTargets {
    let gpu = common::gpu();
    let mut view = ViewTargets::new(&gpu.device, COLOR_FORMAT);
    view.ensure(&gpu.device, [W, H], Msaa::Off)
        .expect("targets");
    view
}

/// One frame as the viewport's `prepare` draws it, and its composite read back.
fn composite(
    view: &mut ViewTargets,
    renderer: &mut Renderer,
    scene: &Scene,
    a: impl Into<DrawMode>,
    b: SideB<'_>,
    mode: CompositeMode,
) -> image::RgbaImage {
    let gpu = common::gpu();
    let size = view.a().map(|a| [a.width, a.height]).expect("targets");
    renderer
        .prepare(scene, size[0] as f32 / size[1] as f32)
        .expect("prepare");
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("split_views::composite"),
        });
    view.record(renderer, &mut encoder, a.into(), b);
    renderer.submit(encoder);
    view.set_mode(&gpu.queue, mode);
    view.read_composite(&gpu.device, &gpu.queue)
        .expect("read back")
}

/// [`composite`] with a draw mode on each side.
fn render(
    view: &mut ViewTargets,
    renderer: &mut Renderer,
    scene: &Scene,
    a: impl Into<DrawMode>,
    b: impl Into<DrawMode>,
    mode: CompositeMode,
) -> image::RgbaImage {
    composite(view, renderer, scene, a, SideB::Mode(b.into()), mode)
}

/// [`composite`] of A alone, as the window's single view draws it.
fn single_view(
    view: &mut ViewTargets,
    renderer: &mut Renderer,
    scene: &Scene,
    a: impl Into<DrawMode>,
) -> image::RgbaImage {
    composite(
        view,
        renderer,
        scene,
        a,
        SideB::Nothing,
        CompositeMode::Single,
    )
}

#[test]
fn the_difference_of_a_model_with_itself_is_zero_everywhere() {
    let mut renderer = common::renderer();
    let mut view = view_targets();
    let scene = Scene::default();
    for model in ShadingModel::ALL {
        let image = render(
            &mut view,
            &mut renderer,
            &scene,
            model,
            model,
            CompositeMode::Difference { gain: 50.0 },
        );
        assert!(
            image.pixels().all(|p| p.0[..3] == [0, 0, 0]),
            "{model}: non-zero difference"
        );
    }
    // And two different models do differ, so the view is not blank by construction.
    let image = render(
        &mut view,
        &mut renderer,
        &scene,
        ShadingModel::Phong,
        ShadingModel::Flat,
        CompositeMode::Difference { gain: 8.0 },
    );
    assert!(
        image.pixels().filter(|p| p.0[0] > 0).count() > 100,
        "Phong and Flat look identical"
    );
}

#[test]
fn the_halves_of_a_split_view_are_the_single_model_renders() {
    let mut renderer = common::renderer();
    let mut view = view_targets();
    let scene = Scene::default();
    let (left, right) = (ShadingModel::Phong, ShadingModel::Gouraud);
    let phong = single_view(&mut view, &mut renderer, &scene, left);
    let gouraud = single_view(&mut view, &mut renderer, &scene, right);
    assert!(
        difference_stats(&phong, &gouraud).max > 0,
        "the two models must differ here"
    );
    for divider in [0.25f32, 0.5, 0.8] {
        let split = render(
            &mut view,
            &mut renderer,
            &scene,
            left,
            right,
            CompositeMode::Split { divider },
        );
        // Pixel centres left of the divider come from A, the others from B.
        let boundary = (divider * W as f32 - 0.5).ceil() as u32;
        for (x, y, p) in split.enumerate_pixels() {
            let expected = if x < boundary {
                phong.get_pixel(x, y)
            } else {
                gouraud.get_pixel(x, y)
            };
            assert_eq!(p, expected, "divider {divider}: pixel {x},{y}");
        }
    }
}

/// Split and difference between the radiosity views: each half is that view's own render, a
/// view against itself differs nowhere, and direct + indirect differs from direct.
#[test]
fn split_and_difference_work_between_the_radiosity_views() {
    let mut renderer = common::renderer();
    let mut view = view_targets();
    let mut scene = Scene::default();
    scene.settings.show_light_markers = false;
    scene.objects[0].patch_subdivision = 3;
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    // Made by hand, not solved: B varies per patch, a quarter of it indirect.
    let radiosity: Vec<Vec3> = (0..mesh.patches.len())
        .map(|i| {
            Vec3::new(
                0.2 + 0.05 * (i % 7) as f32,
                0.3,
                0.1 + 0.02 * (i % 11) as f32,
            )
        })
        .collect();
    let indirect: Vec<Vec3> = radiosity.iter().map(|b| *b * 0.25).collect();
    renderer.set_radiosity(&RadiosityFrame {
        mesh: Arc::clone(&mesh),
        solution: Arc::new(Solution {
            revision: mesh.revision,
            steps: 3,
            unshot_fraction: 0.5,
            direct: radiosity.iter().map(|b| *b * 0.75).collect(),
            radiosity,
            indirect,
        }),
    });
    let modes = RadiosityView::ALL.map(|v| DrawMode::for_view(v, ShadingModel::Phong));
    let alone: Vec<_> = modes
        .iter()
        .map(|&m| {
            let image = single_view(&mut view, &mut renderer, &scene, m);
            let same = render(
                &mut view,
                &mut renderer,
                &scene,
                m,
                m,
                CompositeMode::Difference { gain: 50.0 },
            );
            assert!(
                same.pixels().all(|p| p.0[..3] == [0, 0, 0]),
                "{}: non-zero difference with itself",
                m.name()
            );
            image
        })
        .collect();
    for (i, j) in [(0, 1), (0, 2), (1, 3), (2, 3)] {
        assert!(
            difference_stats(&alone[i], &alone[j]).max > 0,
            "{} and {} look the same",
            modes[i].name(),
            modes[j].name()
        );
        let split = render(
            &mut view,
            &mut renderer,
            &scene,
            modes[i],
            modes[j],
            CompositeMode::Split { divider: 0.5 },
        );
        let boundary = (0.5 * W as f32 - 0.5).ceil() as u32;
        for (x, y, p) in split.enumerate_pixels() {
            let expected = if x < boundary { &alone[i] } else { &alone[j] };
            assert_eq!(
                p,
                expected.get_pixel(x, y),
                "{} | {}: pixel {x},{y}",
                modes[i].name(),
                modes[j].name()
            );
        }
    }
}
