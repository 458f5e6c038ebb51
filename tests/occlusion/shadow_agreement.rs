//! Shadow maps against the ray-traced reference on assets/scenes/shadows.ron: with each kernel
//! (hard, and the soft ones with V > ½ as lit) and the scene's bias, the GPU's lit/shadowed
//! decision for each light (alone, in the shadow term view) agrees with the CPU reference's
//! shadow rays on at least 99.5 % of the covered pixels, leaving out a 2-pixel band around the
//! reference's shadow edges (where a texel's footprint or the rasteriser's coverage can tip a
//! pixel either way). And a pixel the reference calls lit is exactly V = 1 under every kernel
//! but for a few where a soft penumbra is wider than the band: the slope bias scaled by the
//! kernel's reach (`shadow_filter::slope_scale`) keeps a lit surface's far taps lit; unscaled,
//! 3–100 % of the lit pixels showed acne rings with the soft kernels. The reference shares no
//! code with the GPU: it casts a ray from each pixel's surface point to the light through a BVH
//! of the scene's triangles.
use crate::common;

use shadelab::scene::{PcfKernel, Scene, ShadowTechnique, TermView};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::trace::TraceOptions;

const WIDTH: u32 = 320;
const HEIGHT: u32 = 240;
/// Pixels this close to a change of the reference's decision are left out.
const BAND: i32 = 2;

fn shadows_scene() -> Scene {
    let mut scene = crate::fixtures::shadows_ron();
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
fn shadow_maps_agree_with_traced_shadows_for_each_light_kind_and_kernel() {
    let base = shadows_scene();
    let mut renderer = common::renderer();
    let mut report = Vec::new();
    for only in 0..base.lights.len() {
        let lit_alone = common::lit_by_only(&base, only);
        let kind = lit_alone.lights[only].kind;
        let traced = traced_decisions(&lit_alone);
        for kernel in PcfKernel::ALL {
            let mut scene = lit_alone.clone();
            scene.settings.shadows.kernel = kernel;
            let gpu = common::render(&mut renderer, &scene, scene.settings.model, WIDTH, HEIGHT);
            let name = format!("{kind:?}-{}", kernel.name());
            report.push(compare(&gpu, &traced, &name));
        }
    }
    eprintln!("{}", report.join("\n"));
}

/// The GPU's shadow view against the traced decisions: panics below 99.5 % agreement (a soft
/// kernel's V > ½ counts as lit) and where a pixel the reference calls lit, away from its
/// edges, is not exactly V = 1 (acne: a lit surface's own far taps failing their comparisons).
fn compare(gpu: &image::RgbaImage, traced: &[Option<bool>], name: &str) -> String {
    let (mut compared, mut agreed, mut lit, mut shadowed, mut lit_not_one) = (0u32, 0, 0, 0, 0);
    let mut disagreements = image::RgbaImage::new(WIDTH, HEIGHT);
    for y in 0..HEIGHT as i32 {
        for x in 0..WIDTH as i32 {
            let Some(reference_lit) = traced[(y * WIDTH as i32 + x) as usize] else {
                continue;
            };
            if near_an_edge(traced, x, y) {
                continue;
            }
            compared += 1;
            let value = gpu.get_pixel(x as u32, y as u32).0[0];
            if (value > 127) == reference_lit {
                agreed += 1;
            } else {
                disagreements.put_pixel(x as u32, y as u32, image::Rgba([255, 0, 0, 255]));
            }
            if reference_lit {
                lit += 1;
                lit_not_one += u32::from(value < 255);
            } else {
                shadowed += 1;
            }
        }
    }
    let share = f64::from(agreed) / f64::from(compared.max(1));
    // Both decisions must be common, or the test would say nothing about shadows.
    assert!(
        lit > compared / 10 && shadowed > compared / 100,
        "{name}: {lit} lit and {shadowed} shadowed of {compared}: the view must show both"
    );
    // Soft penumbrae wider than the band reach a few lit pixels (at most 88 of 53,633 here);
    // acne rings reached 10,636 to 53,565 of them.
    let acne = lit_not_one > lit / 200;
    if share < 0.995 || acne {
        common::save(gpu, &format!("shadow-agreement-{name}-gpu.png"));
        let path = common::save(&disagreements, &format!("shadow-agreement-{name}-off.png"));
        panic!(
            "{name}: {:.3} % of {compared} pixels agree (at least 99.5 % must), {lit_not_one} \
             of {lit} lit pixels have V < 1 (at most 0.5 % may); disagreeing pixels in {}",
            share * 100.0,
            path.display()
        );
    }
    format!(
        "{name}: {agreed}/{compared} = {:.3} % agree ({lit} lit, {shadowed} shadowed); \
         lit but V < 1: {lit_not_one}",
        share * 100.0
    )
}
