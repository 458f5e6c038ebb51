//! The term views show the parts of the equation: for every model, the ambient, diffuse and
//! specular renders summed per pixel equal the full render, and the normals view shows the
//! normal each model lights with, exactly as the CPU reference computes it.

mod common;

use glam::Vec3;
use shadelab::scene::{
    Attenuation, Camera, Light, LightKind, Material, MeshKind, Object, OutputMode, RenderSettings,
    Scene, Transform,
};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::{ShadingModel, TermView, encode_output};

const SIZE: u32 = 160;
const TOLERANCE: i32 = 2;

/// A smooth sphere and a faceted cube under one light of each kind, dim enough that no model's
/// full value reaches 1 anywhere (the test checks this): so no channel clips and the terms add
/// up exactly, in Gouraud's clamped vertex colours too.
fn scene(term: TermView, output: OutputMode) -> Scene {
    let material = Material {
        name: "test".into(),
        ambient: Vec3::new(0.2, 0.15, 0.1),
        diffuse: Vec3::new(0.5, 0.4, 0.3),
        specular: Vec3::splat(0.5),
        shininess: 20.0,
        emission: glam::Vec3::ZERO,
    };
    let mut camera = Camera {
        position: Vec3::new(0.6, 0.5, 2.4),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    Scene {
        objects: vec![
            Object {
                name: "sphere".into(),
                mesh: MeshKind::Sphere {
                    segments: 20,
                    rings: 10,
                },
                transform: Transform {
                    translation: Vec3::new(-0.25, 0.0, 0.0),
                    scale: Vec3::splat(1.3),
                    ..Transform::default()
                },
                material: material.clone(),
                ..Object::default()
            },
            Object {
                name: "cube".into(),
                mesh: MeshKind::Cube { subdivisions: 2 },
                transform: Transform {
                    translation: Vec3::new(0.7, -0.1, -0.2),
                    rotation: Vec3::new(20.0, 35.0, 0.0),
                    scale: Vec3::splat(0.6),
                },
                material,
                ..Object::default()
            },
        ],
        lights: vec![
            Light {
                kind: LightKind::Point,
                position: Vec3::new(1.5, 1.2, 2.0),
                ambient: Vec3::splat(0.2),
                diffuse: Vec3::splat(0.7),
                specular: Vec3::splat(0.6),
                attenuation: Attenuation {
                    constant: 1.0,
                    linear: 0.05,
                    quadratic: 0.0,
                },
                ..Light::default()
            },
            Light {
                kind: LightKind::Directional,
                direction: Vec3::new(0.5, -0.3, -1.0),
                ambient: Vec3::splat(0.05),
                diffuse: Vec3::new(0.15, 0.15, 0.25),
                specular: Vec3::splat(0.2),
                ..Light::default()
            },
            Light {
                kind: LightKind::Spot,
                position: Vec3::new(-1.2, 1.5, 1.5),
                direction: Vec3::new(1.0, -1.2, -1.3),
                ambient: Vec3::ZERO,
                diffuse: Vec3::new(0.2, 0.25, 0.3),
                specular: Vec3::splat(0.2),
                inner_cone: 15.0,
                outer_cone: 30.0,
                ..Light::default()
            },
        ],
        camera,
        settings: RenderSettings {
            term,
            output,
            show_light_markers: false,
            background: Vec3::ZERO,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

fn render(
    renderer: &mut shadelab::render::Renderer,
    model: ShadingModel,
    term: TermView,
    output: OutputMode,
) -> image::RgbaImage {
    common::render(renderer, &scene(term, output), model, SIZE, SIZE)
}

#[test]
fn ambient_plus_diffuse_plus_specular_is_the_full_render() {
    let mut renderer = common::renderer();
    for model in ShadingModel::ALL {
        let [full, ambient, diffuse, specular] = [
            TermView::Full,
            TermView::Ambient,
            TermView::Diffuse,
            TermView::Specular,
        ]
        .map(|term| render(&mut renderer, model, term, OutputMode::Display));
        let (mut worst, mut worst_at, mut brightest, mut lit) = (0, (0, 0), 0u8, 0u32);
        let mut term_pixels = [0u32; 3];
        for (x, y, f) in full.enumerate_pixels() {
            let parts = [&ambient, &diffuse, &specular].map(|image| *image.get_pixel(x, y));
            for (count, p) in term_pixels.iter_mut().zip(&parts) {
                *count += u32::from(p.0[..3].iter().any(|&c| c > 4));
            }
            for c in 0..3 {
                let sum: i32 = parts.iter().map(|p| i32::from(p[c])).sum();
                let d = (sum - i32::from(f[c])).abs();
                if d > worst {
                    (worst, worst_at) = (d, (x, y));
                }
                brightest = brightest.max(f[c]);
            }
            lit += u32::from(f.0[..3] != [0, 0, 0]);
        }
        let name = model.name();
        if std::env::var_os("SAVE_TERMS").is_some() || worst > TOLERANCE || brightest == 255 {
            for (image, term) in [
                (&full, "full"),
                (&ambient, "ambient"),
                (&diffuse, "diffuse"),
                (&specular, "specular"),
            ] {
                common::save(image, &format!("terms-{name}-{term}.png"));
            }
        }
        assert!(lit > SIZE * SIZE / 4, "{name}: only {lit} pixels lit");
        // The scene is chosen so that no full value clips; then the sum is exact.
        assert!(brightest < 255, "{name}: the full render saturates");
        assert!(
            term_pixels[0] > lit / 2 && term_pixels[1] > lit / 2,
            "{name}: ambient and diffuse show on too few pixels: {term_pixels:?} of {lit}"
        );
        if model.has_specular() {
            assert!(
                term_pixels[2] > 20,
                "{name}: the specular view shows no highlight"
            );
        } else {
            assert_eq!(
                term_pixels[2], 0,
                "{name}: a specular term without specular"
            );
        }
        assert!(
            worst <= TOLERANCE,
            "{name}: ambient + diffuse + specular differs from the full render by {worst}/255 \
             at {worst_at:?}; images in target/test-output/terms-{name}-*.png"
        );
    }
}

#[test]
fn normals_view_shows_the_normal_each_model_lights_with() {
    let mut renderer = common::renderer();
    // Linear output, to check that normals are written as they are, never sRGB-encoded.
    for output in [OutputMode::Linear, OutputMode::Display] {
        let scene = scene(TermView::Normals, output);
        let reference = ReferenceRenderer::new(&scene, SIZE, SIZE);
        let ctx = reference.context();
        // Ray-cast once; each model shades the same hit.
        let hits: Vec<_> = (0..SIZE * SIZE)
            .map(|i| reference.pixel(ShadingModel::Phong, i % SIZE, i / SIZE))
            .collect();
        for model in ShadingModel::ALL {
            let gpu = common::render(&mut renderer, &scene, model, SIZE, SIZE);
            let (mut compared, mut worst, mut worst_at) = (0u32, 0i32, (0, 0));
            let (mut lo, mut hi) = (Vec3::ONE, Vec3::ZERO);
            for (i, hit) in hits.iter().enumerate() {
                let Some(px) = hit else { continue };
                // Within a pixel of a triangle edge the rasteriser may pick the neighbour.
                if px.edge_distance_px < 1.0 {
                    continue;
                }
                let material = &scene.objects[px.object].material;
                let want = encode_output(
                    model.shade(&px.triangle, px.bary, material, &ctx),
                    OutputMode::Display,
                );
                let (x, y) = (i as u32 % SIZE, i as u32 / SIZE);
                let got = gpu.get_pixel(x, y);
                let d = (0..3)
                    .map(|c| (i32::from(got[c]) - (want[c] * 255.0).round() as i32).abs())
                    .max()
                    .unwrap_or(0);
                if d > worst {
                    (worst, worst_at) = (d, (x, y));
                }
                lo = lo.min(want);
                hi = hi.max(want);
                compared += 1;
            }
            let name = format!("{}-{output:?}", model.name());
            assert!(
                compared > SIZE * SIZE / 8,
                "{name}: only {compared} compared"
            );
            // Normals pointing left, right, up and down the image.
            assert!(
                (hi - lo).min_element() > 0.4,
                "{name}: too little variation in the normals ({lo}..{hi})"
            );
            if worst > TOLERANCE {
                let path = common::save(&gpu, &format!("normals-{name}.png"));
                panic!(
                    "{name}: normals view differs from the CPU normal colour by {worst}/255 at \
                     {worst_at:?}; image at {}",
                    path.display()
                );
            }
        }
    }
}
