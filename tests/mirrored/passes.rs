//! The other passes that draw the objects draw a mirrored one as its mirror image: the scene
//! pass's normals (the normal matrix of a mirror keeps them outward), SSAO's pre-pass (its
//! depth and normals, seen in the AO term view) and the wireframe overlay. Each view of the
//! mirrored scene against the same view of the same shapes unmirrored: nearly every covered
//! pixel within 2/255. The two meshes differ in their quads' diagonals (which mirror with
//! them): a wireframe shows those diagonals, so it is held to a looser share (llvmpipe: 98.3 %
//! with the mirrored triangles reversed, 94.4 % with the overlay drawing them unreversed).

use crate::common;
use crate::{HEIGHT, MIRRORS, WIDTH, mirror_image, mirrored};

use image::RgbaImage;
use shadelab::render::Specialisation;
use shadelab::scene::{AoTechnique, Scene, TermView};
use shadelab::shading::ShadingModel;

/// The share of pixels within 2/255 of each other, over the pixels not red (the background)
/// in `want`.
fn share_within(got: &RgbaImage, want: &RgbaImage) -> (f64, u32) {
    let (mut compared, mut close) = (0u32, 0u32);
    for (p, q) in got.pixels().zip(want.pixels()) {
        if q.0[..3] == [255, 0, 0] {
            continue;
        }
        compared += 1;
        close += u32::from((0..3).all(|c| p.0[c].abs_diff(q.0[c]) <= 2));
    }
    (f64::from(close) / f64::from(compared.max(1)), compared)
}

/// A view's name, how it is set up, and the share of pixels it must have within 2/255.
type View = (&'static str, fn(&mut Scene), f64);

#[test]
fn normals_ssao_and_wireframe_show_the_mirror_image() {
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    let views: [View; 3] = [
        ("normals", |s| s.settings.term = TermView::Normals, 0.995),
        (
            "ssao",
            |s| {
                s.settings.ambient_occlusion.technique = AoTechnique::Ssao;
                s.settings.term = TermView::Ao;
            },
            0.99,
        ),
        ("wireframe", |s| s.settings.wireframe = true, 0.975),
    ];
    let mut report = Vec::new();
    for (m, mirror) in MIRRORS.into_iter().enumerate() {
        for (view, set, least) in views {
            let [mut a, mut b] = [mirrored(mirror), mirror_image(mirror)];
            for scene in [&mut a, &mut b] {
                set(scene);
                scene.settings.background = glam::Vec3::X;
            }
            let got = common::render(&mut renderer, &a, ShadingModel::Phong, WIDTH, HEIGHT);
            let want = common::render(&mut renderer, &b, ShadingModel::Phong, WIDTH, HEIGHT);
            let (share, compared) = share_within(&got, &want);
            let name = format!("mirror {m}, {view}");
            report.push(format!("{name}: {:.3} % of {compared}", share * 100.0));
            if share < least {
                common::save(&got, &format!("mirrored-{m}-{view}.png"));
                common::save(&want, &format!("mirror-image-{m}-{view}.png"));
            }
            assert!(compared > WIDTH * HEIGHT / 3, "{name}: {compared} pixels");
            assert!(
                share >= least,
                "{name}: only {:.3} % of {compared} pixels within 2/255 (at least {:.1} % \
                 must be); images in target/test-output",
                share * 100.0,
                least * 100.0
            );
        }
    }
    eprintln!("{}", report.join("\n"));
}
