//! Split and difference views composite exactly what the single-model renders show.

mod common;

use std::sync::Arc;

use glam::Vec3;
use shadelab::radiosity::{PatchMesh, RadiosityFrame, Solution};
use shadelab::render::split::{SplitTargets, difference_stats};
use shadelab::render::{CompositeMode, DrawMode, Msaa};
use shadelab::scene::{RadiosityView, Scene};
use shadelab::shading::ShadingModel;

const W: u32 = 160;
const H: u32 = 100;

#[test]
fn the_difference_of_a_model_with_itself_is_zero_everywhere() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let targets = SplitTargets::new(&gpu.device, W, H, Msaa::Off).expect("targets");
    let scene = Scene::default();
    for model in ShadingModel::ALL {
        let image = targets
            .render(
                &mut renderer,
                &scene,
                model,
                model,
                CompositeMode::Difference { gain: 50.0 },
            )
            .expect("render");
        assert!(
            image.pixels().all(|p| p.0[..3] == [0, 0, 0]),
            "{model}: non-zero difference"
        );
    }
    // And two different models do differ, so the view is not blank by construction.
    let image = targets
        .render(
            &mut renderer,
            &scene,
            ShadingModel::Phong,
            ShadingModel::Flat,
            CompositeMode::Difference { gain: 8.0 },
        )
        .expect("render");
    assert!(
        image.pixels().filter(|p| p.0[0] > 0).count() > 100,
        "Phong and Flat look identical"
    );
}

#[test]
fn the_halves_of_a_split_view_are_the_single_model_renders() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let targets = SplitTargets::new(&gpu.device, W, H, Msaa::Off).expect("targets");
    let scene = Scene::default();
    let (left, right) = (ShadingModel::Phong, ShadingModel::Gouraud);
    let alone = |renderer: &mut shadelab::render::Renderer, model| {
        targets
            .render(renderer, &scene, model, model, CompositeMode::Single)
            .expect("render")
    };
    let phong = alone(&mut renderer, left);
    let gouraud = alone(&mut renderer, right);
    assert!(
        difference_stats(&phong, &gouraud).max > 0,
        "the two models must differ here"
    );
    for divider in [0.25f32, 0.5, 0.8] {
        let split = targets
            .render(
                &mut renderer,
                &scene,
                left,
                right,
                CompositeMode::Split { divider },
            )
            .expect("render");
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
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let targets = SplitTargets::new(&gpu.device, W, H, Msaa::Off).expect("targets");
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
            let image = targets
                .render(&mut renderer, &scene, m, m, CompositeMode::Single)
                .expect("render");
            let same = targets
                .render(
                    &mut renderer,
                    &scene,
                    m,
                    m,
                    CompositeMode::Difference { gain: 50.0 },
                )
                .expect("render");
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
        let split = targets
            .render(
                &mut renderer,
                &scene,
                modes[i],
                modes[j],
                CompositeMode::Split { divider: 0.5 },
            )
            .expect("render");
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
