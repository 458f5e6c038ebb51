//! The GPU draws exactly the reference equations: a plane facing the camera under point lights,
//! each pixel compared with the CPU reference evaluated at the surface point under the pixel
//! centre (ray–plane intersection). Bound: 2/255 per channel.

mod common;

use glam::Vec3;
use shadelab::scene::{
    BlinnFactor, Camera, Light, Material, MeshKind, Object, OutputMode, RenderSettings, Scene,
    Transform,
};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::{Evaluation, ShadingModel};

const SIZE: u32 = 256;
const TOLERANCE: i32 = 2;

/// A two-triangle plane turned to face +Z, seen slightly from the side (so perspective-correct
/// interpolation matters), under one or two white-ish point lights.
fn plane_scene(output: OutputMode, blinn_factor: BlinnFactor, two_lights: bool) -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.6, 0.35, 2.8),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let mut lights = vec![Light {
        position: Vec3::new(0.3, 0.4, 1.2),
        ambient: Vec3::splat(0.3),
        diffuse: Vec3::new(1.0, 0.95, 0.9),
        specular: Vec3::ONE,
    }];
    if two_lights {
        lights.push(Light {
            position: Vec3::new(-0.8, -0.5, 0.9),
            ambient: Vec3::splat(0.1),
            diffuse: Vec3::new(0.2, 0.3, 0.6),
            specular: Vec3::new(0.5, 0.5, 0.8),
        });
    }
    Scene {
        objects: vec![Object {
            name: "plane".into(),
            mesh: MeshKind::Plane { subdivisions: 1 },
            transform: Transform {
                rotation: Vec3::new(90.0, 0.0, 0.0),
                ..Transform::default()
            },
            material: Material {
                name: "test".into(),
                ambient: Vec3::new(0.2, 0.15, 0.1),
                diffuse: Vec3::new(0.6, 0.5, 0.4),
                specular: Vec3::new(0.8, 0.8, 0.8),
                shininess: 24.0,
            },
        }],
        lights,
        camera,
        settings: RenderSettings {
            output,
            blinn_factor,
            show_light_markers: false,
            background: Vec3::ZERO,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

fn check(model: ShadingModel, scene: &Scene, name: &str) {
    let mut renderer = common::renderer();
    let gpu = common::render(&mut renderer, scene, model, SIZE, SIZE);
    let reference = ReferenceRenderer::new(scene, SIZE, SIZE);

    let mut expected = image::RgbaImage::new(SIZE, SIZE);
    let mut diff = image::RgbaImage::new(SIZE, SIZE);
    let (mut compared, mut worst, mut worst_at) = (0u32, 0i32, (0, 0));
    let (mut lo, mut hi) = (f32::MAX, f32::MIN);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let Some(px) = reference.pixel(model, x, y) else {
                continue;
            };
            // Within a pixel of a triangle edge the rasteriser may pick the neighbour.
            if px.edge_distance_px < 1.0 {
                continue;
            }
            let want = (px.colour * 255.0).round();
            expected.put_pixel(
                x,
                y,
                image::Rgba([want.x as u8, want.y as u8, want.z as u8, 255]),
            );
            let got = gpu.get_pixel(x, y);
            let d = (0..3)
                .map(|c| (i32::from(got[c]) - want[c] as i32).abs())
                .max()
                .unwrap_or(0);
            let shade = (d * 60).min(255) as u8;
            diff.put_pixel(x, y, image::Rgba([shade, shade, shade, 255]));
            if d > worst {
                (worst, worst_at) = (d, (x, y));
            }
            compared += 1;
            lo = lo.min(px.colour.element_sum());
            hi = hi.max(px.colour.element_sum());
        }
    }
    // The comparison must cover most of the image and a real range of shades (a highlight).
    assert!(
        compared > SIZE * SIZE / 3,
        "{name}: only {compared} pixels compared"
    );
    // Per-fragment models must show the highlight; the two flat faces must differ.
    let min_range = if model.evaluation() == Evaluation::PerFragment {
        0.5
    } else {
        0.02
    };
    assert!(
        hi - lo > min_range,
        "{name}: too little variation ({lo}..{hi})"
    );
    if worst > TOLERANCE {
        common::save(&gpu, &format!("{name}-actual.png"));
        common::save(&expected, &format!("{name}-expected.png"));
        let path = common::save(&diff, &format!("{name}-difference.png"));
        panic!(
            "{name}: GPU differs from the reference by {worst}/255 at {worst_at:?} \
             (GPU {:?}); images beside {}",
            gpu.get_pixel(worst_at.0, worst_at.1),
            path.display()
        );
    }
}

macro_rules! reference_tests {
    ($($test:ident: $model:expr, $output:expr, $factor:expr, $two:expr;)*) => {$(
        #[test]
        fn $test() {
            let scene = plane_scene($output, $factor, $two);
            check($model, &scene, stringify!($test));
        }
    )*};
}

use BlinnFactor::{Four, One};
use OutputMode::{Display, Linear};
use ShadingModel::{BlinnPhong, Flat, Gouraud, Phong};

reference_tests! {
    phong_display: Phong, Display, Four, false;
    phong_linear: Phong, Linear, Four, false;
    phong_two_lights: Phong, Display, Four, true;
    blinn_phong_display: BlinnPhong, Display, Four, false;
    blinn_phong_linear: BlinnPhong, Linear, Four, false;
    blinn_phong_factor_one: BlinnPhong, Display, One, true;
    gouraud_display: Gouraud, Display, Four, false;
    gouraud_linear: Gouraud, Linear, Four, true;
    flat_display: Flat, Display, Four, false;
    flat_linear: Flat, Linear, Four, true;
}
