//! A mirrored caster casts the shadow its mirror-image geometry casts: in the shadow term view,
//! one light at a time and under each of the depth pass's cull settings, the GPU's lit/shadowed
//! decision on the mirrored scene agrees with its decision on the same shapes unmirrored on at
//! least 99.9 % of the covered pixels, leaving out a 2-pixel band around the unmirrored
//! image's own edges (the band of tests/occlusion/shadow_agreement.rs, whose maps-against-trace
//! figure is 99.5 %). The two meshes differ only in their quads' diagonals (which mirror with
//! them), so the maps may differ by a texel along an edge, never in a region: llvmpipe agrees
//! on 100.000 % in every case. A depth pass drawing the mirrored casters unreversed under
//! `cull: back` agreed on 99.45 % (the casters' own lit faces were missing from the map).
//! `cull: front` must mean the faces turned away from the light for a mirrored object too.

use crate::common;
use crate::{HEIGHT, MIRRORS, WIDTH, mirror_image, mirrored};

use image::RgbaImage;
use shadelab::render::{Renderer, Specialisation};
use shadelab::scene::{Scene, ShadowCull, TermView};

const BAND: i32 = 2;

/// The shadow term view of `scene` with only light `only` on.
fn shadow_view(renderer: &mut Renderer, scene: &Scene, only: usize) -> RgbaImage {
    let mut scene = common::lit_by_only(scene, only);
    scene.settings.term = TermView::Shadow;
    scene.settings.background = glam::Vec3::X;
    common::render(renderer, &scene, scene.settings.model, WIDTH, HEIGHT)
}

/// Per pixel: `None` on the (red) background, else whether the view (grey) says lit.
fn decisions(image: &RgbaImage) -> Vec<Option<bool>> {
    image
        .pixels()
        .map(|p| (p.0[0] == p.0[1]).then_some(p.0[0] > 127))
        .collect()
}

fn near_an_edge(decisions: &[Option<bool>], x: i32, y: i32) -> bool {
    let here = decisions[(y * WIDTH as i32 + x) as usize];
    (-BAND..=BAND).any(|dy| {
        (-BAND..=BAND).any(|dx| {
            let (nx, ny) = (x + dx, y + dy);
            (0..WIDTH as i32).contains(&nx)
                && (0..HEIGHT as i32).contains(&ny)
                && decisions[(ny * WIDTH as i32 + nx) as usize] != here
        })
    })
}

#[test]
fn a_mirrored_caster_casts_its_mirror_images_shadow_under_every_cull_setting() {
    let mut renderer = common::renderer();
    // The pipelines' kind plays no part in which triangles a pass draws.
    renderer.set_specialisation(Specialisation::Generic);
    let mut report = Vec::new();
    for (m, mirror) in MIRRORS.into_iter().enumerate() {
        for cull in ShadowCull::ALL {
            let mut a = mirrored(mirror);
            let mut b = mirror_image(mirror);
            a.settings.shadows.cull = cull;
            b.settings.shadows.cull = cull;
            for only in 0..a.lights.len() {
                let got = shadow_view(&mut renderer, &a, only);
                let want = shadow_view(&mut renderer, &b, only);
                let (got, want) = (decisions(&got), decisions(&want));
                let (mut compared, mut agreed, mut shadowed) = (0u32, 0u32, 0u32);
                for y in 0..HEIGHT as i32 {
                    for x in 0..WIDTH as i32 {
                        let i = (y * WIDTH as i32 + x) as usize;
                        let Some(lit) = want[i] else { continue };
                        if near_an_edge(&want, x, y) {
                            continue;
                        }
                        compared += 1;
                        agreed += u32::from(got[i] == Some(lit));
                        shadowed += u32::from(!lit);
                    }
                }
                let share = f64::from(agreed) / f64::from(compared.max(1));
                let name = format!("mirror {m}, cull {cull:?}, light {only}");
                report.push(format!("{name}: {:.3} % of {compared}", share * 100.0));
                assert!(
                    shadowed > compared / 100 && compared > WIDTH * HEIGHT / 4,
                    "{name}: {shadowed} shadowed of {compared}: the view must show shadows"
                );
                assert!(
                    share >= 0.999,
                    "{name}: only {:.3} % of {compared} pixels agree",
                    share * 100.0
                );
            }
        }
    }
    eprintln!("{}", report.join("\n"));
}
