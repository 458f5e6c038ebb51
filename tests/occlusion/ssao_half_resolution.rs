//! Half-resolution SSAO (the default) against full resolution, on assets/scenes/shadows.ron
//! with its own AO settings: the expected values are the full-resolution path's A and the CPU
//! reference's object per pixel (which says where the outlines are), never the half path's.
//! Over the covered pixels the two A differ little on average; at the outlines between objects,
//! where A differs across the outline, the half-resolution A stays with its own side's
//! full-resolution value instead of taking the other side's (the upsample is depth-aware, so
//! A does not bleed across a silhouette). Switching the resolution makes its textures once; a
//! steady frame at either makes nothing. (Half against the traced reference is in
//! ssao_agreement.rs.)

use crate::common;
use crate::fixtures::grey_level;
use crate::ssao_agreement::shadows_scene;

use shadelab::render::{Msaa, RenderTarget};
use shadelab::scene::{AoResolution, Scene};
use shadelab::shading::reference::ReferenceRenderer;

/// The window's default 1400×880 at 40 %: the same aspect, with outlines many pixels long.
const WIDTH: u32 = 560;
const HEIGHT: u32 = 352;
/// Mean |half − full| over the covered pixels: half resolution blurs over twice the
/// footprint and estimates at a quarter of the pixels, each with a quarter of the samples, so
/// fine detail differs a little (measured 0.8/255; 0.4/255 with every sample at every pixel and
/// a full-size upsample pass).
const MEAN_BOUND: f32 = 4.0 / 255.0;
/// Mean |half − full| over the pixels at an outline (measured 3.3/255; 2.7/255 before).
const OUTLINE_BOUND: f32 = 6.0 / 255.0;
/// The most |half − full| at any outline pixel (measured 52/255; 34/255 with the upsample's
/// normal test, which the lit pass's plane test replaces): A taken from the surface behind a
/// sliver of floor between the teapot's parts came out 191/255 off.
const OUTLINE_WORST: f32 = 64.0 / 255.0;
/// A jump in the distance from the camera across an outline that makes it a depth edge, in
/// scene units (a fifth of the scene's AO radius).
const DEPTH_EDGE: f32 = 0.1;
/// A difference across an outline (in the full-resolution A) large enough that a bleed would
/// show.
const CONTRAST: f32 = 0.08;
/// A difference from the full-resolution A that is more than the coarser blur's.
const NOTICEABLE: f32 = 24.0 / 255.0;
/// The share of such depth-edge pixels whose half-resolution A is nearer the other side's
/// value than their own, and off by more than [`NOTICEABLE`] (measured 4.7 %, 11 of 236 pixels;
/// 2 % with a full-size upsample pass reading the pre-pass's normals).
const BLEED_SHARE: f64 = 0.05;

fn with_resolution(scene: &Scene, resolution: AoResolution) -> Scene {
    let mut scene = scene.clone();
    scene.settings.ambient_occlusion.resolution = resolution;
    scene
}

#[test]
fn half_resolution_ssao_is_close_to_full_and_does_not_bleed_across_outlines() {
    let scene = shadows_scene();
    let model = scene.settings.model;
    let mut renderer = common::renderer();
    let half = common::render(
        &mut renderer,
        &with_resolution(&scene, AoResolution::Half),
        model,
        WIDTH,
        HEIGHT,
    );
    let full = common::render(
        &mut renderer,
        &with_resolution(&scene, AoResolution::Full),
        model,
        WIDTH,
        HEIGHT,
    );
    // The object at each pixel, and whether its centre is well inside its triangle (the
    // rasteriser may pick the neighbouring surface within half a pixel of an edge).
    let reference = ReferenceRenderer::new(&scene, WIDTH, HEIGHT);
    // And its distance from the camera, which says where an outline is a depth edge (a
    // silhouette) rather than a crease where two objects touch.
    let eye = scene.camera.position;
    let seen: Vec<Option<(usize, bool, f32)>> = (0..HEIGHT)
        .flat_map(|y| (0..WIDTH).map(move |x| (x, y)))
        .map(|(x, y)| {
            reference.pixel(model, x, y).map(|p| {
                (
                    p.object,
                    p.edge_distance_px >= 0.5,
                    (p.point - eye).length(),
                )
            })
        })
        .collect();
    let at = |x: u32, y: u32| seen[(y * WIDTH + x) as usize];

    let (mut covered, mut sum) = (0u32, 0.0f64);
    let (mut outline, mut outline_sum) = (0u32, 0.0f64);
    let (mut contrasted, mut bled) = (0u32, 0u32);
    let mut worst = (0.0f32, 0, 0);
    for y in 1..HEIGHT - 1 {
        for x in 1..WIDTH - 1 {
            let Some((object, clear, distance)) = at(x, y) else {
                continue;
            };
            let (h, f) = (grey_level(&half, x, y), grey_level(&full, x, y));
            covered += 1;
            sum += f64::from((h - f).abs());
            if !clear {
                continue;
            }
            // The 4-neighbours on another object (or on none): across an outline.
            let across: Vec<(u32, u32)> = [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)]
                .into_iter()
                .filter(|&(qx, qy)| at(qx, qy).map(|(o, _, _)| o) != Some(object))
                .collect();
            if across.is_empty() {
                continue;
            }
            outline += 1;
            outline_sum += f64::from((h - f).abs());
            if (h - f).abs() > worst.0 {
                worst = ((h - f).abs(), x, y);
            }
            for (qx, qy) in across {
                let Some((_, _, other_distance)) = at(qx, qy) else {
                    continue;
                };
                if (other_distance - distance).abs() < DEPTH_EDGE {
                    continue;
                }
                let other = grey_level(&full, qx, qy);
                if (other - f).abs() < CONTRAST {
                    continue;
                }
                contrasted += 1;
                // Nearer the other side, and by more than the blurs' own differences.
                let bleeds = (h - other).abs() < (h - f).abs() && (h - f).abs() > NOTICEABLE;
                bled += u32::from(bleeds);
            }
        }
    }
    let mean = (sum / f64::from(covered.max(1))) as f32;
    let outline_mean = (outline_sum / f64::from(outline.max(1))) as f32;
    let bled_share = f64::from(bled) / f64::from(contrasted.max(1));
    let report = format!(
        "half against full resolution over {covered} covered pixels: mean |difference| \
         {:.2}/255 (at most {:.0}/255); over {outline} outline pixels {:.2}/255 (at most \
         {:.0}/255, worst {:.0}/255 at {:?}, at most {:.0}/255); {bled} of {contrasted} pixels at a depth edge \
         with a contrast of {CONTRAST} across are nearer the other side's A than their own and \
         off by more than {:.0}/255 ({:.1} %, at most {:.0} %)",
        mean * 255.0,
        MEAN_BOUND * 255.0,
        outline_mean * 255.0,
        OUTLINE_BOUND * 255.0,
        worst.0 * 255.0,
        (worst.1, worst.2),
        OUTLINE_WORST * 255.0,
        NOTICEABLE * 255.0,
        bled_share * 100.0,
        BLEED_SHARE * 100.0,
    );
    eprintln!("{report}");
    assert!(
        covered > WIDTH * HEIGHT / 2 && outline > 500 && contrasted > 50,
        "too little to compare: {report}"
    );
    if mean > MEAN_BOUND
        || outline_mean > OUTLINE_BOUND
        || worst.0 > OUTLINE_WORST
        || bled_share > BLEED_SHARE
    {
        common::save(&half, "ssao-half-resolution.png");
        let path = common::save(&full, "ssao-full-resolution.png");
        panic!("{report}; images in {}", path.display());
    }
}

#[test]
fn switching_the_resolution_makes_its_textures_once() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let target = RenderTarget::new(&gpu.device, WIDTH, HEIGHT, Msaa::Off).expect("target");
    let scene = shadows_scene();
    let half = with_resolution(&scene, AoResolution::Half);
    let full = with_resolution(&scene, AoResolution::Full);
    let model = scene.settings.model;
    renderer.render(&half, model, &target).expect("render");
    renderer.render(&full, model, &target).expect("render");
    // The scene pass's specialised pipelines are built on a thread of their own: not AO's.
    assert!(
        renderer.wait_for_specialised(std::time::Duration::from_secs(120)),
        "specialised pipelines still building after 120 s"
    );
    renderer.render(&half, model, &target).expect("render");
    let before = renderer.resources_created();
    for _ in 0..3 {
        renderer.render(&half, model, &target).expect("render");
        renderer.render(&half, model, &target).expect("render");
        renderer.render(&full, model, &target).expect("render");
    }
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("poll");
    assert_eq!(
        renderer.resources_created(),
        before,
        "steady frames or switching between kept resolutions created GPU objects"
    );
}
