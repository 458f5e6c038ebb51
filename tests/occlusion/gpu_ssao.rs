//! Screen-space ambient occlusion on the GPU (llvmpipe in CI), checked against what is known
//! without the code under test: an open plane is unoccluded (A = 1), a cube standing on a
//! floor darkens the floor at its foot and nowhere beyond about `radius` of it (the foot is
//! found by projecting the cube's base with the camera's own matrices here), AO off changes no
//! pixel, the drawn darkening is `1 − intensity·(1 − A)` on the ambient term for every
//! evaluation, steady frames and parameter changes create no GPU object, and MSAA targets get
//! the same A.

use crate::common;

use glam::{Vec3, Vec4Swizzles};
use shadelab::render::{Msaa, RenderTarget, Renderer, Specialisation};
use shadelab::scene::{
    AoResolution, AoSettings, AoTarget, AoTechnique, Camera, Light, Material, MeshKind, Object,
    Scene, TermView, Transform,
};
use shadelab::shading::ShadingModel;

const WIDTH: u32 = 192;
const HEIGHT: u32 = 144;
const RADIUS: f32 = 0.5;
/// A = 0.98 as the 8-bit ao view writes it.
const OPEN: u8 = 250;
/// Floor this far in front of the cube is well beyond the radius: open.
const FAR: f32 = 1.1;

fn ssao() -> AoSettings {
    AoSettings {
        technique: AoTechnique::Ssao,
        radius: RADIUS,
        ..AoSettings::default()
    }
}

fn light() -> Light {
    Light {
        position: Vec3::new(1.5, 4.0, 3.0),
        ambient: Vec3::splat(0.6),
        // Dim, so that the full view stays below 1 (unclamped) on most of the floor.
        diffuse: Vec3::splat(0.3),
        specular: Vec3::splat(0.1),
        ..Light::default()
    }
}

/// A 10×10 floor at y = 0, optionally a unit cube standing on it at the origin, seen from the
/// front and above: the cube's front face and its foot on the floor are in view.
fn floor_scene(with_cube: bool, term: TermView, ao: AoSettings) -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.0, 2.2, 3.6),
        ..Camera::default()
    };
    camera.look_at(Vec3::new(0.0, 0.3, 0.0));
    let material = Material {
        ambient: Vec3::splat(0.9),
        ..Material::default()
    };
    let mut objects = vec![Object {
        name: "floor".into(),
        mesh: MeshKind::Plane { subdivisions: 8 },
        transform: Transform {
            scale: Vec3::new(5.0, 1.0, 5.0),
            ..Transform::default()
        },
        material: material.clone(),
        ..Object::default()
    }];
    if with_cube {
        objects.push(Object {
            name: "cube".into(),
            mesh: MeshKind::Cube { subdivisions: 2 },
            transform: Transform {
                translation: Vec3::new(0.0, 0.5, 0.0),
                ..Transform::default()
            },
            material,
            ..Object::default()
        });
    }
    let mut scene = Scene {
        camera,
        objects,
        lights: vec![light()],
        ..Scene::default()
    };
    scene.settings.show_light_markers = false;
    scene.settings.term = term;
    scene.settings.ambient_occlusion = ao;
    scene
}

fn draw(
    renderer: &mut Renderer,
    scene: &Scene,
    model: ShadingModel,
    msaa: Msaa,
) -> image::RgbaImage {
    common::render_with_msaa(renderer, scene, model, WIDTH, HEIGHT, msaa)
}

/// The pixel that world point `p` projects to, with the camera's own matrices.
fn pixel_of(scene: &Scene, p: Vec3) -> (u32, u32) {
    let clip = scene.camera.view_projection(WIDTH as f32 / HEIGHT as f32) * p.extend(1.0);
    let ndc = clip.xy() / clip.w;
    let x = (ndc.x * 0.5 + 0.5) * WIDTH as f32;
    let y = (0.5 - ndc.y * 0.5) * HEIGHT as f32;
    assert!(
        (0.0..WIDTH as f32).contains(&x) && (0.0..HEIGHT as f32).contains(&y),
        "{p} is off screen"
    );
    (x as u32, y as u32)
}

/// Mean grey (0..1) of the pixels the floor points `points` project to.
fn mean_at(image: &image::RgbaImage, scene: &Scene, points: &[Vec3]) -> f32 {
    let sum: f32 = points
        .iter()
        .map(|&p| {
            let (x, y) = pixel_of(scene, p);
            f32::from(image.get_pixel(x, y)[0]) / 255.0
        })
        .sum();
    sum / points.len() as f32
}

/// Whether `p` is the scene's background colour (where no object is drawn).
fn is_background(p: &image::Rgba<u8>, scene: &Scene) -> bool {
    let background = (scene.settings.background * 255.0).round();
    Vec3::new(p[0].into(), p[1].into(), p[2].into()) == background
}

/// Floor points along the cube's front base edge, `distance` in front of it.
fn in_front(distance: f32) -> Vec<Vec3> {
    (0..7)
        .map(|i| Vec3::new(-0.3 + 0.1 * i as f32, 0.0, 0.5 + distance))
        .collect()
}

#[test]
fn an_open_plane_is_unoccluded() {
    let mut renderer = common::renderer();
    // Facing the camera and filling the view, then the floor seen at a slant (where a
    // depth-only test would make a flat floor occlude itself).
    let mut facing = floor_scene(false, TermView::Ao, ssao());
    facing.objects[0].transform = Transform {
        rotation: Vec3::new(90.0, 0.0, 0.0),
        scale: Vec3::splat(4.0),
        ..Transform::default()
    };
    facing.camera = Camera::default();
    let slanted = floor_scene(false, TermView::Ao, ssao());
    for (name, scene) in [("facing", facing), ("slanted", slanted)] {
        let image = draw(&mut renderer, &scene, ShadingModel::Phong, Msaa::Off);
        let background = (scene.settings.background * 255.0).round();
        let mut covered = 0;
        let mut dark = Vec::new();
        for (x, y, p) in image.enumerate_pixels() {
            if Vec3::new(p[0].into(), p[1].into(), p[2].into()) == background {
                continue;
            }
            covered += 1;
            if p[0] < OPEN {
                dark.push((x, y, p[0]));
            }
        }
        assert!(
            covered > (WIDTH * HEIGHT / 3) as usize,
            "{name}: plane covers {covered}"
        );
        if !dark.is_empty() {
            common::save(&image, &format!("ssao_open_{name}.png"));
        }
        assert!(
            dark.is_empty(),
            "{name}: {} of {covered} plane pixels have A < 0.98, e.g. {:?}",
            dark.len(),
            &dark[..dark.len().min(8)]
        );
    }
}

#[test]
fn a_cube_darkens_the_floor_at_its_foot_only() {
    let mut renderer = common::renderer();
    let scene = floor_scene(true, TermView::Ao, ssao());
    let image = draw(&mut renderer, &scene, ShadingModel::Phong, Msaa::Off);
    common::save(&image, "ssao_cube_foot.png");
    let foot = mean_at(&image, &scene, &in_front(0.03));
    let far = mean_at(&image, &scene, &in_front(FAR));
    // At the foot of an infinite wall A = 0.5; a unit cube hides a little less.
    assert!(
        foot < 0.8,
        "A at the cube's foot {foot:.3}, expected well below 1"
    );
    assert!(
        far >= 0.98,
        "A {FAR} in front of the cube {far:.3}, expected open"
    );
    // Beyond about the radius (plus the blur's pixels) nothing is darkened: in front of the
    // cube and beside it.
    let beyond = RADIUS * 1.3;
    let mut outside = in_front(beyond);
    outside.extend((0..5).flat_map(|i| {
        let z = -0.4 + 0.2 * i as f32;
        [
            Vec3::new(0.5 + beyond, 0.0, z),
            Vec3::new(-0.5 - beyond, 0.0, z),
        ]
    }));
    for p in outside {
        let a = mean_at(&image, &scene, &[p]);
        assert!(a >= 0.98, "A at {p}, {beyond} from the cube: {a:.3}");
    }
}

#[test]
fn the_ambient_term_is_darkened_by_intensity_times_occlusion_in_every_evaluation() {
    let mut renderer = common::renderer();
    let ao_on = floor_scene(true, TermView::Ao, ssao());
    let a_view = draw(&mut renderer, &ao_on, ShadingModel::Phong, Msaa::Off);
    // (view, what AO darkens, intensity). Expected from the AO-off images and the ao view:
    // the darkened part × d, the rest as it was.
    let cases = [
        (TermView::Ambient, AoTarget::Ambient, 1.0),
        (TermView::Ambient, AoTarget::Ambient, 0.5),
        (TermView::Full, AoTarget::Ambient, 1.0),
        (TermView::Full, AoTarget::All, 0.7),
    ];
    for model in [
        ShadingModel::Phong,
        ShadingModel::Gouraud,
        ShadingModel::Flat,
    ] {
        let off = |term| floor_scene(true, term, AoSettings::default());
        let ambient = draw(&mut renderer, &off(TermView::Ambient), model, Msaa::Off);
        let full = draw(&mut renderer, &off(TermView::Full), model, Msaa::Off);
        for (term, applies_to, intensity) in cases {
            let settings = AoSettings {
                intensity,
                applies_to,
                ..ssao()
            };
            let darkened = draw(
                &mut renderer,
                &floor_scene(true, term, settings),
                model,
                Msaa::Off,
            );
            let mut worst = (0.0f32, 0, 0);
            let mut compared = 0;
            let mut occluded = 0;
            for (x, y, p) in darkened.enumerate_pixels() {
                let plain = if term == TermView::Full {
                    &full
                } else {
                    &ambient
                };
                // Background, and colours clamped at 1 (whose unclamped sum is unknown).
                if is_background(a_view.get_pixel(x, y), &ao_on)
                    || plain.get_pixel(x, y).0[..3].iter().any(|&c| c >= 254)
                {
                    continue;
                }
                let a = f32::from(a_view.get_pixel(x, y)[0]) / 255.0;
                compared += 1;
                occluded += usize::from(a < 0.8);
                let d = 1.0 - intensity * (1.0 - a);
                for c in 0..3 {
                    let all = f32::from(plain.get_pixel(x, y)[c]);
                    let darkenable = match applies_to {
                        AoTarget::All => all,
                        AoTarget::Ambient => f32::from(ambient.get_pixel(x, y)[c]),
                    };
                    let expected = all - (1.0 - d) * darkenable;
                    let error = (f32::from(p[c]) - expected).abs();
                    if error > worst.0 {
                        worst = (error, x, y);
                    }
                }
            }
            assert!(
                compared > 1000 && occluded > 50,
                "{model:?}: only {compared} pixels compared, {occluded} with A < 0.8"
            );
            assert!(
                worst.0 <= 2.5,
                "{model:?}, {term:?} view, AO on {applies_to:?} at intensity {intensity}: \
                 off by {:.1}/255 at {:?}",
                worst.0,
                (worst.1, worst.2)
            );
        }
    }
}

#[test]
fn ao_off_changes_no_pixel() {
    let mut fresh = common::renderer();
    let mut used = common::renderer();
    // A renderer that has drawn SSAO (so it holds AO textures) and then has it off draws what
    // one that never had it on draws; so does a scene whose other AO fields are changed, and
    // SSAO at intensity 0 (darkening exactly 1). The ao view is white where AO is off.
    let _ = draw(
        &mut used,
        &floor_scene(true, TermView::Full, ssao()),
        ShadingModel::Phong,
        Msaa::Off,
    );
    let strong_but_off = AoSettings {
        radius: 3.0,
        applies_to: AoTarget::All,
        samples: 64,
        blur: 0,
        ..AoSettings::default()
    };
    let zero_intensity = AoSettings {
        intensity: 0.0,
        applies_to: AoTarget::All,
        ..ssao()
    };
    for model in [
        ShadingModel::Phong,
        ShadingModel::Gouraud,
        ShadingModel::Flat,
        ShadingModel::CookTorrance,
    ] {
        let off = floor_scene(true, TermView::Full, AoSettings::default());
        let reference = draw(&mut fresh, &off, model, Msaa::Off);
        for (what, settings) in [
            ("off", AoSettings::default()),
            ("off, other fields changed", strong_but_off.clone()),
            ("ssao at intensity 0", zero_intensity.clone()),
        ] {
            let scene = floor_scene(true, TermView::Full, settings);
            let image = draw(&mut used, &scene, model, Msaa::Off);
            assert!(
                image == reference,
                "{model:?}, {what}: pixels differ from AO off"
            );
        }
        let ao_view = draw(
            &mut used,
            &floor_scene(true, TermView::Ao, AoSettings::default()),
            model,
            Msaa::Off,
        );
        let background = (off.settings.background * 255.0).round();
        for p in ao_view.pixels() {
            let rgb = Vec3::new(p[0].into(), p[1].into(), p[2].into());
            assert!(
                rgb == background || rgb == Vec3::splat(255.0),
                "{model:?}: ao view {p:?} with AO off"
            );
        }
    }
}

#[test]
fn steady_frames_and_parameter_changes_create_nothing() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Constants);
    let scene = floor_scene(true, TermView::Full, ssao());
    let _ = draw(&mut renderer, &scene, ShadingModel::Phong, Msaa::Off);
    let _ = draw(&mut renderer, &scene, ShadingModel::Gouraud, Msaa::Off);
    let target = RenderTarget::new(&gpu.device, WIDTH, HEIGHT, Msaa::Off).expect("target");
    let other_side = RenderTarget::new(&gpu.device, WIDTH, HEIGHT, Msaa::Off).expect("target");
    renderer
        .render(&scene, ShadingModel::Phong, &target)
        .expect("render");
    let before = renderer.resources_created();
    let mut changed = scene.clone();
    for frame in 0..12 {
        let ao = &mut changed.settings.ambient_occlusion;
        match frame % 4 {
            0 => ao.radius = 0.2 + 0.1 * frame as f32,
            1 => ao.intensity = 0.5,
            2 => ao.samples = 4 + 4 * frame,
            _ => ao.blur = frame % 9,
        }
        renderer
            .render(&changed, ShadingModel::Phong, &target)
            .expect("render");
        // A split view's second target of the same size shares the AO textures.
        renderer
            .render(&changed, ShadingModel::Gouraud, &other_side)
            .expect("render");
    }
    // Measured frames too: their AO timestamps go into the slots made at start-up.
    for _ in 0..3 {
        renderer
            .render_measured(&changed, ShadingModel::Phong, &target)
            .expect("render");
        renderer.wait_measurements().expect("wait").for_each(drop);
    }
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("poll");
    assert_eq!(
        renderer.resources_created(),
        before,
        "steady SSAO frames created GPU objects"
    );
    assert!(
        renderer.ao_texture_view().is_some(),
        "no AO texture to show after SSAO frames"
    );
}

#[test]
fn msaa_targets_get_the_same_occlusion() {
    let mut renderer = common::renderer();
    let scene = floor_scene(true, TermView::Ao, ssao());
    let single = draw(&mut renderer, &scene, ShadingModel::Phong, Msaa::Off);
    let multi = draw(&mut renderer, &scene, ShadingModel::Phong, Msaa::X4);
    common::save(&multi, "ssao_cube_foot_msaa.png");
    let foot = mean_at(&multi, &scene, &in_front(0.03));
    let far = mean_at(&multi, &scene, &in_front(FAR));
    assert!(
        foot < 0.8 && far >= 0.98,
        "MSAA: A at the foot {foot:.3}, far {far:.3}"
    );
    // Per pixel A is the same texture; only silhouette pixels (resolved) may differ.
    let differing = single
        .pixels()
        .zip(multi.pixels())
        .filter(|(a, b)| a[0].abs_diff(b[0]) > 2)
        .count();
    assert!(
        differing < (WIDTH * HEIGHT / 50) as usize,
        "{differing} pixels differ between MSAA off and 4×"
    );
}

#[test]
fn the_ao_passes_get_their_own_gpu_time() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let target = RenderTarget::new(&gpu.device, WIDTH, HEIGHT, Msaa::Off).expect("target");
    let full = AoSettings {
        resolution: AoResolution::Full,
        ..ssao()
    };
    let mut times = Vec::new();
    for ao in [AoSettings::default(), ssao(), full] {
        let scene = floor_scene(true, TermView::Full, ao);
        let id = renderer
            .render_measured(&scene, ShadingModel::Phong, &target)
            .expect("render")
            .expect("a free measurement slot");
        let results: Vec<_> = renderer.wait_measurements().expect("wait").collect();
        let result = results
            .into_iter()
            .find(|m| m.id == id)
            .expect("this frame's result");
        times.push(result.span("ssao").cloned());
    }
    assert_eq!(times[0], None, "AO off: no AO time");
    // One span, its passes' summed duration, at either resolution.
    for (ssao, passes, what) in [
        (
            &times[1],
            4,
            "half: the pre-pass, SSAO, two blurs (the lit pass upsamples)",
        ),
        (&times[2], 3, "full: the pre-pass, SSAO and the blur"),
    ] {
        let Some(ssao) = ssao else {
            panic!("SSAO ran but its measurement has no AO time ({what})");
        };
        assert_eq!(ssao.passes, passes, "{what}");
        match &ssao.time {
            shadelab::render::GpuTime::Measured(t) => {
                assert!(t.end >= t.begin, "AO timestamps run backwards: {t:?}")
            }
            shadelab::render::GpuTime::Unsupported { adapter } => {
                eprintln!("{adapter} has no timestamp queries: the AO time is reported unsupported")
            }
            other => panic!("the AO passes fit in a frame's timed passes: {other:?}"),
        }
    }
}
