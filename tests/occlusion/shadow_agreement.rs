//! Shadow maps against the ray-traced reference on assets/scenes/shadows.ron: with the hard
//! (1-tap) kernel and the scene's bias, the GPU's lit/shadowed decision for each light (alone,
//! in the shadow term view) agrees with the CPU reference's shadow rays on at least 99.5 % of
//! the covered pixels, leaving out a 2-pixel band around the reference's shadow edges (where a
//! texel's footprint or the rasteriser's coverage can tip a pixel either way). The reference
//! shares no code with the GPU: it casts a ray from each pixel's surface point to the light
//! through a BVH of the scene's triangles.

use crate::common;

use shadelab::scene::{PcfKernel, Scene, ShadowTechnique, TermView, parse_scene};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::trace::TraceOptions;

const WIDTH: u32 = 320;
const HEIGHT: u32 = 240;
/// Pixels this close to a change of the reference's decision are left out.
const BAND: i32 = 2;

fn shadows_scene() -> Scene {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/shadows.ron");
    let text = std::fs::read_to_string(path).expect("assets/scenes/shadows.ron");
    let mut scene = parse_scene(&text, std::path::Path::new(path)).expect("shadows.ron parses");
    scene.settings.shadows.technique = ShadowTechnique::Map;
    scene.settings.shadows.kernel = PcfKernel::Hard;
    scene.settings.ambient_occlusion.technique = shadelab::scene::AoTechnique::Off;
    scene.settings.term = TermView::Shadow;
    // The reference draws no light markers.
    scene.settings.show_light_markers = false;
    scene
}

/// Per pixel: `None` where the reference's ray misses, else whether it says "lit".
fn traced_decisions(scene: &Scene) -> Vec<Option<bool>> {
    let reference = ReferenceRenderer::new(scene, WIDTH, HEIGHT);
    let tracer = reference.tracer(TraceOptions {
        shadows: true,
        ambient_occlusion: false,
        ..TraceOptions::default()
    });
    let model = scene.settings.model;
    (0..HEIGHT)
        .flat_map(|y| (0..WIDTH).map(move |x| (x, y)))
        .map(|(x, y)| {
            reference
                .pixel_with(model, x, y, Some(&tracer))
                .map(|p| p.colour.x > 0.5)
        })
        .collect()
}

/// Whether a pixel within `BAND` of (x, y) has another decision (or is uncovered).
fn near_an_edge(decisions: &[Option<bool>], x: i32, y: i32) -> bool {
    let here = decisions[(y * WIDTH as i32 + x) as usize];
    for dy in -BAND..=BAND {
        for dx in -BAND..=BAND {
            let (nx, ny) = (x + dx, y + dy);
            if nx < 0 || ny < 0 || nx >= WIDTH as i32 || ny >= HEIGHT as i32 {
                continue;
            }
            if decisions[(ny * WIDTH as i32 + nx) as usize] != here {
                return true;
            }
        }
    }
    false
}

#[test]
fn shadow_maps_agree_with_traced_shadows_for_each_light_kind() {
    let base = shadows_scene();
    let mut renderer = common::renderer();
    let mut report = Vec::new();
    for only in 0..base.lights.len() {
        let scene = common::lit_by_only(&base, only);
        let kind = scene.lights[only].kind;
        let gpu = common::render(&mut renderer, &scene, scene.settings.model, WIDTH, HEIGHT);
        let traced = traced_decisions(&scene);
        let (mut compared, mut agreed, mut lit, mut shadowed) = (0u32, 0u32, 0u32, 0u32);
        let mut disagreements = image::RgbaImage::new(WIDTH, HEIGHT);
        for y in 0..HEIGHT as i32 {
            for x in 0..WIDTH as i32 {
                let Some(reference_lit) = traced[(y * WIDTH as i32 + x) as usize] else {
                    continue;
                };
                if near_an_edge(&traced, x, y) {
                    continue;
                }
                compared += 1;
                let gpu_lit = gpu.get_pixel(x as u32, y as u32).0[0] > 127;
                if gpu_lit == reference_lit {
                    agreed += 1;
                } else {
                    disagreements.put_pixel(x as u32, y as u32, image::Rgba([255, 0, 0, 255]));
                }
                if reference_lit {
                    lit += 1;
                } else {
                    shadowed += 1;
                }
            }
        }
        let share = f64::from(agreed) / f64::from(compared.max(1));
        report.push(format!(
            "{kind:?}: {agreed}/{compared} = {:.3} % agree ({lit} lit, {shadowed} shadowed)",
            share * 100.0
        ));
        // Both decisions must be common, or the test would say nothing about shadows.
        assert!(
            lit > compared / 10 && shadowed > compared / 100,
            "{kind:?}: {lit} lit and {shadowed} shadowed of {compared}: the view must show both"
        );
        if share < 0.995 {
            common::save(&gpu, &format!("shadow-agreement-{kind:?}-gpu.png"));
            let path = common::save(
                &disagreements,
                &format!("shadow-agreement-{kind:?}-off.png"),
            );
            panic!(
                "{kind:?}: only {:.3} % of {compared} pixels agree (at least 99.5 % must); \
                 disagreeing pixels in {}",
                share * 100.0,
                path.display()
            );
        }
    }
    eprintln!("{}", report.join("\n"));
}
