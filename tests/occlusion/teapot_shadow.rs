//! The teapot's shadow on assets/scenes/shadows.ron, drawn with the file's own shadow settings,
//! lets no light through: for each light alone, the floor pixels the teapot hides from it (by
//! the CPU reference's shadow rays) are in the GPU render no brighter than the ray-traced
//! reference's brightest pixel there. The open teapot (a ring-shaped gap under its lid) lets a
//! light's rays reach the inside of its far wall just above the floor; a bias larger than that
//! distance lit the floor there in thin bright streaks.

use glam::Vec3;

use crate::common;

use shadelab::scene::{AoTechnique, Scene, ShadowTechnique};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::trace::TraceOptions;

const WIDTH: u32 = 640;
const HEIGHT: u32 = 480;
/// Pixels this close to the region's edge are left out (a texel or the rasteriser's coverage
/// may tip them either way).
const BAND: i32 = 2;
/// How much brighter (mean of RGB, 0..1) than the reference's brightest a pixel may be: the GPU
/// and CPU evaluate the same equation in different float orders, a level or two apart.
const TOLERANCE: f32 = 4.0 / 255.0;

fn shipped_scene() -> Scene {
    let mut scene = crate::fixtures::shadows_ron();
    assert_eq!(
        scene.settings.shadows.technique,
        ShadowTechnique::Map,
        "the example draws shadow maps"
    );
    // SSAO is compared with traced AO elsewhere; here only the shadows count.
    scene.settings.ambient_occlusion.technique = AoTechnique::Off;
    // The reference draws no light markers.
    scene.settings.show_light_markers = false;
    scene
}

fn object_index(scene: &Scene, name: &str) -> usize {
    scene
        .objects
        .iter()
        .position(|o| o.name == name)
        .unwrap_or_else(|| panic!("shadows.ron has an object named {name}"))
}

/// Per pixel: whether it shows the floor in `scene` and the teapot alone (every other object
/// left out) hides that point from light `light`.
fn teapot_shadow(scene: &Scene, light: usize) -> Vec<bool> {
    let floor = object_index(scene, "floor");
    let teapot = object_index(scene, "teapot");
    let mut alone = scene.clone();
    alone.objects = vec![scene.objects[floor].clone(), scene.objects[teapot].clone()];
    let seen = ReferenceRenderer::new(scene, WIDTH, HEIGHT);
    let cast = ReferenceRenderer::new(&alone, WIDTH, HEIGHT);
    let tracer = cast.tracer(TraceOptions {
        shadows: true,
        ambient_occlusion: false,
        ..TraceOptions::default()
    });
    let model = scene.settings.model;
    (0..HEIGHT)
        .flat_map(|y| (0..WIDTH).map(move |x| (x, y)))
        .map(|(x, y)| {
            let on_floor = seen.pixel(model, x, y).is_some_and(|p| p.object == floor);
            on_floor
                && cast.pixel(model, x, y).is_some_and(|p| {
                    p.object == 0
                        && tracer.visibility(&scene.lights[light], p.point, Vec3::Y) == 0.0
                })
        })
        .collect()
}

/// The region less a `BAND` around its edge.
fn inner(region: &[bool]) -> Vec<bool> {
    let at = |x: i32, y: i32| {
        x >= 0
            && y >= 0
            && x < WIDTH as i32
            && y < HEIGHT as i32
            && region[(y * WIDTH as i32 + x) as usize]
    };
    (0..HEIGHT as i32)
        .flat_map(|y| (0..WIDTH as i32).map(move |x| (x, y)))
        .map(|(x, y)| (-BAND..=BAND).all(|dy| (-BAND..=BAND).all(|dx| at(x + dx, y + dy))))
        .collect()
}

#[test]
fn no_light_leaks_into_the_teapots_shadow_with_the_examples_settings() {
    let base = shipped_scene();
    let mut renderer = common::renderer();
    let mut report = Vec::new();
    for only in 0..base.lights.len() {
        let scene = common::lit_by_only(&base, only);
        let kind = scene.lights[only].kind;
        let region = inner(&teapot_shadow(&scene, only));
        let pixels = region.iter().filter(|&&r| r).count();
        assert!(
            pixels > 1500,
            "{kind:?}: the teapot's shadow covers only {pixels} floor pixels"
        );
        let traced = ReferenceRenderer::new(&scene, WIDTH, HEIGHT).render_image(
            scene.settings.model,
            TraceOptions {
                shadows: true,
                ambient_occlusion: false,
                ..TraceOptions::default()
            },
            &|_| {},
        );
        let gpu = common::render(&mut renderer, &scene, scene.settings.model, WIDTH, HEIGHT);
        let in_region = |image: &image::RgbaImage| {
            region
                .iter()
                .enumerate()
                .filter(|(_, r)| **r)
                .map(|(i, _)| {
                    let (x, y) = (i as u32 % WIDTH, i as u32 / WIDTH);
                    ((x, y), common::brightness(image.get_pixel(x, y)))
                })
                .collect::<Vec<_>>()
        };
        let bound = in_region(&traced)
            .iter()
            .map(|(_, b)| *b)
            .fold(0.0_f32, f32::max)
            + TOLERANCE;
        let leaks: Vec<_> = in_region(&gpu)
            .into_iter()
            .filter(|(_, b)| *b > bound)
            .collect();
        report.push(format!(
            "{kind:?}: {pixels} pixels in the teapot's shadow, bound {bound:.3}, {} brighter",
            leaks.len()
        ));
        if !leaks.is_empty() {
            let mut marked = gpu.clone();
            for ((x, y), _) in &leaks {
                marked.put_pixel(*x, *y, image::Rgba([255, 0, 255, 255]));
            }
            let path = common::save(&marked, &format!("teapot-shadow-{kind:?}-leaks.png"));
            common::save(&traced, &format!("teapot-shadow-{kind:?}-traced.png"));
            panic!(
                "{kind:?}: {} of {pixels} pixels in the teapot's shadow are brighter than the \
                 traced reference's brightest there ({bound:.3}), e.g. {:?}: marked in {}",
                leaks.len(),
                &leaks[..leaks.len().min(5)],
                path.display()
            );
        }
    }
    eprintln!("{}", report.join("\n"));
}
