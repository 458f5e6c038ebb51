//! Split and difference views composite exactly what the single-model renders show.

mod common;

use shadelab::render::split::{SplitTargets, difference_stats};
use shadelab::render::{CompositeMode, Msaa};
use shadelab::scene::Scene;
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
