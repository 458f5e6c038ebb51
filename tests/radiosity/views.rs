//! The renderer's radiosity views on solutions made by hand (no solver): known values come out
//! as the output encoding says they should, patches flat and vertices Gouraud-interpolated,
//! direct + indirect is the lit pass plus the indirect light, and a new solution on the same
//! mesh creates no GPU object.

use crate::common;

use std::sync::Arc;

use glam::Vec3;
use shadelab::radiosity::{PatchMesh, RadiosityFrame, Solution};
use shadelab::render::{DrawMode, FramePlan, Msaa, RenderTarget, Renderer};
use shadelab::scene::{Camera, MeshKind, Object, OutputMode, Scene, Transform};
use shadelab::shading::ShadingModel;

const SIZE: u32 = 64;
/// The plane's half-width: it spans x, y ∈ [−H, H] at z = 0, seen from (0, 0, 3).
const H: f32 = 0.8;

/// One 2×2 plane facing the camera (+Z), cut into `n`×`n` patches; no light markers.
fn plane_scene(n: u32, output: OutputMode, exposure: f32) -> Scene {
    let mut scene = Scene {
        objects: vec![Object {
            mesh: MeshKind::Plane { subdivisions: 1 },
            patch_subdivision: n,
            transform: Transform {
                // The plane faces +Y; 90° about X turns it to +Z, towards the camera.
                rotation: Vec3::new(90.0, 0.0, 0.0),
                scale: Vec3::splat(H),
                ..Transform::default()
            },
            ..Object::default()
        }],
        ..Scene::default()
    };
    // Dim enough that a lit pass plus the indirect light stays below white.
    let material = &mut scene.objects[0].material;
    material.ambient = Vec3::splat(0.05);
    material.diffuse = Vec3::splat(0.3);
    material.specular = Vec3::ZERO;
    scene.camera = Camera::default();
    scene.settings.show_light_markers = false;
    scene.settings.background = Vec3::new(0.0, 0.0, 1.0);
    scene.settings.output = output;
    scene.settings.radiosity.exposure = exposure;
    scene
}

/// A solution on `mesh` with B = `radiosity(patch)`, all of it direct but `indirect(patch)`.
fn solution(
    mesh: &PatchMesh,
    radiosity: impl Fn(usize) -> Vec3,
    indirect: impl Fn(usize) -> Vec3,
) -> Solution {
    let n = mesh.patches.len();
    let b: Vec<Vec3> = (0..n).map(&radiosity).collect();
    let i: Vec<Vec3> = (0..n).map(&indirect).collect();
    Solution {
        revision: mesh.revision,
        steps: 1,
        unshot_fraction: 0.5,
        direct: b.iter().zip(&i).map(|(b, i)| *b - *i).collect(),
        radiosity: b,
        indirect: i,
    }
}

fn frame(mesh: &Arc<PatchMesh>, solution: Solution) -> RadiosityFrame {
    RadiosityFrame {
        mesh: Arc::clone(mesh),
        solution: Arc::new(solution),
    }
}

fn draw(renderer: &mut Renderer, scene: &Scene, mode: DrawMode, msaa: Msaa) -> image::RgbaImage {
    let gpu = common::gpu();
    let target = RenderTarget::new(&gpu.device, SIZE, SIZE, msaa).expect("render target");
    renderer.render(scene, mode, &target).expect("render");
    target
        .read_rgba(&gpu.device, &gpu.queue)
        .expect("read back")
}

fn srgb(x: f32) -> f32 {
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}

fn linear(s: f32) -> f32 {
    if s <= 0.040_45 {
        s / 12.92
    } else {
        ((s + 0.055) / 1.055).powf(2.4)
    }
}

/// The 8-bit value a linear `x` is written as in `output` (clamped, sRGB in linear mode).
fn encoded(x: f32, output: OutputMode) -> f32 {
    let x = x.clamp(0.0, 1.0);
    255.0
        * if output == OutputMode::Linear {
            srgb(x)
        } else {
            x
        }
}

fn assert_pixel(image: &image::RgbaImage, (x, y): (u32, u32), expected: [f32; 3], what: &str) {
    let p = image.get_pixel(x, y);
    for c in 0..3 {
        assert!(
            (f32::from(p[c]) - expected[c]).abs() <= 2.0,
            "{what}: pixel ({x}, {y}) is {p:?}, expected {expected:?} (±2)"
        );
    }
}

/// The pixel column whose centre sees world x (the plane is parallel to the image at z = 0,
/// 3 units from the camera, 45° vertical field of view, square target).
fn column_of(world_x: f32) -> u32 {
    let ndc = world_x / (3.0 * 22.5f32.to_radians().tan());
    ((ndc + 1.0) * 0.5 * SIZE as f32).floor() as u32
}

fn world_x_of(column: u32) -> f32 {
    let ndc = (column as f32 + 0.5) / SIZE as f32 * 2.0 - 1.0;
    ndc * 3.0 * 22.5f32.to_radians().tan()
}

#[test]
fn known_values_come_out_after_exposure_and_the_output_encoding() {
    let mut renderer = common::renderer();
    let b = Vec3::new(0.5, 0.25, 0.1);
    for output in [OutputMode::Linear, OutputMode::Display] {
        for (exposure, msaa) in [(1.0, Msaa::Off), (1.6, Msaa::X4)] {
            let scene = plane_scene(3, output, exposure);
            let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
            renderer.set_radiosity(&frame(&mesh, solution(&mesh, |_| b, |_| Vec3::ZERO)));
            let expected = (b * exposure).to_array().map(|x| encoded(x, output));
            for mode in [DrawMode::RadiositySolution, DrawMode::RadiosityPatches] {
                let image = draw(&mut renderer, &scene, mode, msaa);
                let what = format!("{} {output:?} exposure {exposure}", mode.name());
                for at in [(SIZE / 2, SIZE / 2), (SIZE / 3, SIZE / 4), (40, 44)] {
                    assert_pixel(&image, at, expected, &what);
                }
                // Outside the plane: the background, untouched.
                assert_pixel(&image, (1, 1), [0.0, 0.0, 255.0], &what);
            }
        }
    }
}

#[test]
fn patches_are_flat_and_the_solution_is_a_gradient_between_them() {
    let mut renderer = common::renderer();
    // 2×2 patches: the left column 0.2, the right one 0.8 (grey, display output: no encoding).
    let scene = plane_scene(2, OutputMode::Display, 1.0);
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let value = |p: usize| {
        Vec3::splat(if mesh.patches[p].centre.x < 0.0 {
            0.2
        } else {
            0.8
        })
    };
    renderer.set_radiosity(&frame(&mesh, solution(&mesh, value, |_| Vec3::ZERO)));
    let y = SIZE / 2;
    let patches = draw(&mut renderer, &scene, DrawMode::RadiosityPatches, Msaa::Off);
    let smooth = draw(
        &mut renderer,
        &scene,
        DrawMode::RadiositySolution,
        Msaa::Off,
    );
    let (first, last) = (column_of(-H) + 1, column_of(H) - 1);
    for x in first..=last {
        let u = (world_x_of(x) + H) / (2.0 * H);
        // Flat: each patch its own value up to the middle (the column on it is skipped).
        if (u - 0.5).abs() > 0.03 {
            let flat = if u < 0.5 { 0.2 } else { 0.8 };
            assert_pixel(&patches, (x, y), [255.0 * flat; 3], "patches");
        }
        // Gouraud: the edges' vertices are 0.2 and 0.8, the middle ones their mean 0.5, so
        // across the plane B rises linearly from 0.2 to 0.8.
        let gradient = 0.2 + 0.6 * u;
        assert_pixel(&smooth, (x, y), [255.0 * gradient; 3], "radiosity");
    }
}

#[test]
fn direct_plus_indirect_is_the_lit_pass_plus_the_indirect_light() {
    let mut renderer = common::renderer();
    let model = ShadingModel::Lambert;
    let indirect = Vec3::new(0.12, 0.05, 0.3);
    let emission_free = |_| indirect;
    for output in [OutputMode::Display, OutputMode::Linear] {
        for msaa in [Msaa::Off, Msaa::X4] {
            let exposure = 1.5;
            let scene = plane_scene(4, output, exposure);
            let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
            renderer.clear_radiosity();
            let lit = draw(&mut renderer, &scene, DrawMode::Lit(model), msaa);
            // Lit, not saturated: so the sum below is a sum.
            let centre = lit.get_pixel(SIZE / 2, SIZE / 2);
            assert!(
                (0..3).all(|c| (10..200).contains(&centre[c])),
                "{output:?}: the lit plane is {centre:?}"
            );
            // No solution yet: just the lit pass.
            let alone = draw(
                &mut renderer,
                &scene,
                DrawMode::LitPlusIndirect(model),
                msaa,
            );
            assert!(lit == alone, "{output:?} {msaa:?}: without a solution");
            let b = |_| Vec3::splat(0.4) + indirect;
            renderer.set_radiosity(&frame(&mesh, solution(&mesh, b, emission_free)));
            let both = draw(
                &mut renderer,
                &scene,
                DrawMode::LitPlusIndirect(model),
                msaa,
            );
            let added = (indirect * exposure).to_array();
            let (first, last) = (column_of(-H) + 1, column_of(H) - 1);
            for y in (first..=last).step_by(5) {
                for x in (first..=last).step_by(5) {
                    let l = lit.get_pixel(x, y);
                    let expected: [f32; 3] = std::array::from_fn(|c| {
                        let l = f32::from(l[c]) / 255.0;
                        match output {
                            OutputMode::Linear => encoded(linear(l) + added[c], output),
                            _ => encoded(l + added[c], output),
                        }
                    });
                    let what = format!("{output:?} {msaa:?}: lit {l:?} + {added:?}");
                    assert_pixel(&both, (x, y), expected, &what);
                }
            }
            assert_pixel(&both, (1, 1), [0.0, 0.0, 255.0], "background");
        }
    }
}

#[test]
fn without_a_solution_the_radiosity_views_draw_the_objects_black() {
    let mut renderer = common::renderer();
    let scene = plane_scene(2, OutputMode::Linear, 1.0);
    for mode in [DrawMode::RadiositySolution, DrawMode::RadiosityPatches] {
        let image = draw(&mut renderer, &scene, mode, Msaa::Off);
        assert_pixel(&image, (SIZE / 2, SIZE / 2), [0.0; 3], mode.name());
        assert_pixel(&image, (1, 1), [0.0, 0.0, 255.0], mode.name());
    }
}

#[test]
fn a_new_solution_on_the_same_mesh_creates_nothing_and_a_new_mesh_does() {
    let mut renderer = common::renderer();
    let scene = plane_scene(2, OutputMode::Display, 1.0);
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let grey = |v: f32| solution(&mesh, move |_| Vec3::splat(v), |_| Vec3::ZERO);
    renderer.set_radiosity(&frame(&mesh, grey(0.25)));
    // The first radiosity draw builds the pipelines; after it, steady frames create nothing.
    draw(
        &mut renderer,
        &scene,
        DrawMode::RadiositySolution,
        Msaa::Off,
    );
    let before = renderer.resources_created();
    renderer.set_radiosity(&frame(&mesh, grey(0.75)));
    let image = draw(
        &mut renderer,
        &scene,
        DrawMode::RadiositySolution,
        Msaa::Off,
    );
    // The target is the test's, made outside the renderer: its counts are unchanged.
    assert_eq!(renderer.resources_created(), before, "same revision");
    assert_pixel(
        &image,
        (SIZE / 2, SIZE / 2),
        [0.75 * 255.0; 3],
        "rewritten values",
    );

    let remeshed = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    assert_ne!(remeshed.revision, mesh.revision);
    let half = solution(&remeshed, |_| Vec3::splat(0.5), |_| Vec3::ZERO);
    renderer.set_radiosity(&frame(&remeshed, half));
    let after = renderer.resources_created();
    assert!(
        after.buffers > before.buffers
            && after.total() - before.total() == after.buffers - before.buffers,
        "a new revision makes buffers and nothing else: {before:?} → {after:?}"
    );
    let image = draw(&mut renderer, &scene, DrawMode::RadiosityPatches, Msaa::Off);
    assert_pixel(&image, (SIZE / 2, SIZE / 2), [0.5 * 255.0; 3], "new mesh");
}

#[test]
fn the_indirect_pass_is_timed_as_a_span_of_its_own() {
    // The post-pass names its span ("indirect"); nothing in the measurement code knows it.
    let mut renderer = common::renderer();
    let scene = plane_scene(2, OutputMode::Linear, 1.0);
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let grey = solution(&mesh, |_| Vec3::splat(0.3), |_| Vec3::splat(0.1));
    renderer.set_radiosity(&frame(&mesh, grey));
    let target = RenderTarget::new(&common::gpu().device, SIZE, SIZE, Msaa::Off).expect("target");
    let spans_of = |renderer: &mut Renderer, mode: DrawMode| {
        renderer
            .render_measured(&scene, mode, &target)
            .expect("render");
        let measured: Vec<_> = renderer.wait_measurements().expect("wait").collect();
        let last = measured.last().expect("a measurement");
        last.spans
            .iter()
            .map(|s| (s.name, s.passes))
            .collect::<Vec<_>>()
    };
    let lit = spans_of(&mut renderer, DrawMode::Lit(ShadingModel::Lambert));
    // The tone pass ends every frame, after the indirect light it maps too.
    assert_eq!(
        lit,
        vec![("scene", 1), ("tone", 1)],
        "a lit view has no indirect pass"
    );
    let both = spans_of(
        &mut renderer,
        DrawMode::LitPlusIndirect(ShadingModel::Lambert),
    );
    assert_eq!(both, vec![("scene", 1), ("indirect", 1), ("tone", 1)]);
}

#[test]
fn recording_a_frames_views_creates_nothing() {
    // Everything a frame needs is made in its prepare: the shadow maps, SSAO's textures of the
    // frame's size, the radiosity views' pipelines. Recording its views — measured or not, with
    // a feature on in every stage, two targets of the plan's size — makes no GPU object.
    let mut renderer = common::renderer();
    renderer.set_specialisation(shadelab::render::Specialisation::Generic);
    let mut scene = plane_scene(2, OutputMode::Linear, 1.0);
    scene.settings.show_light_markers = true;
    scene.settings.shadows.technique = shadelab::scene::ShadowTechnique::Map;
    scene.settings.ambient_occlusion.technique = shadelab::scene::AoTechnique::Ssao;
    scene.settings.wireframe = true;
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    renderer.set_radiosity(&frame(
        &mesh,
        solution(&mesh, |_| Vec3::splat(0.3), |_| Vec3::splat(0.1)),
    ));
    let device = &common::gpu().device;
    let a = RenderTarget::new(device, SIZE, SIZE, Msaa::Off).expect("target");
    let b = RenderTarget::new(device, SIZE, SIZE, Msaa::Off).expect("target");
    let modes = [
        DrawMode::Lit(ShadingModel::Phong),
        DrawMode::LitPlusIndirect(ShadingModel::Gouraud),
        DrawMode::RadiositySolution,
        DrawMode::RadiosityPatches,
        DrawMode::UnlitBaseline,
    ];
    let mut steady = None;
    for frame_number in 0..2 {
        renderer
            .prepare(&scene, &FramePlan::of(&a, &modes))
            .expect("prepare");
        let prepared = renderer.resources_created();
        if let Some(before) = steady {
            assert_eq!(
                prepared, before,
                "a second prepare of the same frame created objects"
            );
        }
        let mut encoder = device.create_command_encoder(&Default::default());
        renderer.encode_measured(&mut encoder, modes[0], &a);
        for &mode in &modes[1..] {
            renderer.encode_mode(&mut encoder, mode, &b);
        }
        renderer.submit(encoder);
        assert_eq!(
            renderer.resources_created(),
            prepared,
            "frame {frame_number}: recording created GPU objects"
        );
        steady = Some(prepared);
    }
    assert!(renderer.shadow_map().is_some() && renderer.ao_texture_view().is_some());
}
