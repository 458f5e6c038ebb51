//! SSAO against the ray-traced AO reference. On assets/scenes/shadows.ron with its own AO
//! settings (the defaults a user gets: half resolution), and again at full resolution, the
//! GPU's "ao" term view (A, unencoded) stays within a mean absolute difference of 8/255 of the
//! CPU reference's traced A over the covered pixels (one trace serves both).
//! And what SSAO cannot do, documented: it cannot see geometry off screen, so a wall just
//! outside the view darkens the floor beside it in the traced reference but not in SSAO.
//!
//! The reference shares no code with the GPU: it traces `REFERENCE_RAYS` cosine-weighted rays
//! of length `radius` from each pixel's surface point through a BVH of the scene's triangles.
//! Its own noise is small against the 8/255 ≈ 0.031 bound: a share estimated from N rays has
//! σ ≤ 0.5/√N = 0.016 per pixel for N = 1024 (less, as the rays are stratified), and the mean
//! of the absolute difference over tens of thousands of pixels adds at most about E|noise| ≤
//! 0.8σ ≈ 0.012 on the pixels where SSAO is exact, and far less where the two differ by more
//! than σ (noise then averages out); the mean over the pixels is itself precise to ~1e-4.

use crate::common;
use crate::fixtures::grey_level;

use glam::Vec3;
use shadelab::render::Renderer;
use shadelab::scene::{
    AoResolution, AoTechnique, Camera, Light, Material, MeshKind, Object, Scene, ShadowTechnique,
    TermView, Transform,
};
use shadelab::shading::ShadingModel;
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::trace::TraceOptions;

const WIDTH: u32 = 320;
const HEIGHT: u32 = 240;
/// Rays per pixel of the reference: σ ≤ 0.5/√1024 = 0.016.
const REFERENCE_RAYS: u32 = 1024;
/// The bound on the mean absolute difference.
const BOUND: f32 = 8.0 / 255.0;
/// What counts as a large difference in the report (not asserted).
const LARGE: f32 = 32.0 / 255.0;

pub(crate) fn shadows_scene() -> Scene {
    let mut scene = crate::fixtures::shadows_ron();
    assert_eq!(
        scene.settings.ambient_occlusion.technique,
        AoTechnique::Ssao,
        "shadows.ron draws SSAO"
    );
    // AO alone: shadows change nothing in the ao view, but are off so that only AO is compared.
    scene.settings.shadows.technique = ShadowTechnique::Off;
    scene.settings.term = TermView::Ao;
    // The reference draws no light markers.
    scene.settings.show_light_markers = false;
    scene
}

/// What the reference says about a covered pixel: the traced A, and the object hit.
#[derive(Clone, Copy)]
struct Traced {
    a: f32,
    object: usize,
}

/// Per pixel: `None` where the reference's camera ray misses. Rows are shared among the
/// machine's cores.
fn traced_ao(scene: &Scene, width: u32, height: u32, rays: u32) -> Vec<Option<Traced>> {
    let reference = ReferenceRenderer::new(scene, width, height);
    let tracer = reference.tracer(TraceOptions {
        shadows: false,
        ambient_occlusion: true,
        ao_samples: rays,
        ..TraceOptions::default()
    });
    let model = scene.settings.model;
    let next_row = std::sync::atomic::AtomicU32::new(0);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut rows: Vec<(u32, Vec<Option<Traced>>)> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let y = next_row.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        if y >= height {
                            break done;
                        }
                        let row = (0..width)
                            .map(|x| {
                                reference
                                    .pixel_with(model, x, y, Some(&tracer))
                                    .map(|p| Traced {
                                        a: p.colour.x,
                                        object: p.object,
                                    })
                            })
                            .collect();
                        done.push((y, row));
                    }
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().expect("tracing thread"))
            .collect()
    });
    rows.sort_by_key(|(y, _)| *y);
    rows.into_iter().flat_map(|(_, row)| row).collect()
}

fn to_u8(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The traced reference of [`shadows_scene`] at the test size, traced once for both
/// resolutions' tests (the AO resolution is no input of the trace).
fn shadows_traced() -> &'static [Option<Traced>] {
    static TRACED: std::sync::OnceLock<Vec<Option<Traced>>> = std::sync::OnceLock::new();
    TRACED.get_or_init(|| {
        let started = std::time::Instant::now();
        let traced = traced_ao(&shadows_scene(), WIDTH, HEIGHT, REFERENCE_RAYS);
        eprintln!(
            "traced {REFERENCE_RAYS} AO rays per pixel in {:.1} s",
            started.elapsed().as_secs_f32()
        );
        traced
    })
}

#[test]
fn ssao_stays_within_8_of_255_of_traced_ao_on_the_shadows_scene() {
    let scene = shadows_scene();
    assert_eq!(
        scene.settings.ambient_occlusion.resolution,
        AoResolution::Half,
        "shadows.ron names no resolution, so it draws at the default, half"
    );
    agrees_with_traced(&scene, "half");
}

#[test]
fn full_resolution_ssao_stays_within_8_of_255_of_traced_ao_on_the_shadows_scene() {
    let mut scene = shadows_scene();
    scene.settings.ambient_occlusion.resolution = AoResolution::Full;
    agrees_with_traced(&scene, "full");
}

/// Asserts `scene`'s SSAO (at the resolution `name`d) is within [`BOUND`] of the traced A.
fn agrees_with_traced(scene: &Scene, name: &str) {
    let mut renderer = common::renderer();
    let model = scene.settings.model;
    let gpu = common::render(&mut renderer, scene, model, WIDTH, HEIGHT);
    let traced = shadows_traced();

    let mut traced_image = image::RgbaImage::new(WIDTH, HEIGHT);
    // Grey where they agree; red where SSAO is more open than traced, blue where darker, at 4×
    // the difference.
    let mut difference = image::RgbaImage::new(WIDTH, HEIGHT);
    let (mut compared, mut large, mut sum, mut signed) = (0u32, 0u32, 0.0f64, 0.0f64);
    let mut per_object = vec![(0u32, 0.0f64, 0.0f64); scene.objects.len()];
    for y in 0..HEIGHT {
        for x in 0..WIDTH {
            let Some(Traced {
                a: reference,
                object,
            }) = traced[(y * WIDTH + x) as usize]
            else {
                continue;
            };
            let ssao = grey_level(&gpu, x, y);
            let d = ssao - reference;
            compared += 1;
            sum += f64::from(d.abs());
            signed += f64::from(d);
            large += u32::from(d.abs() > LARGE);
            let entry = &mut per_object[object];
            entry.0 += 1;
            entry.1 += f64::from(d.abs());
            entry.2 += f64::from(d);
            let r = to_u8(reference);
            traced_image.put_pixel(x, y, image::Rgba([r, r, r, 255]));
            let off = to_u8(4.0 * d.abs());
            let base = 40;
            difference.put_pixel(
                x,
                y,
                if d >= 0.0 {
                    image::Rgba([base.max(off), base, base, 255])
                } else {
                    image::Rgba([base, base, base.max(off), 255])
                },
            );
        }
    }
    assert!(
        compared > WIDTH * HEIGHT / 2,
        "the scene covers only {compared} of {} pixels",
        WIDTH * HEIGHT
    );
    let mean = (sum / f64::from(compared)) as f32;
    let bias = (signed / f64::from(compared)) as f32;
    let large_share = f64::from(large) / f64::from(compared);
    let objects: Vec<String> = per_object
        .iter()
        .zip(&scene.objects)
        .map(|((n, abs, signed), object)| {
            let n = f64::from((*n).max(1));
            format!(
                "{}: {:.2}/255 (SSAO − traced {:+.2}/255)",
                object.name,
                abs / n * 255.0,
                signed / n * 255.0
            )
        })
        .collect();
    let report = format!(
        "SSAO at {name} resolution against traced AO ({REFERENCE_RAYS} rays) over {compared} \
         covered pixels: mean \
         |difference| {:.2}/255 (at most 8/255), SSAO − traced {:+.2}/255 on average, {:.2} % \
         off by more than 32/255; per object: {}",
        mean * 255.0,
        bias * 255.0,
        large_share * 100.0,
        objects.join(", ")
    );
    eprintln!("{report}");
    if mean > BOUND {
        common::save(&gpu, &format!("ssao-agreement-{name}-gpu.png"));
        common::save(&traced_image, "ssao-agreement-traced.png");
        let path = common::save(
            &difference,
            &format!("ssao-agreement-{name}-difference.png"),
        );
        panic!(
            "{report}; images in {}",
            path.parent().expect("an output folder").display()
        );
    }
}

/// The floor point where the camera's ray through normalised device coordinates `ndc` meets
/// the plane y = 0.
fn on_floor(scene: &Scene, aspect: f32, ndc: glam::Vec2) -> Vec3 {
    let inverse = scene.camera.view_projection(aspect).inverse();
    let ray = shadelab::scene::Ray::through_ndc(inverse, ndc);
    let t = -ray.origin.y / ray.direction.y;
    assert!(t > 0.0, "the view's edge at {ndc} does not meet the floor");
    ray.at(t)
}

#[test]
fn ssao_cannot_see_a_wall_just_outside_the_view() {
    const W: u32 = 192;
    const H: u32 = 144;
    let aspect = W as f32 / H as f32;
    let mut camera = Camera {
        position: Vec3::new(0.0, 2.5, 3.0),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let material = Material {
        ambient: Vec3::splat(0.8),
        ..Material::default()
    };
    let floor = Object {
        name: "floor".into(),
        mesh: MeshKind::Plane { subdivisions: 8 },
        transform: Transform {
            scale: Vec3::new(10.0, 1.0, 10.0),
            ..Transform::default()
        },
        material: material.clone(),
        ..Object::default()
    };
    let mut scene = Scene {
        camera,
        objects: vec![floor],
        lights: vec![Light::default()],
        ..Scene::default()
    };
    scene.settings.show_light_markers = false;
    scene.settings.term = TermView::Ao;
    scene.settings.ambient_occlusion.technique = AoTechnique::Ssao;
    let radius = scene.settings.ambient_occlusion.radius;

    // The view's right edge on the floor, from its far to its near end, and the horizontal
    // direction out of the view across it.
    let far = on_floor(&scene, aspect, glam::Vec2::new(1.0, 1.0));
    let near = on_floor(&scene, aspect, glam::Vec2::new(1.0, -1.0));
    let along = (far - near).normalize();
    let out = along.cross(Vec3::Y).normalize();
    let out = if out.dot(far - scene.camera.position) > 0.0 {
        out
    } else {
        -out
    };
    // A wall 1.5 tall (three radii) standing just outside that edge, its face parallel to it.
    let gap = 0.01;
    let (thickness, height, length) = (0.4, 3.0 * radius, (far - near).length() + 2.0);
    let centre = 0.5 * (far + near) + out * (gap + 0.5 * thickness) + Vec3::Y * (0.5 * height);
    let wall = Object {
        name: "wall".into(),
        mesh: MeshKind::Cube { subdivisions: 2 },
        transform: Transform {
            translation: centre,
            // The cube's local +X becomes `out` (a rotation about Y by θ maps X to
            // (cos θ, 0, −sin θ)).
            rotation: Vec3::new(0.0, (-out.z).atan2(out.x).to_degrees(), 0.0),
            scale: Vec3::new(thickness, height, length),
        },
        material,
        ..Object::default()
    };
    // None of the wall is drawn: all its corners lie beyond the view's right plane
    // (x_clip > w_clip, a half-space, so the whole box does).
    let view_projection = scene.camera.view_projection(aspect);
    let model = wall.transform.matrix();
    for corner in 0..8 {
        let local = Vec3::new(
            if corner & 1 == 0 { -0.5 } else { 0.5 },
            if corner & 2 == 0 { -0.5 } else { 0.5 },
            if corner & 4 == 0 { -0.5 } else { 0.5 },
        );
        let clip = view_projection * model.transform_point3(local).extend(1.0);
        assert!(
            clip.x > clip.w,
            "the wall's corner {local} is not beyond the view's right edge: {clip}"
        );
    }
    scene.objects.push(wall);

    // Floor points a few pixels inside the edge, 0.08 from the wall's face (well within the
    // radius), along the middle of the edge.
    let reference = ReferenceRenderer::new(&scene, W, H);
    let from_wall = 0.08;
    let points: Vec<Vec3> = (0..9)
        .map(|i| near + (far - near) * (0.3 + 0.05 * i as f32) - out * (from_wall - gap))
        .collect();
    let mut renderer: Renderer = common::renderer();
    let gpu = common::render(&mut renderer, &scene, ShadingModel::Phong, W, H);
    let tracer = reference.tracer(TraceOptions {
        shadows: false,
        ambient_occlusion: true,
        ao_samples: 4096,
        ..TraceOptions::default()
    });
    let (mut traced_sum, mut ssao_sum) = (0.0, 0.0);
    for &p in &points {
        let pixel = reference.to_pixel(p).expect("in front of the camera");
        assert!(
            pixel.x >= 0.0 && pixel.x < W as f32 - 2.0 && pixel.y >= 0.0 && pixel.y < H as f32,
            "{p} is at pixel {pixel}, not at least 2 pixels inside the view"
        );
        traced_sum += tracer.ao_factor(p, Vec3::Y);
        ssao_sum += grey_level(&gpu, pixel.x as u32, pixel.y as u32);
    }
    let traced = traced_sum / points.len() as f32;
    let ssao = ssao_sum / points.len() as f32;
    eprintln!(
        "{from_wall} from a wall just off screen: traced A {traced:.3}, SSAO A {ssao:.3} \
         (radius {radius})"
    );
    // σ of the traced mean ≤ 0.5/√(9·4096) ≈ 0.003: 0.25 is far beyond noise.
    if traced > ssao - 0.25 {
        common::save(&gpu, "ssao-off-screen-wall-gpu.png");
    }
    assert!(
        traced < 0.75,
        "the traced reference sees the wall: A {traced:.3} at {from_wall} from it"
    );
    assert!(
        traced <= ssao - 0.25,
        "SSAO A {ssao:.3} should stay open where the traced A is {traced:.3}: it has no \
         pixels of the wall to test against"
    );
}
