//! The GPU against the CPU reference on the mirrored scenes, shadows on: every compared pixel
//! within 2/255. Left out, as a rasteriser may put either side of them in a pixel: pixels
//! within a pixel of a silhouette or a crease (a change of object, or of the normal, among the
//! reference's 3×3 neighbours), within 2 pixels of a change of a light's traced shadow
//! decision (where a shadow-map texel may tip either way), and for Flat within a pixel of a
//! triangle's edge (each triangle has a colour of its own). Also left out: the pixels where the
//! shadow maps and the traced rays decide a light's shadow differently (the GPU's shadow term
//! view, light by light) — the maps' own error, which tests/occlusion/shadow_agreement.rs
//! measures; here it must stay under 0.5 % of the compared pixels, as the same scene shows it
//! unmirrored.
//!
//! Also, on the CPU alone: the reference draws a mirrored scene as its mirror image.

use crate::common;
use crate::{HEIGHT, MIRRORS, WIDTH, mirror_image, mirrored};

use glam::Vec3;
use image::RgbaImage;
use shadelab::render::Renderer;
use shadelab::scene::{Light, MeshKind, Scene, TermView};
use shadelab::shading::evaluation::{face, interpolate};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::trace::TraceOptions;
use shadelab::shading::{Evaluation, ShadingModel};

const TOLERANCE: i32 = 2;

/// What the reference says about one pixel.
#[derive(Clone, Copy)]
struct Sample {
    colour: [u8; 3],
    object: usize,
    normal: Vec3,
    /// Bit i: active light i reaches the point (traced).
    lit_by: u32,
    /// Distance to the hit triangle's nearest edge, in pixels.
    edge_px: f32,
}

fn traced() -> TraceOptions {
    TraceOptions {
        shadows: true,
        ambient_occlusion: false,
        ..TraceOptions::default()
    }
}

fn reference_samples(scene: &Scene, model: ShadingModel) -> Vec<Option<Sample>> {
    let reference = ReferenceRenderer::new(scene, WIDTH, HEIGHT);
    let tracer = reference.tracer(traced());
    let lights: Vec<&Light> = Light::active(&scene.lights).collect();
    (0..HEIGHT)
        .flat_map(|y| (0..WIDTH).map(move |x| (x, y)))
        .map(|(x, y)| {
            let px = reference.pixel_with(model, x, y, Some(&tracer))?;
            let (_, normal) = interpolate(&px.triangle, px.bary);
            // Where the model evaluates its shadows: per pixel, or at the face's centroid.
            let (at, facing) = match model.evaluation() {
                Evaluation::PerFace => face(&px.triangle),
                _ => (px.point, normal),
            };
            let ctx = reference.context_for(px.object, Some(&tracer));
            let lit_by = (lights.iter().enumerate())
                .filter(|(i, l)| ctx.visibility(*i, l, at, facing) > 0.5)
                .fold(0, |bits, (i, _)| bits | 1 << i);
            let c = (px.colour.clamp(Vec3::ZERO, Vec3::ONE) * 255.0).round();
            Some(Sample {
                colour: [c.x as u8, c.y as u8, c.z as u8],
                object: px.object,
                normal,
                lit_by,
                edge_px: px.edge_distance_px,
            })
        })
        .collect()
}

/// Per pixel, bit i: the GPU's shadow term view with only active light i on says lit.
fn gpu_decisions(renderer: &mut Renderer, scene: &Scene, model: ShadingModel) -> Vec<u32> {
    let mut bits = vec![0u32; (WIDTH * HEIGHT) as usize];
    let active: Vec<usize> = (0..scene.lights.len())
        .filter(|&i| scene.lights[i].enabled)
        .collect();
    for (bit, &only) in active.iter().enumerate() {
        let mut view = common::lit_by_only(scene, only);
        view.settings.term = TermView::Shadow;
        let image = common::render(renderer, &view, model, WIDTH, HEIGHT);
        for (b, p) in bits.iter_mut().zip(image.pixels()) {
            *b |= u32::from(p.0[0] > 127) << bit;
        }
    }
    bits
}

/// Whether a rasteriser may show something else than the reference at (x, y): see the top.
fn near_an_edge(samples: &[Option<Sample>], x: i32, y: i32, per_face: bool) -> bool {
    let at = |x: i32, y: i32| {
        let inside = (0..WIDTH as i32).contains(&x) && (0..HEIGHT as i32).contains(&y);
        inside.then(|| samples[(y * WIDTH as i32 + x) as usize])
    };
    let Some(Some(here)) = at(x, y) else {
        return true;
    };
    if per_face && here.edge_px < 1.0 {
        return true;
    }
    for dy in -2..=2 {
        for dx in -2..=2 {
            let Some(there) = at(x + dx, y + dy) else {
                continue;
            };
            let Some(there) = there else {
                return true;
            };
            let adjacent = dx.abs() <= 1 && dy.abs() <= 1;
            let crease = there.object != here.object || there.normal.dot(here.normal) < 0.99;
            if (adjacent && crease) || there.lit_by != here.lit_by {
                return true;
            }
        }
    }
    false
}

/// How one image compares: the worst difference, the pixels compared and those left out
/// because the maps and the trace decide a shadow differently.
struct Comparison {
    worst: i32,
    compared: u32,
    maps_differ: u32,
}

/// Compares `gpu` with the reference; the images are saved where it is over the tolerance.
fn compare(
    gpu: &RgbaImage,
    samples: &[Option<Sample>],
    gpu_lit_by: &[u32],
    per_face: bool,
    name: &str,
) -> Comparison {
    let (mut worst, mut worst_at, mut compared, mut maps_differ) = (0, (0, 0), 0u32, 0u32);
    let mut diff = RgbaImage::new(WIDTH, HEIGHT);
    for y in 0..HEIGHT as i32 {
        for x in 0..WIDTH as i32 {
            let i = (y * WIDTH as i32 + x) as usize;
            let Some(sample) = samples[i] else {
                continue;
            };
            if near_an_edge(samples, x, y, per_face) {
                continue;
            }
            compared += 1;
            if gpu_lit_by[i] != sample.lit_by {
                maps_differ += 1;
                diff.put_pixel(x as u32, y as u32, image::Rgba([0, 0, 255, 255]));
                continue;
            }
            let got = gpu.get_pixel(x as u32, y as u32);
            let d = (0..3)
                .map(|c| (i32::from(got[c]) - i32::from(sample.colour[c])).abs())
                .max()
                .unwrap_or(0);
            let shade = (d * 40).min(255) as u8;
            diff.put_pixel(x as u32, y as u32, image::Rgba([shade, shade, shade, 255]));
            if d > worst {
                (worst, worst_at) = (d, (x, y));
            }
        }
    }
    if worst > TOLERANCE {
        common::save(gpu, &format!("{name}-gpu.png"));
        let path = common::save(&diff, &format!("{name}-difference.png"));
        eprintln!(
            "{name}: worst {worst}/255 at {worst_at:?}; difference in {} (blue: the maps \
             and the trace decide a shadow differently)",
            path.display()
        );
    }
    Comparison {
        worst,
        compared,
        maps_differ,
    }
}

#[test]
fn mirrored_cube_and_teapot_equal_the_reference_with_shadows() {
    let mut renderer = common::renderer();
    let mut failures = Vec::new();
    for (m, mirror) in MIRRORS.into_iter().enumerate() {
        for model in [ShadingModel::Phong, ShadingModel::Flat] {
            let mut scene = mirrored(mirror);
            let teapot = crate::index_of(&scene, "teapot");
            let cube = crate::index_of(&scene, "cube");
            let per_face = model.evaluation() == Evaluation::PerFace;
            if per_face {
                // Flat gives each triangle a colour of its own: a coarser teapot keeps
                // triangles wider than the pixel left out along their edges.
                scene.objects[teapot].mesh = MeshKind::Teapot { level: 2 };
            }
            let samples = reference_samples(&scene, model);
            let gpu = common::render(&mut renderer, &scene, model, WIDTH, HEIGHT);
            let gpu_lit_by = gpu_decisions(&mut renderer, &scene, model);
            let name = format!("mirrored-{m}-{}", model.name());
            let result = compare(&gpu, &samples, &gpu_lit_by, per_face, &name);
            // Each mirrored object must be a real part of what is compared.
            for object in [teapot, cube] {
                let count = (0..samples.len())
                    .filter(|&i| samples[i].is_some_and(|s| s.object == object))
                    .filter(|&i| {
                        let (x, y) = ((i as u32 % WIDTH) as i32, (i as u32 / WIDTH) as i32);
                        !near_an_edge(&samples, x, y, per_face)
                    })
                    .count();
                assert!(
                    count > 500,
                    "{name}: only {count} pixels of object {object}"
                );
            }
            let Comparison {
                worst,
                compared,
                maps_differ,
            } = result;
            eprintln!(
                "{name}: {compared} pixels compared, worst {worst}/255; maps and trace \
                 differ on {maps_differ}"
            );
            if worst > TOLERANCE || maps_differ * 200 > compared {
                failures.push(format!(
                    "{name}: {worst}/255 over {compared} pixels, {maps_differ} of them with \
                     another shadow decision"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_reference_draws_a_mirrored_scene_as_its_mirror_image() {
    // CPU only: were the mirrored triangles not reversed, the reference would show the
    // objects' insides (and agree with a GPU that does the same).
    let model = ShadingModel::Phong;
    for (m, mirror) in MIRRORS.into_iter().enumerate() {
        let a = reference_samples(&mirrored(mirror), model);
        let b = reference_samples(&mirror_image(mirror), model);
        let (mut compared, mut close) = (0u32, 0u32);
        for y in 0..HEIGHT as i32 {
            for x in 0..WIDTH as i32 {
                let i = (y * WIDTH as i32 + x) as usize;
                let (Some(p), Some(q)) = (a[i], b[i]) else {
                    continue;
                };
                if near_an_edge(&a, x, y, false) {
                    continue;
                }
                compared += 1;
                let d = (0..3)
                    .map(|c| (i32::from(p.colour[c]) - i32::from(q.colour[c])).abs())
                    .max()
                    .unwrap_or(0);
                close += u32::from(d <= TOLERANCE && p.object == q.object);
            }
        }
        // The two meshes are triangulated differently (a quad's diagonal mirrors with it),
        // which could move the odd pixel of a smooth surface (llvmpipe: none moves).
        let share = f64::from(close) / f64::from(compared.max(1));
        eprintln!("mirror {m}: {close} of {compared} pixels within {TOLERANCE}/255");
        assert!(
            compared > WIDTH * HEIGHT / 3 && share > 0.999,
            "mirror {m}: {close} of {compared} pixels within {TOLERANCE}/255"
        );
    }
}
