//! Shadow maps on the GPU, against geometry computed here: a cube floats above a plane, and a
//! pixel of the plane is in the cube's shadow exactly when the segment from its surface point
//! to the light crosses the cube (a ray–box test on the cube's box, written in this file; the
//! renderer's maps play no part in it). Pixels well inside that shadow (their segment crosses
//! the cube shrunk to 70 %) must be black in the shadow term view, pixels well outside it
//! (missing the cube grown to 150 %) white. The margin leaves room for PCF and texel size.
//!
//! Also: each shadow switch removes the shadow; steady frames and bias or kernel changes
//! create no GPU object; a map beyond the device's limit is an error; shadow passes are timed.

use crate::common;
use crate::fixtures::{grey_material, pixel_ray};

use glam::Vec3;
use shadelab::render::{DrawMode, RenderError, Renderer};
use shadelab::scene::{
    Camera, Light, LightKind, MeshKind, Object, PcfKernel, Scene, ShadowCull, ShadowTechnique,
    TermView, Transform,
};
use shadelab::shading::ShadingModel;

const WIDTH: u32 = 256;
const HEIGHT: u32 = 192;
const CUBE_CENTRE: Vec3 = Vec3::new(0.0, 1.0, 0.0);
const CUBE_SIDE: f32 = 0.6;
const PLANE_HALF: f32 = 4.0;

fn directional() -> Light {
    Light {
        kind: LightKind::Directional,
        direction: Vec3::new(-0.7, -1.0, 0.5),
        ..Light::default()
    }
}

fn spot() -> Light {
    Light {
        kind: LightKind::Spot,
        position: Vec3::new(1.2, 3.0, -0.8),
        direction: Vec3::new(-1.6, -3.0, 1.2),
        inner_cone: 30.0,
        outer_cone: 40.0,
        ..Light::default()
    }
}

fn point() -> Light {
    Light {
        kind: LightKind::Point,
        position: Vec3::new(1.0, 2.2, -0.6),
        ..Light::default()
    }
}

/// The plane (8×8 at y = 0, `subdivisions` per side) and the cube above it, lit by `light`,
/// shadow maps on with a hard kernel, the shadow term view shown.
fn scene(light: Light, subdivisions: u32) -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.0, 5.0, 5.0),
        fov_y: 45.0,
        near: 0.1,
        far: 50.0,
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let mut scene = Scene {
        objects: vec![
            Object {
                name: "plane".into(),
                mesh: MeshKind::Plane { subdivisions },
                transform: Transform {
                    scale: Vec3::new(PLANE_HALF, 1.0, PLANE_HALF),
                    ..Transform::default()
                },
                material: grey_material(),
                ..Object::default()
            },
            Object {
                name: "cube".into(),
                mesh: MeshKind::Cube { subdivisions: 1 },
                transform: Transform {
                    translation: CUBE_CENTRE,
                    scale: Vec3::splat(CUBE_SIDE),
                    ..Transform::default()
                },
                material: grey_material(),
                ..Object::default()
            },
        ],
        lights: vec![light],
        camera,
        ..Scene::default()
    };
    crate::fixtures::show_shadow_maps(&mut scene, 1024);
    scene
}

/// Whether the ray `origin + t·dir`, 0 < t < `t_max`, crosses the box of the cube scaled by
/// `scale` about its centre (the slab test).
fn crosses_cube(origin: Vec3, dir: Vec3, t_max: f32, scale: f32) -> bool {
    let half = Vec3::splat(CUBE_SIDE * 0.5 * scale);
    let (lo, hi) = (CUBE_CENTRE - half, CUBE_CENTRE + half);
    let (mut t0, mut t1) = (1e-4_f32, t_max);
    for axis in 0..3 {
        let (o, d) = (origin[axis], dir[axis]);
        if d.abs() < 1e-9 {
            if o < lo[axis] || o > hi[axis] {
                return false;
            }
            continue;
        }
        let (a, b) = ((lo[axis] - o) / d, (hi[axis] - o) / d);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
        if t0 > t1 {
            return false;
        }
    }
    true
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    /// Well inside the cube's shadow on the plane.
    Shadowed,
    /// Well outside it.
    Lit,
}

/// The plane's pixels (away from its edges and not behind the cube), each with where its
/// surface point lies relative to the cube's shadow from `light`; pixels near the shadow's
/// edge are left out.
fn expected(scene: &Scene, light: &Light) -> Vec<(u32, u32, Expect)> {
    let mut pixels = Vec::new();
    for y in 0..HEIGHT {
        for x in 0..WIDTH {
            let (near, dir) = pixel_ray(scene, x, y, WIDTH, HEIGHT);
            if dir.y >= 0.0 {
                continue;
            }
            let t = -near.y / dir.y;
            let p = near + dir * t;
            // Hidden by (or next to) the cube, or near the plane's edge.
            if crosses_cube(near, dir, t, 1.3) || p.x.abs().max(p.z.abs()) > PLANE_HALF - 0.2 {
                continue;
            }
            let (to_light, t_max) = match light.kind {
                LightKind::Directional => (-light.unit_direction(), f32::INFINITY),
                _ => (light.position - p, 1.0),
            };
            if crosses_cube(p, to_light, t_max, 0.7) {
                pixels.push((x, y, Expect::Shadowed));
            } else if !crosses_cube(p, to_light, t_max, 1.5) {
                pixels.push((x, y, Expect::Lit));
            }
        }
    }
    pixels
}

/// The shadow term view of `scene` with `model` checked against `expected`: at least
/// `min_share` of the shadowed pixels black (< 0.05) and of the lit ones white (> 0.95).
fn check_shadow_view(
    renderer: &mut Renderer,
    scene: &Scene,
    model: ShadingModel,
    name: &str,
    min_share: f64,
) -> Result<(), String> {
    let light = Light::active(&scene.lights)
        .find(|l| l.casts_shadows)
        .unwrap_or(&scene.lights[0]);
    let pixels = expected(scene, light);
    let image = common::render(renderer, scene, model, WIDTH, HEIGHT);
    let shadowed = pixels.iter().filter(|p| p.2 == Expect::Shadowed).count();
    let lit = pixels.len() - shadowed;
    assert!(
        shadowed > 300 && lit > 5000,
        "{name}: the set-up leaves {shadowed} shadowed and {lit} lit pixels to check"
    );
    let mut wrong = [0usize; 2];
    for &(x, y, expect) in &pixels {
        let v = common::brightness(image.get_pixel(x, y));
        match expect {
            Expect::Shadowed if v >= 0.05 => wrong[0] += 1,
            Expect::Lit if v <= 0.95 => wrong[1] += 1,
            _ => {}
        }
    }
    let share = |wrong: usize, of: usize| 1.0 - wrong as f64 / of as f64;
    if share(wrong[0], shadowed) < min_share || share(wrong[1], lit) < min_share {
        let path = common::save(&image, &format!("shadows-{name}.png"));
        return Err(format!(
            "{name}: {} of {shadowed} shadowed pixels not black, {} of {lit} lit pixels not \
             white (image: {})",
            wrong[0],
            wrong[1],
            path.display()
        ));
    }
    Ok(())
}

#[test]
fn each_light_kind_casts_the_cubes_shadow_where_the_geometry_puts_it() {
    let mut renderer = common::renderer();
    let mut failures = Vec::new();
    for light in [directional(), spot(), point()] {
        let scene = scene(light.clone(), 1);
        let name = format!("{:?}", light.kind).to_lowercase();
        if let Err(e) = check_shadow_view(&mut renderer, &scene, ShadingModel::Phong, &name, 0.995)
        {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_kernel_and_cull_mode_keeps_the_shadow_in_place() {
    let mut renderer = common::renderer();
    let mut failures = Vec::new();
    for kernel in PcfKernel::ALL {
        for cull in ShadowCull::ALL {
            let mut scene = scene(spot(), 1);
            scene.settings.shadows.kernel = kernel;
            scene.settings.shadows.cull = cull;
            let name = format!("spot-{}-{cull:?}", kernel.name());
            if let Err(e) =
                check_shadow_view(&mut renderer, &scene, ShadingModel::BlinnPhong, &name, 0.99)
            {
                failures.push(e);
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Per-vertex models evaluate V at their vertices (Flat at the centroid): on a finely divided
/// plane the shadow is still where the geometry puts it, its edge blockier.
#[test]
fn per_vertex_models_shadow_at_their_vertices() {
    let mut renderer = common::renderer();
    let mut failures = Vec::new();
    for model in [ShadingModel::Gouraud, ShadingModel::Flat] {
        let scene = scene(directional(), 96);
        let name = format!("per-vertex-{}", model.name());
        if let Err(e) = check_shadow_view(&mut renderer, &scene, model, &name, 0.97) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Receives false on the plane, casts false on the cube, casts false on the light: each
/// leaves the plane white in the shadow view, and its full render equal to shadows off.
#[test]
fn each_switch_removes_the_shadow() {
    let mut renderer = common::renderer();
    let base = scene(directional(), 1);
    let pixels = expected(&base, &base.lights[0]);
    let full = |scene: &Scene| {
        let mut scene = scene.clone();
        scene.settings.term = TermView::Full;
        scene
    };
    let mut off = full(&base);
    off.settings.shadows.technique = ShadowTechnique::Off;
    let unshadowed = common::render(&mut renderer, &off, ShadingModel::Phong, WIDTH, HEIGHT);
    // The shadow is there with every switch on, in the full render too.
    let shadowed = common::render(
        &mut renderer,
        &full(&base),
        ShadingModel::Phong,
        WIDTH,
        HEIGHT,
    );
    let darker = pixels
        .iter()
        .filter(|p| p.2 == Expect::Shadowed)
        .filter(|&&(x, y, _)| {
            common::brightness(shadowed.get_pixel(x, y))
                < common::brightness(unshadowed.get_pixel(x, y)) - 0.1
        })
        .count();
    let in_shadow = pixels.iter().filter(|p| p.2 == Expect::Shadowed).count();
    assert!(
        darker as f64 >= 0.995 * in_shadow as f64,
        "only {darker} of {in_shadow} shadowed pixels are darker with shadows on"
    );

    let mut switches: Vec<(&str, Scene)> = Vec::new();
    let mut s = base.clone();
    s.objects[0].receives_shadows = false;
    switches.push(("plane-receives-false", s));
    let mut s = base.clone();
    s.objects[1].casts_shadows = false;
    switches.push(("cube-casts-false", s));
    let mut s = base.clone();
    s.lights[0].casts_shadows = false;
    switches.push(("light-casts-false", s));
    let mut failures = Vec::new();
    for (name, scene) in switches {
        let view = common::render(&mut renderer, &scene, ShadingModel::Phong, WIDTH, HEIGHT);
        let lit = common::render(
            &mut renderer,
            &full(&scene),
            ShadingModel::Phong,
            WIDTH,
            HEIGHT,
        );
        let not_white = pixels
            .iter()
            .filter(|&&(x, y, _)| common::brightness(view.get_pixel(x, y)) <= 0.95)
            .count();
        let changed = pixels
            .iter()
            .filter(|&&(x, y, _)| {
                let (a, b) = (lit.get_pixel(x, y), unshadowed.get_pixel(x, y));
                (0..3).any(|c| (i32::from(a[c]) - i32::from(b[c])).abs() > 1)
            })
            .count();
        if not_white > 0 || changed > 0 {
            common::save(&view, &format!("shadows-{name}-view.png"));
            common::save(&lit, &format!("shadows-{name}-full.png"));
            failures.push(format!(
                "{name}: {not_white} plane pixels not white in the shadow view, {changed} \
                 differ from shadows off in the full render"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn steady_frames_and_bias_or_kernel_changes_create_nothing() {
    let mut renderer = common::renderer();
    let mut scene = scene(point(), 1);
    common::render(&mut renderer, &scene, ShadingModel::Phong, WIDTH, HEIGHT);
    let target = common::measuring::target(WIDTH, HEIGHT);
    renderer
        .render(&scene, ShadingModel::Phong, &target)
        .expect("render");
    let created = renderer.resources_created();
    for _ in 0..3 {
        renderer
            .render(&scene, ShadingModel::Phong, &target)
            .expect("render");
    }
    assert_eq!(renderer.resources_created(), created, "steady frames");
    for kernel in PcfKernel::ALL {
        scene.settings.shadows.kernel = kernel;
        scene.settings.shadows.constant_bias += 0.001;
        scene.settings.shadows.slope_bias += 0.01;
        renderer
            .render(&scene, ShadingModel::Phong, &target)
            .expect("render");
    }
    assert_eq!(
        renderer.resources_created(),
        created,
        "bias and kernel changes"
    );
    let map = renderer.shadow_map().expect("shadows are on");
    assert_eq!(map.lights.len(), 1);
    assert_eq!(map.lights[0].views.len(), 6, "a point light has six faces");
    assert_eq!(map.resolution, 1024);

    // A new resolution makes the maps again, once.
    scene.settings.shadows.resolution = 512;
    renderer
        .render(&scene, ShadingModel::Phong, &target)
        .expect("render");
    let resized = renderer.resources_created();
    assert_eq!(
        resized.textures,
        created.textures + 2,
        "one new map array and its early-out bounds"
    );
    renderer
        .render(&scene, ShadingModel::Phong, &target)
        .expect("render");
    assert_eq!(
        renderer.resources_created(),
        resized,
        "steady after the change"
    );
}

#[test]
fn a_resolution_beyond_the_device_limit_is_an_error_naming_both() {
    let mut renderer = common::renderer();
    // Past the memory budget too (a 32768² map is 4 GiB): a budget no map reaches, so that
    // the device's own limit is what refuses it here (tests/gpu_memory.rs has the budget's).
    renderer.set_memory_budget(shadelab::render::GpuMemoryBudget::chosen(u64::MAX));
    let max = renderer.device().limits().max_texture_dimension_2d;
    let mut scene = scene(directional(), 1);
    scene.settings.shadows.resolution = max * 2;
    let target = common::measuring::target(WIDTH, HEIGHT);
    let err = renderer
        .render(&scene, ShadingModel::Phong, &target)
        .expect_err("a map beyond the limit");
    assert!(
        matches!(err, RenderError::ShadowResolution { resolution, max: m } if resolution == max * 2 && m == max),
        "{err:?}"
    );
    let message = err.to_string();
    assert!(
        message.contains(&(max * 2).to_string()) && message.contains(&max.to_string()),
        "{message}"
    );
    assert!(renderer.shadow_map().is_none(), "no maps after the refusal");
    // A drawable resolution works again.
    scene.settings.shadows.resolution = 512;
    renderer
        .render(&scene, ShadingModel::Phong, &target)
        .expect("render");
    assert!(renderer.shadow_map().is_some());
}

#[test]
fn shadow_passes_are_timed_with_the_scene_pass() {
    let mut renderer = common::renderer();
    let target = common::measuring::target(WIDTH, HEIGHT);
    let mode = DrawMode::Lit(ShadingModel::Phong);
    let mut scene = scene(point(), 1);
    scene.lights.push(spot());
    let measured = common::measuring::measure(&mut renderer, &scene, mode, &target);
    let shadow = measured.span("shadow").expect("a shadow span");
    assert_eq!(shadow.passes, 7, "six faces and one spot map");
    // Recorded before the scene pass, which reads the maps; the tone pass ends the frame.
    let names: Vec<&str> = measured.spans.iter().map(|s| s.name).collect();
    assert_eq!(names, ["shadow", "scene", "tone"]);
    let timestamps = renderer.measurement_support().timestamps;
    match (Some(shadow.time.ms()), timestamps) {
        (Some(Some(ms)), true) => assert!(ms.is_finite() && ms >= 0.0, "{ms} ms"),
        (Some(None), false) => eprintln!("no timestamps on this adapter: time not checked"),
        other => panic!("shadow time {other:?} with timestamps {timestamps}"),
    }
    scene.settings.shadows.technique = ShadowTechnique::Off;
    let measured = common::measuring::measure(&mut renderer, &scene, mode, &target);
    assert_eq!(
        measured.span("shadow"),
        None,
        "no depth pass, no shadow span"
    );
}

/// The shadow view is the mean V over the casting lights: with two casting lights, the plane
/// in one light's shadow and not the other's is half grey; a third light that does not cast
/// changes nothing.
#[test]
fn the_shadow_view_is_the_mean_over_the_casting_lights() {
    let mut renderer = common::renderer();
    let other = Light {
        direction: Vec3::new(0.8, -1.0, -0.4),
        ..directional()
    };
    let mut scene = scene(directional(), 1);
    scene.lights.push(other.clone());
    scene.lights.push(Light {
        casts_shadows: false,
        ..spot()
    });
    let first = expected(&scene, &scene.lights[0]);
    let second = expected(&scene, &other);
    let image = common::render(&mut renderer, &scene, ShadingModel::Phong, WIDTH, HEIGHT);
    let mut checked = [0usize; 3];
    let mut wrong = Vec::new();
    for &(x, y, a) in &first {
        let Some(&(_, _, b)) = second.iter().find(|p| p.0 == x && p.1 == y) else {
            continue;
        };
        let expect = match (a, b) {
            (Expect::Shadowed, Expect::Shadowed) => 0.0,
            (Expect::Lit, Expect::Lit) => 1.0,
            _ => 0.5,
        };
        checked[(expect * 2.0) as usize] += 1;
        let v = common::brightness(image.get_pixel(x, y));
        if (v - expect).abs() > 2.0 / 255.0 {
            wrong.push((x, y, expect, v));
        }
    }
    assert!(
        checked[1] > 300 && checked[2] > 5000,
        "half-shadowed and lit pixels checked: {checked:?}"
    );
    if !wrong.is_empty() {
        let path = common::save(&image, "shadows-mean.png");
        panic!(
            "{} of {checked:?} pixels wrong, e.g. {:?} (image: {})",
            wrong.len(),
            &wrong[..wrong.len().min(5)],
            path.display()
        );
    }
}

/// assets/scenes/shadows.ron with its hard kernel: every V is 0 or 1, so the shadow view of
/// its three casting lights shows only 0, 1/3, 2/3 and 1, and all four appear. (The agreement
/// with the ray-traced reference is checked where the reference lives.)
#[test]
fn the_example_scene_shows_thirds_in_its_shadow_view() {
    let mut scene = crate::fixtures::shadows_ron();
    assert_eq!(scene.settings.shadows.kernel, PcfKernel::Hard);
    scene.settings.show_light_markers = false;
    scene.settings.term = TermView::Shadow;
    let mut renderer = common::renderer();
    let image = common::render(&mut renderer, &scene, ShadingModel::Phong, WIDTH, HEIGHT);
    let background = image.get_pixel(0, 0).0;
    let mut levels = [0usize; 4];
    let mut other = 0;
    for p in image.pixels().filter(|p| p.0 != background) {
        let v = common::brightness(p) * 3.0;
        let level = v.round();
        if (v - level).abs() <= 3.0 * 1.5 / 255.0 && p[0] == p[1] && p[1] == p[2] {
            levels[level as usize] += 1;
        } else {
            other += 1;
        }
    }
    assert_eq!(
        other, 0,
        "pixels that are not a third: {other}; thirds: {levels:?}"
    );
    assert!(
        levels.iter().all(|&n| n > 20),
        "each level appears: {levels:?}"
    );
}
