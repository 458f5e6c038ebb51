//! Split and difference views composite exactly what the single-model renders show. Every
//! frame here is drawn as the window's viewport draws it (`app/viewport/callback.rs`):
//! `ViewTargets::prepare`, `ViewTargets::record` (A and B) and `set_mode`, and the composite
//! through the same `ViewTargets::draw` the window's paint calls, into an image.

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
    let a = a.into();
    view.prepare(renderer, scene, a, &b).expect("prepare");
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("split_views::composite"),
        });
    view.record(renderer, &mut encoder, a, b);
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

/// A test pattern no render makes: every pixel different, alpha opaque.
fn pattern(width: u32, height: u32, seed: u8) -> image::RgbaImage {
    image::RgbaImage::from_fn(width, height, |x, y| {
        image::Rgba([
            (x * 255 / width) as u8,
            (y * 255 / height) as u8,
            ((x + 3 * y) as u8).wrapping_add(seed),
            255,
        ])
    })
}

/// B showing `image` as the viewport shows the traced reference.
fn traced_side(image: &image::RgbaImage, generation: u64, background: Vec3) -> SideB<'_> {
    SideB::Image {
        image: Some(CpuImage { image, generation }),
        background,
    }
}

/// The traced reference's side: a CPU image uploaded as B is the split's right half, byte for
/// byte; it is uploaded once per generation (and again after B drew a model); while there is no
/// image of the targets' size B is the background.
#[test]
fn an_image_uploaded_as_b_is_the_right_half_of_the_split_unchanged() {
    let mut renderer = common::renderer();
    let mut view = view_targets();
    let mut scene = Scene::default();
    // 0.2, 0.4 and 0.6 are 51, 102 and 153 of 255 exactly.
    scene.settings.background = Vec3::new(0.2, 0.4, 0.6);
    let background = scene.settings.background;
    let background_bytes = image::Rgba([51, 102, 153, 255]);
    let model = ShadingModel::Phong;
    let phong = single_view(&mut view, &mut renderer, &scene, model);
    let split = CompositeMode::Split { divider: 0.5 };
    let boundary = (0.5 * W as f32 - 0.5).ceil() as u32;
    let check =
        |image: &image::RgbaImage, right: &dyn Fn(u32, u32) -> image::Rgba<u8>, what: &str| {
            for (x, y, p) in image.enumerate_pixels() {
                let expected = if x < boundary {
                    *phong.get_pixel(x, y)
                } else {
                    right(x, y)
                };
                assert_eq!(*p, expected, "{what}: pixel {x},{y}");
            }
        };
    let traced = pattern(W, H, 0);
    let from_traced = |x: u32, y: u32| *traced.get_pixel(x, y);

    let shown = composite(
        &mut view,
        &mut renderer,
        &scene,
        model,
        traced_side(&traced, 1, background),
        split,
    );
    check(&shown, &from_traced, "the traced image");

    // Another image of the same generation is the one B already holds: not uploaded again.
    let other = pattern(W, H, 77);
    let shown = composite(
        &mut view,
        &mut renderer,
        &scene,
        model,
        traced_side(&other, 1, background),
        split,
    );
    check(&shown, &from_traced, "same generation");

    // B draws a model over the image; going back to the traced side uploads it again.
    let flat = render(
        &mut view,
        &mut renderer,
        &scene,
        model,
        ShadingModel::Flat,
        split,
    );
    assert!(
        flat.enumerate_pixels()
            .any(|(x, y, p)| x >= boundary && p != traced.get_pixel(x, y)),
        "the Flat render must differ from the pattern"
    );
    let shown = composite(
        &mut view,
        &mut renderer,
        &scene,
        model,
        traced_side(&traced, 1, background),
        split,
    );
    check(&shown, &from_traced, "after a model in B");

    // An image of an older, other-sized view, or none yet: B is the background.
    let old = pattern(W / 2, H, 0);
    let shown = composite(
        &mut view,
        &mut renderer,
        &scene,
        model,
        traced_side(&old, 2, background),
        split,
    );
    check(&shown, &|_, _| background_bytes, "an image of another size");
    let none = SideB::Image {
        image: None,
        background,
    };
    let shown = composite(&mut view, &mut renderer, &scene, model, none, split);
    check(&shown, &|_, _| background_bytes, "no image yet");

    // A new generation after the cleared frames is uploaded.
    let newer = pattern(W, H, 5);
    let shown = composite(
        &mut view,
        &mut renderer,
        &scene,
        model,
        traced_side(&newer, 3, background),
        split,
    );
    check(&shown, &|x, y| *newer.get_pixel(x, y), "a newer image");
}

/// The difference readout of A and B is the statistics of the two images as they render alone.
#[test]
fn the_difference_readout_compares_a_and_b() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let mut view = view_targets();
    let scene = Scene::default();
    let difference = CompositeMode::Difference { gain: 8.0 };
    let (a, b) = (ShadingModel::Phong, ShadingModel::Flat);
    render(&mut view, &mut renderer, &scene, a, a, difference);
    let same = view
        .difference(&gpu.device, &gpu.queue)
        .expect("difference");
    assert_eq!((same.max, same.mean), (0, 0.0), "a model against itself");
    let phong = single_view(&mut view, &mut renderer, &scene, a);
    let flat = single_view(&mut view, &mut renderer, &scene, b);
    render(&mut view, &mut renderer, &scene, a, b, difference);
    let stats = view
        .difference(&gpu.device, &gpu.queue)
        .expect("difference");
    assert!(stats.max > 0, "Phong and Flat must differ here");
    assert_eq!(stats, difference_stats(&phong, &flat));
}

/// Frames create no GPU object: the targets and bind groups are remade only for a new size or
/// MSAA, and a size the device refuses is an error that leaves nothing to draw.
#[test]
fn targets_are_made_only_for_a_new_size_or_msaa() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let mut view = view_targets();
    let scene = Scene::default();
    assert_eq!(view.targets_created(), 1);
    let traced = pattern(W, H, 0);
    let sides = [
        SideB::Nothing,
        SideB::Mode(ShadingModel::Gouraud.into()),
        SideB::Image {
            image: Some(CpuImage {
                image: &traced,
                generation: 1,
            }),
            background: scene.settings.background,
        },
    ];
    let modes = [
        CompositeMode::Single,
        CompositeMode::Split { divider: 0.3 },
        CompositeMode::Difference { gain: 4.0 },
    ];
    // The first read-back makes its output image.
    composite(
        &mut view,
        &mut renderer,
        &scene,
        ShadingModel::Phong,
        sides[0],
        modes[0],
    );
    let before = view.resources_created();
    for round in 0..3 {
        for (b, mode) in sides.into_iter().zip(modes) {
            composite(
                &mut view,
                &mut renderer,
                &scene,
                ShadingModel::Phong,
                b,
                mode,
            );
        }
        view.ensure(&gpu.device, [W, H], Msaa::Off)
            .expect("same size");
        assert_eq!(view.resources_created(), before, "round {round}");
    }
    assert_eq!(view.targets_created(), 1);

    view.ensure(&gpu.device, [W + 8, H], Msaa::Off)
        .expect("new size");
    assert_eq!(view.targets_created(), 2);
    view.ensure(&gpu.device, [W + 8, H], Msaa::X4)
        .expect("MSAA");
    assert_eq!(view.targets_created(), 3);
    let image = composite(
        &mut view,
        &mut renderer,
        &scene,
        ShadingModel::Phong,
        SideB::Nothing,
        CompositeMode::Single,
    );
    assert_eq!(image.dimensions(), (W + 8, H));

    let max = gpu.device.limits().max_texture_dimension_2d;
    for size in [[0, H], [W, max + 1]] {
        assert!(
            view.ensure(&gpu.device, size, Msaa::Off).is_err(),
            "{size:?} must be refused"
        );
        assert!(view.a().is_none(), "{size:?}: no targets to draw");
        assert!(view.read_composite(&gpu.device, &gpu.queue).is_err());
    }
    assert_eq!(view.targets_created(), 3);
    view.ensure(&gpu.device, [W, H], Msaa::Off)
        .expect("a size that fits again");
    assert_eq!(view.targets_created(), 4);
}
