//! The false-colour luminance view (`term: luminance`): the tone pass's bands equal the CPU
//! reference's (`shading::tone::false_colour` of the exposed full sum) at the pixels of a lit
//! scene, at 0 EV and at +2 EV (where more of it clips, red). Radiance is stored as half floats
//! between the passes, so a pixel within rounding of a band's edge may fall on the other side:
//! at most 1 % of the pixels may differ, and only by one band.

mod common;

use glam::Vec3;
use shadelab::scene::{MeshKind, Scene, TermView};
use shadelab::shading::ShadingModel;
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::tone::false_colour::BANDS;

const SIZE: u32 = 128;

fn band_of(c: [u8; 3]) -> Option<usize> {
    BANDS
        .iter()
        .position(|(_, colour)| (0..3).all(|k| (f32::from(c[k]) - colour[k] * 255.0).abs() <= 1.0))
}

fn scene(ev: f32) -> Scene {
    let mut scene = Scene::default();
    let mut sphere = scene.objects[0].clone();
    sphere.mesh = MeshKind::Sphere {
        segments: 48,
        rings: 24,
    };
    sphere.transform.translation = Vec3::new(-0.9, 0.2, 0.0);
    scene.objects.push(sphere);
    scene.settings.show_light_markers = false;
    scene.settings.term = TermView::Luminance;
    scene.settings.tone.exposure_ev = ev;
    scene
}

#[test]
fn the_tone_pass_bands_equal_the_reference_bands() {
    let mut renderer = common::renderer();
    for ev in [0.0, 2.0] {
        let scene = scene(ev);
        let gpu = common::render(&mut renderer, &scene, ShadingModel::Phong, SIZE, SIZE);
        let reference = ReferenceRenderer::new(&scene, SIZE, SIZE);
        let (mut compared, mut differing, mut bands_seen) = (0u32, 0u32, [false; BANDS.len()]);
        for y in 0..SIZE {
            for x in 0..SIZE {
                let Some(px) = reference.pixel(ShadingModel::Phong, x, y) else {
                    continue;
                };
                if px.edge_distance_px < 1.0 {
                    continue;
                }
                let want = (px.colour * 255.0).round();
                let want = band_of([want.x as u8, want.y as u8, want.z as u8])
                    .expect("the reference's value is a band colour");
                let p = gpu.get_pixel(x, y);
                let got = band_of([p[0], p[1], p[2]]).unwrap_or_else(|| {
                    panic!("{ev} EV: pixel ({x}, {y}) {p:?} is no band's colour")
                });
                bands_seen[want] = true;
                compared += 1;
                if got != want {
                    differing += 1;
                    assert_eq!(
                        got.abs_diff(want),
                        1,
                        "{ev} EV at ({x}, {y}): band {got}, want {want}"
                    );
                }
            }
        }
        eprintln!(
            "{ev} EV: {compared} pixels, {differing} in the next band, bands seen {bands_seen:?}"
        );
        assert!(compared > 800, "{compared} pixels");
        assert!(
            differing * 100 <= compared,
            "{differing} of {compared} pixels differ"
        );
        // 0 EV spans grey to yellow; +2 EV pushes it up to yellow and red.
        let least = if ev > 0.0 { 2 } else { 3 };
        assert!(
            bands_seen.iter().filter(|b| **b).count() >= least,
            "{bands_seen:?}"
        );
        if ev > 0.0 {
            assert!(bands_seen[BANDS.len() - 1], "nothing clips at +{ev} EV");
        }
    }
}
