//! The GPU's PCF kernels against their CPU reference (`shading::shadow_filter`), pixel by
//! pixel: a plane floating above a floor, out of the camera's sight, throws a straight-edged
//! shadow across it. After each frame the test reads the light's map back, and for every floor
//! pixel projects the pixel's surface point into the map as shadow.wgsl does, weighs the
//! map's comparisons with the reference's kernel weights (which integrate the kernel over each
//! texel, while the GPU takes Castaño's bilinear comparison taps) and compares that visibility
//! with the shadow term view's. The map is coarse (256²), so each edge ramps over many pixels
//! and every subtexel place is met; the bias is far larger than the floor's depth change across
//! a kernel and far smaller than the gap to the plane, so no comparison is a coin toss.

use crate::common;
use crate::fixtures::{grey_material, pixel_ray};

use glam::{Vec3, Vec4Swizzles};
use shadelab::render::{Renderer, read_depth_layer};
use shadelab::scene::{
    Camera, Light, LightKind, LightView, MeshKind, Object, PcfKernel, Projection, Scene,
    ShadowCull, ShadowTechnique, TermView, Transform, cube_face,
};
use shadelab::shading::ShadingModel;
use shadelab::shading::shadow_filter;

pub(crate) const WIDTH: u32 = 320;
pub(crate) const HEIGHT: u32 = 240;
pub(crate) const RESOLUTION: u32 = 256;
pub(crate) const CONSTANT_BIAS: f32 = 0.01;
/// Runs the kernel-scaled slope term through both sides; small beside the constant bias even
/// times Poisson's scale at the floor's steepest tan θ (about 1.2), so the floor's own
/// comparisons stay clear and the ramps stay the occluder's (shadow_agreement checks the scale's
/// effect, V = 1 on lit slopes; the unit tests its derivation).
pub(crate) const SLOPE_BIAS: f32 = 0.001;
/// The GPU's 8-bit output and its filter's subtexel precision.
pub(crate) const TOLERANCE: f32 = 2.0 / 255.0;

pub(crate) fn lights() -> [Light; 3] {
    [
        Light {
            kind: LightKind::Directional,
            direction: Vec3::new(0.3, -1.0, 0.2),
            ..Light::default()
        },
        Light {
            kind: LightKind::Spot,
            position: Vec3::new(0.4, 4.5, 0.6),
            direction: Vec3::new(-0.1, -1.0, 0.05),
            inner_cone: 40.0,
            outer_cone: 50.0,
            ..Light::default()
        },
        Light {
            kind: LightKind::Point,
            position: Vec3::new(0.4, 4.5, 0.6),
            ..Light::default()
        },
    ]
}

/// The floor (8×8 at y = 0), the plane at y = 2.5 turned 20° about y (its edge crosses the
/// map's texels at every slant), lit by `light`; the camera at y = 2 looking down sees only
/// the floor.
pub(crate) fn scene(light: Light, kernel: PcfKernel) -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.0, 2.0, 3.5),
        fov_y: 45.0,
        near: 0.1,
        far: 50.0,
        ..Camera::default()
    };
    camera.look_at(Vec3::new(0.0, 0.0, 0.5));
    let mut scene = Scene {
        objects: vec![
            Object {
                name: "floor".into(),
                mesh: MeshKind::Plane { subdivisions: 1 },
                transform: Transform {
                    scale: Vec3::new(4.0, 1.0, 4.0),
                    ..Transform::default()
                },
                material: grey_material(),
                ..Object::default()
            },
            Object {
                name: "occluder".into(),
                mesh: MeshKind::Plane { subdivisions: 1 },
                transform: Transform {
                    translation: Vec3::new(-1.6, 2.5, 0.0),
                    rotation: Vec3::new(0.0, 20.0, 0.0),
                    scale: Vec3::new(1.5, 1.0, 2.0),
                },
                material: grey_material(),
                ..Object::default()
            },
        ],
        lights: vec![light],
        camera,
        ..Scene::default()
    };
    scene.settings.show_light_markers = false;
    scene.settings.term = TermView::Shadow;
    let shadows = &mut scene.settings.shadows;
    shadows.technique = ShadowTechnique::Map;
    shadows.resolution = RESOLUTION;
    shadows.constant_bias = CONSTANT_BIAS;
    shadows.slope_bias = SLOPE_BIAS;
    shadows.kernel = kernel;
    // Both faces of the occluder reach the map.
    shadows.cull = ShadowCull::None;
    scene
}

/// Per pixel, the floor point its centre sees, if it sees the floor.
/// The first light's views and its map layers as the GPU drew them, read back.
pub(crate) fn light_maps(renderer: &Renderer) -> (Vec<shadelab::scene::LightView>, Vec<Vec<f32>>) {
    let map = renderer.shadow_map().expect("shadows are on");
    let layers = map.layers_of(0).expect("the light casts");
    let maps = (0..layers.views.len() as u32)
        .map(|k| {
            read_depth_layer(
                renderer.device(),
                renderer.queue(),
                map.texture,
                layers.first_layer + k,
                RESOLUTION,
            )
            .expect("read the map's layer")
        })
        .collect();
    (layers.views.clone(), maps)
}

pub(crate) fn floor_points(scene: &Scene) -> Vec<(u32, u32, Vec3)> {
    let mut points = Vec::new();
    for y in 0..HEIGHT {
        for x in 0..WIDTH {
            let (near, dir) = pixel_ray(scene, x, y, WIDTH, HEIGHT);
            if dir.y >= 0.0 {
                continue;
            }
            let p = near + dir * (-near.y / dir.y);
            // Away from the floor's edge.
            if p.x.abs().max(p.z.abs()) < 3.8 {
                points.push((x, y, p));
            }
        }
    }
    points
}

/// Where the floor's point p looks its visibility up, as shadow.wgsl does: the texel
/// coordinates in `view`'s map and the reference depth biased by the CPU reference's rule for
/// `kernel`; `None` outside the map (lit there).
pub(crate) fn lookup(
    view: &LightView,
    light: &Light,
    kernel: PcfKernel,
    p: Vec3,
) -> Option<([f32; 2], f32)> {
    let clip = view.view_projection * p.extend(1.0);
    if clip.w <= 0.0 {
        return None;
    }
    let ndc = clip.xyz() / clip.w;
    if ndc.x.abs() > 1.0 || ndc.y.abs() > 1.0 {
        return None;
    }
    let depth = match view.projection {
        Projection::Orthographic => ndc.z,
        Projection::Perspective => p.distance(view.eye) / view.far,
    };
    let uv = [ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5];
    let at = [uv[0] * RESOLUTION as f32, uv[1] * RESOLUTION as f32];
    // The floor's normal is +y and faces every light here.
    let to_light = match light.kind {
        LightKind::Directional => -light.direction,
        _ => light.position - p,
    };
    let cos_theta = to_light.normalize().y;
    let reference =
        shadow_filter::reference_depth(kernel, CONSTANT_BIAS, SLOPE_BIAS, depth, cos_theta);
    Some((at, reference))
}

/// What one kernel and light gave: pixels compared, beyond the tolerance, on the ramp.
struct Outcome {
    compared: usize,
    off: Vec<(u32, u32, f32, f32)>,
    partial: usize,
    not_binary: usize,
    largest: f32,
}

fn compare(renderer: &mut Renderer, light: &Light, kernel: PcfKernel) -> Outcome {
    let scene = scene(light.clone(), kernel);
    let image = common::render(renderer, &scene, ShadingModel::Phong, WIDTH, HEIGHT);
    let (views, maps) = light_maps(renderer);
    let mut outcome = Outcome {
        compared: 0,
        off: Vec::new(),
        partial: 0,
        not_binary: 0,
        largest: 0.0,
    };
    for (x, y, p) in floor_points(&scene) {
        let face = if light.kind == LightKind::Point {
            cube_face(p - light.position)
        } else {
            0
        };
        let expected = match lookup(&views[face], light, kernel, p) {
            None => 1.0,
            Some((at, reference)) => {
                let depths = &maps[face];
                shadow_filter::visibility(kernel, at, reference, RESOLUTION, |i, j| {
                    depths[(j * RESOLUTION + i) as usize]
                })
            }
        };
        let got = common::brightness(image.get_pixel(x, y));
        outcome.compared += 1;
        outcome.largest = outcome.largest.max((got - expected).abs());
        if (got - expected).abs() > TOLERANCE {
            outcome.off.push((x, y, got, expected));
        }
        if expected > 0.05 && expected < 0.95 {
            outcome.partial += 1;
        }
        let level = image.get_pixel(x, y)[0];
        if level != 0 && level != 255 {
            outcome.not_binary += 1;
        }
    }
    if !outcome.off.is_empty() {
        common::save(
            &image,
            &format!("pcf-filter-{:?}-{}.png", light.kind, kernel.name()),
        );
    }
    outcome
}

/// Every kernel and light kind: the GPU's visibility within 2/255 of the reference's on at
/// least 99.5 % of the floor's pixels (the rest: lookups within float noise of a texel's edge),
/// with a ramp of partly lit pixels for each soft kernel, and none for the hard one.
#[test]
fn every_kernel_weighs_the_maps_comparisons_as_the_cpu_reference_does() {
    let mut renderer = common::renderer();
    let mut failures = Vec::new();
    let mut report = Vec::new();
    for light in lights() {
        for kernel in PcfKernel::ALL {
            let outcome = compare(&mut renderer, &light, kernel);
            let name = format!("{:?} {}", light.kind, kernel.name());
            let share = 1.0 - outcome.off.len() as f64 / outcome.compared.max(1) as f64;
            report.push(format!(
                "{name}: {:.3} % of {} within 2/255 (largest difference {:.2}/255), {} on the \
                 ramp",
                share * 100.0,
                outcome.compared,
                outcome.largest * 255.0,
                outcome.partial
            ));
            if outcome.compared < 20_000 || share < 0.995 {
                failures.push(format!(
                    "{name}: {} of {} pixels off, e.g. (x, y, GPU, CPU) {:?}",
                    outcome.off.len(),
                    outcome.compared,
                    &outcome.off[..outcome.off.len().min(4)]
                ));
            }
            match kernel {
                PcfKernel::Hard if outcome.not_binary > 0 => failures.push(format!(
                    "{name}: {} pixels neither 0 nor 1: the hard edge must stay hard",
                    outcome.not_binary
                )),
                PcfKernel::Hard => {}
                _ if outcome.partial < 500 => failures.push(format!(
                    "{name}: only {} pixels on the edge's ramp: the set-up tests too little",
                    outcome.partial
                )),
                _ => {}
            }
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
