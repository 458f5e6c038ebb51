//! The renderer's GPU measurement: timestamps, pipeline statistics and the read-back ring, on
//! scenes whose counts can be worked out by hand.
//!
//! The exact counts below are what Mesa's software rasteriser (llvmpipe, via lavapipe) reports,
//! and why; the Vulkan spec lets an implementation count vertex and fragment invocations
//! differently, so on other adapters the same tests check the bounds every implementation
//! obeys instead.
//!
//! - Vertex shader invocations. llvmpipe's draw module splits an indexed draw into segments of
//!   1023 indices (341 triangles; `SEGMENT_SIZE` 1024 trimmed to whole triangles) and shades
//!   the vertices of each segment through a 256-entry direct-mapped cache (slot = index % 256)
//!   that starts empty in every segment (`draw_pt_vsplit.c`). A mesh whose whole index list
//!   fits in one segment and whose indices are all below 256 is therefore shaded exactly once
//!   per distinct vertex it uses; a larger mesh is shaded again wherever a vertex reappears in
//!   a later segment or collides in the cache. [`llvmpipe_vertex_invocations`] replays that
//!   and matches the reported counts exactly. Non-indexed draws (Flat) shade every vertex.
//! - Fragment shader invocations. llvmpipe shades in 4×4 blocks and counts 16 invocations per
//!   block a triangle touches, covered or not, before the depth test. A full-target quad made of
//!   two triangles counts every block once, plus the blocks its diagonal cuts once more.
//! - Clipper invocations are the triangles drawn (culling comes after clipping); the clipper
//!   may emit more primitives than it receives where it splits a triangle at the frustum.

mod common;

use glam::Vec3;
use shadelab::render::{
    DrawMode, GpuTime, MEASUREMENT_RING, MeasurementId, Msaa, PassMeasurement, PipelineCounts,
    PipelineStats, RenderTarget, Renderer,
};
use shadelab::scene::{
    BlinnFactor, Camera, Light, MaterialLibrary, MeshKind, Object, OutputMode, RenderSettings,
    Scene, Transform,
};
use shadelab::shading::{Evaluation, ShadingModel};

fn all_modes() -> Vec<DrawMode> {
    std::iter::once(DrawMode::UnlitBaseline)
        .chain(ShadingModel::ALL.map(DrawMode::Lit))
        .collect()
}

fn is_llvmpipe() -> bool {
    common::gpu()
        .adapter
        .get_info()
        .name
        .to_lowercase()
        .contains("llvmpipe")
}

/// Objects in front of a camera on +Z looking at the origin; no light markers.
fn scene_of(objects: Vec<Object>) -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.0, 0.0, 2.5),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    Scene {
        objects,
        lights: vec![Light::default()],
        camera,
        settings: RenderSettings {
            show_light_markers: false,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

fn object(mesh: MeshKind, translation: Vec3, rotation: Vec3, scale: f32) -> Object {
    Object {
        name: mesh.describe(),
        mesh,
        transform: Transform {
            translation,
            rotation,
            scale: Vec3::splat(scale),
        },
        ..Object::default()
    }
}

/// The 2×2 plane turned to face the camera and scaled far past the edges of the view.
fn full_target_plane() -> Scene {
    scene_of(vec![object(
        MeshKind::Plane { subdivisions: 1 },
        Vec3::ZERO,
        Vec3::new(90.0, 0.0, 0.0),
        10.0,
    )])
}

fn target(width: u32, height: u32) -> RenderTarget {
    RenderTarget::new(&common::gpu().device, width, height, Msaa::Off).expect("render target")
}

/// Renders one measured frame and waits for its result.
fn measure(
    renderer: &mut Renderer,
    scene: &Scene,
    mode: DrawMode,
    target: &RenderTarget,
) -> PassMeasurement {
    let id = renderer
        .render_measured(scene, mode, target)
        .expect("render")
        .expect("a free measurement slot");
    let results: Vec<PassMeasurement> = renderer.wait_measurements().expect("wait").collect();
    assert_eq!(
        results.len(),
        1,
        "one result per measured pass: {results:?}"
    );
    let result = results.into_iter().next().expect("one result");
    assert_eq!(result.id, id);
    assert_eq!(result.mode, mode);
    result
}

/// The counts, or `None` (after saying so) where the adapter has no pipeline statistics.
fn counts(m: &PassMeasurement) -> Option<PipelineCounts> {
    match &m.stats {
        PipelineStats::Measured(c) => Some(*c),
        PipelineStats::Unsupported { adapter } => {
            assert!(!adapter.is_empty());
            assert!(
                !common::gpu()
                    .device
                    .features()
                    .contains(wgpu::Features::PIPELINE_STATISTICS_QUERY)
            );
            eprintln!("pipeline statistics not supported by {adapter}: counts not checked");
            None
        }
    }
}

/// Distinct vertices an index list uses.
fn distinct(indices: &[u32]) -> u64 {
    let mut v = indices.to_vec();
    v.sort_unstable();
    v.dedup();
    v.len() as u64
}

/// What llvmpipe's draw module shades for one indexed triangle-list draw (see the top).
fn llvmpipe_vertex_invocations(indices: &[u32]) -> u64 {
    const SEGMENT: usize = 1023;
    const CACHE: usize = 256;
    let mut shaded = 0;
    for segment in indices.chunks(SEGMENT) {
        let mut cache = [u32::MAX; CACHE];
        for &index in segment {
            let slot = &mut cache[index as usize % CACHE];
            if *slot != index {
                *slot = index;
                shaded += 1;
            }
        }
    }
    shaded
}

#[test]
fn every_measured_pass_reports_a_result_and_missing_features_say_unsupported() {
    let mut renderer = common::renderer();
    let support = renderer.measurement_support().clone();
    let features = common::gpu().device.features();
    assert_eq!(
        support.timestamps,
        features.contains(wgpu::Features::TIMESTAMP_QUERY)
    );
    assert_eq!(
        support.pipeline_statistics,
        features.contains(wgpu::Features::PIPELINE_STATISTICS_QUERY)
    );
    eprintln!("measurement support: {support:?}");
    let scene = full_target_plane();
    let target = target(32, 32);
    for mode in all_modes() {
        let m = measure(&mut renderer, &scene, mode, &target);
        assert_eq!(
            matches!(m.gpu_time, GpuTime::Measured(_)),
            support.timestamps
        );
        assert_eq!(
            matches!(m.stats, PipelineStats::Measured(_)),
            support.pipeline_statistics
        );
    }
}

#[test]
fn a_device_without_query_features_reports_unsupported_never_zeros() {
    let gpu = common::gpu();
    let (device, queue) = pollster::block_on(gpu.adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("no query features"),
        required_features: wgpu::Features::empty(),
        required_limits: gpu.adapter.limits(),
        ..Default::default()
    }))
    .expect("a device without optional features");
    let mut renderer = Renderer::new(&device, &queue);
    assert!(!renderer.measurement_support().any());
    // No query sets, and no slot buffers, are made for a device that cannot use them.
    assert_eq!(renderer.resources_created().query_sets, 0);
    let target = RenderTarget::new(&device, 16, 16, Msaa::Off).expect("target");
    let id = renderer
        .render_measured(&full_target_plane(), ShadingModel::Phong, &target)
        .expect("render")
        .expect("an id even when nothing can be measured");
    let results: Vec<PassMeasurement> = renderer.wait_measurements().expect("wait").collect();
    assert_eq!(results.len(), 1);
    assert_eq!(results[0].id, id);
    let adapter = gpu.adapter_description();
    assert_eq!(
        results[0].gpu_time,
        GpuTime::Unsupported {
            adapter: adapter.clone()
        }
    );
    assert_eq!(results[0].stats, PipelineStats::Unsupported { adapter });
    assert_eq!(results[0].gpu_time.ms(), None);
}

#[test]
fn timestamps_are_positive_and_ordered() {
    let mut renderer = common::renderer();
    if !renderer.measurement_support().timestamps {
        let m = measure(
            &mut renderer,
            &full_target_plane(),
            ShadingModel::Phong.into(),
            &target(32, 32),
        );
        assert!(matches!(m.gpu_time, GpuTime::Unsupported { .. }));
        eprintln!(
            "timestamps not supported by {}: not checked",
            common::gpu().adapter_description()
        );
        return;
    }
    let scene = scene_of(vec![object(
        MeshKind::Sphere {
            segments: 32,
            rings: 16,
        },
        Vec3::ZERO,
        Vec3::ZERO,
        1.5,
    )]);
    let target = target(128, 96);
    let mut previous_end = 0;
    for (frame, mode) in all_modes().into_iter().cycle().take(15).enumerate() {
        let m = measure(&mut renderer, &scene, mode, &target);
        let GpuTime::Measured(t) = m.gpu_time else {
            panic!("frame {frame}: timestamps are supported but not measured: {m:?}");
        };
        assert!(t.period_ns > 0.0, "{t:?}");
        assert!(t.begin > 0, "frame {frame}: {t:?}");
        assert!(
            t.end > t.begin,
            "frame {frame}: the pass ends after it begins: {t:?}"
        );
        assert!(
            t.begin >= previous_end,
            "frame {frame} begins before frame {} ended",
            frame - 1
        );
        assert!(t.ms() > 0.0);
        previous_end = t.end;
    }
}

#[test]
fn a_full_target_plane_runs_the_fragment_shader_for_every_pixel() {
    let mut renderer = common::renderer();
    let scene = full_target_plane();
    for (width, height) in [(64, 64), (128, 128), (100, 60), (256, 128)] {
        let target = target(width, height);
        let pixels = u64::from(width * height);
        let mut per_mode = Vec::new();
        for mode in all_modes() {
            let m = measure(&mut renderer, &scene, mode, &target);
            let Some(c) = counts(&m) else { return };
            assert!(
                c.fragment_invocations >= pixels,
                "{width}×{height} {mode:?}: {} fragment invocations for {pixels} pixels",
                c.fragment_invocations
            );
            assert_eq!(c.clipper_invocations, 2, "the plane is two triangles");
            per_mode.push(c.fragment_invocations);
        }
        // The rasteriser's work is the same whichever model shades it.
        assert!(
            per_mode.windows(2).all(|w| w[0] == w[1]),
            "{width}×{height}: {per_mode:?}"
        );
        if is_llvmpipe() {
            let blocks = u64::from(width.div_ceil(4) * height.div_ceil(4));
            assert_eq!(per_mode[0] % 16, 0, "whole 4×4 blocks");
            if width == height && width % 4 == 0 {
                // The quad's diagonal runs corner to corner through width/4 blocks, which both
                // triangles touch: 64×64 → 16 × (256 + 16) = 4352.
                assert_eq!(per_mode[0], 16 * (blocks + u64::from(width / 4)));
            }
        }
    }
}

#[test]
fn gouraud_runs_the_vertex_shader_once_per_vertex_of_each_instance() {
    let mut renderer = common::renderer();
    let target = target(128, 128);
    let meshes = [
        MeshKind::Cube { subdivisions: 1 },
        MeshKind::Plane { subdivisions: 8 },
        MeshKind::Sphere {
            segments: 8,
            rings: 8,
        },
        MeshKind::Sphere {
            segments: 64,
            rings: 64,
        },
        MeshKind::Sphere {
            segments: 256,
            rings: 256,
        },
    ];
    for mesh in meshes {
        let geometry = mesh.generate();
        let used = distinct(&geometry.indices);
        let triangles = geometry.triangle_count() as u64;
        for instances in [1u64, 2] {
            let objects = (0..instances)
                .map(|i| {
                    // Side by side and wholly in view, so the clipper drops nothing.
                    let x = if instances == 1 {
                        0.0
                    } else {
                        0.8 * i as f32 - 0.4
                    };
                    object(
                        mesh.clone(),
                        Vec3::new(x, 0.0, 0.0),
                        Vec3::new(30.0, 40.0, 0.0),
                        0.35,
                    )
                })
                .collect();
            let scene = scene_of(objects);
            let m = measure(&mut renderer, &scene, ShadingModel::Gouraud.into(), &target);
            let Some(c) = counts(&m) else { return };
            let what = format!("{} ×{instances}", mesh.describe());
            assert_eq!(c.clipper_invocations, triangles * instances, "{what}");
            assert_eq!(
                c.clipper_primitives_out,
                triangles * instances,
                "{what}: nothing clipped"
            );
            if is_llvmpipe() {
                let expected = llvmpipe_vertex_invocations(&geometry.indices) * instances;
                assert_eq!(c.vertex_invocations, expected, "{what}");
            } else {
                assert!(c.vertex_invocations >= used * instances, "{what}: {c:?}");
                assert!(
                    c.vertex_invocations <= 3 * triangles * instances,
                    "{what}: {c:?}"
                );
            }
            let fits_one_segment = geometry.indices.len() <= 1023 && geometry.vertices.len() <= 256;
            if fits_one_segment && is_llvmpipe() {
                // Exactly the mesh's vertex count per instance. The UV sphere's generator keeps a
                // seam vertex at each pole that no triangle uses: 8×8 has 81 vertices, 79 used.
                assert_eq!(c.vertex_invocations, used * instances, "{what}");
            }

            // Every other mode draws the same triangles; the baseline and the per-fragment and
            // per-vertex models share Gouraud's indexed vertices, Flat has three of its own per
            // triangle.
            for mode in all_modes() {
                let other = measure(&mut renderer, &scene, mode, &target);
                let Some(o) = counts(&other) else { return };
                assert_eq!(
                    o.clipper_invocations, c.clipper_invocations,
                    "{what} {mode:?}"
                );
                assert_eq!(
                    o.fragment_invocations, c.fragment_invocations,
                    "{what} {mode:?}"
                );
                let per_face =
                    matches!(mode, DrawMode::Lit(m) if m.evaluation() == Evaluation::PerFace);
                if per_face {
                    if is_llvmpipe() {
                        assert_eq!(o.vertex_invocations, 3 * triangles * instances, "{what}");
                    }
                } else {
                    assert_eq!(
                        o.vertex_invocations, c.vertex_invocations,
                        "{what} {mode:?}"
                    );
                }
            }
        }
        if matches!(mesh, MeshKind::Cube { subdivisions: 1 }) {
            assert_eq!(used, 24, "the thesis cube");
        }
    }
}

#[test]
fn the_llvmpipe_vertex_cache_model_matches_hand_counts() {
    // One segment, indices below 256: each distinct vertex once.
    assert_eq!(llvmpipe_vertex_invocations(&[0, 1, 2, 2, 1, 3]), 4);
    // Index 256 lands in slot 0 and evicts index 0, which is then shaded again.
    assert_eq!(llvmpipe_vertex_invocations(&[0, 256, 1, 0, 1, 2]), 5);
    // A vertex in two segments is shaded in each.
    let mut indices: Vec<u32> = (0..1023).map(|i| i % 3).collect();
    indices.extend([0, 1, 2]);
    assert_eq!(llvmpipe_vertex_invocations(&indices), 6);
}

#[test]
fn results_arrive_late_through_a_bounded_ring_without_waiting() {
    let mut renderer = common::renderer();
    if !renderer.measurement_support().any() {
        eprintln!(
            "no measurement features on {}: ring not used",
            common::gpu().adapter_description()
        );
        return;
    }
    let gpu = common::gpu();
    let scene = full_target_plane();
    let target = target(64, 64);

    // Encoded but not yet submitted: every slot is taken, the next pass goes unmeasured.
    let mut encoders = Vec::new();
    let mut ids = Vec::new();
    for _ in 0..=MEASUREMENT_RING {
        renderer.prepare(&scene, target.aspect()).expect("prepare");
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        ids.push(renderer.encode_measured(&mut encoder, ShadingModel::Phong, &target));
        encoders.push(encoder.finish());
    }
    assert!(
        ids[..MEASUREMENT_RING].iter().all(Option::is_some),
        "{ids:?}"
    );
    assert_eq!(ids[MEASUREMENT_RING], None, "the ring is full");
    assert_eq!(renderer.measurements_skipped(), 1);
    // Nothing is read back before the caller says the encoders were submitted.
    assert_eq!(renderer.poll_measurements().count(), 0);
    gpu.queue.submit(encoders);
    renderer.mark_submitted();
    let got: Vec<MeasurementId> = renderer
        .wait_measurements()
        .expect("wait")
        .map(|m| m.id)
        .collect();
    let issued: Vec<MeasurementId> = ids.iter().flatten().copied().collect();
    assert_eq!(got, issued);

    // The frame path: submit, poll without blocking, never wait. Every measured pass's result
    // arrives exactly once, in order, and no more than the ring's size are ever outstanding.
    let before = renderer.resources_created();
    let mut issued = Vec::new();
    let mut received = Vec::new();
    let mut unmeasured = 0;
    for frame in 0..60 {
        let modes = all_modes();
        let mode = modes[frame % modes.len()];
        renderer.prepare(&scene, target.aspect()).expect("prepare");
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        match renderer.encode_measured(&mut encoder, mode, &target) {
            Some(id) => issued.push(id),
            None => unmeasured += 1,
        }
        renderer.submit(encoder);
        received.extend(renderer.poll_measurements().map(|m| m.id));
        assert!(issued.len() - received.len() <= MEASUREMENT_RING);
    }
    received.extend(renderer.wait_measurements().expect("wait").map(|m| m.id));
    assert_eq!(received, issued);
    assert_eq!(renderer.measurements_skipped(), 1 + unmeasured);
    assert_eq!(
        renderer.resources_created(),
        before,
        "the ring is made once, at start-up"
    );
    eprintln!("{} of 60 frames measured without waiting", issued.len());
}

#[test]
fn steady_state_frames_create_no_gpu_objects() {
    let gpu = common::gpu();
    let mut renderer = common::renderer();
    let library = MaterialLibrary::builtin();
    let materials = library.all().to_vec();
    let mut scene = Scene::default();
    scene.lights.push(Light {
        position: Vec3::new(-1.5, 0.5, 1.0),
        ..Light::default()
    });
    let targets = [
        RenderTarget::new(&gpu.device, 96, 64, Msaa::Off).expect("target"),
        RenderTarget::new(&gpu.device, 96, 64, Msaa::X4).expect("target"),
    ];
    let modes = all_modes();

    let frame = |renderer: &mut Renderer, scene: &Scene, i: usize| {
        let target = &targets[(i / 7) % 2];
        renderer.prepare(scene, target.aspect()).expect("prepare");
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        let mode = modes[i % modes.len()];
        if i.is_multiple_of(3) {
            renderer.encode_measured(&mut encoder, mode, target);
        } else {
            renderer.encode_mode(&mut encoder, mode, target);
        }
        renderer.submit(encoder);
        renderer.poll_measurements().for_each(drop);
    };

    frame(&mut renderer, &scene, 0);
    let after_first = renderer.resources_created();
    let mesh_buffers = renderer.mesh_buffers_created();
    assert!(mesh_buffers > 0 && mesh_buffers <= after_first.buffers);
    for i in 1..300 {
        // Parameter edits of every kind a person makes between frames.
        let t = i as f32;
        scene.objects[0].material = materials[i % materials.len()].clone();
        scene.objects[0].transform.rotation = Vec3::new(t, 2.0 * t, 0.0);
        scene.lights[0].position = Vec3::new(t.sin() * 2.0, 1.0, t.cos() * 2.0);
        scene.lights.resize(1 + i % 3, Light::default());
        if let Some(light) = scene.lights.get_mut(1) {
            light.diffuse = Vec3::splat((i % 10) as f32 / 10.0);
        }
        scene.settings.show_light_markers = i % 4 != 0;
        scene.camera.position.x = (t * 0.1).sin();
        scene.camera.fov_y = 40.0 + (i % 10) as f32;
        scene.settings.blinn_factor = BlinnFactor::ALL[i % 3];
        scene.settings.output = if i % 2 == 0 {
            OutputMode::Display
        } else {
            OutputMode::Linear
        };
        scene.settings.light_marker_size = 0.1 + (i % 5) as f32 * 0.02;
        frame(&mut renderer, &scene, i);
        assert_eq!(
            renderer.resources_created(),
            after_first,
            "frame {i} created GPU objects"
        );
    }
    renderer.wait_measurements().expect("wait").for_each(drop);
    assert_eq!(renderer.resources_created(), after_first);
    assert_eq!(renderer.mesh_buffers_created(), mesh_buffers);

    // A mesh the cache has not seen is a scene edit: its three buffers, counted in both places.
    scene.objects[0].mesh = MeshKind::Sphere {
        segments: 12,
        rings: 6,
    };
    frame(&mut renderer, &scene, 300);
    assert_eq!(renderer.mesh_buffers_created(), mesh_buffers + 3);
    assert_eq!(
        renderer.resources_created().buffers,
        after_first.buffers + 3
    );
    assert_eq!(
        renderer.resources_created().total(),
        after_first.total() + 3
    );
}

#[test]
fn model_switches_build_no_pipelines() {
    let mut renderer = common::renderer();
    // Each shading model, the unlit pass and the wireframe overlay, with and without MSAA: all
    // built in `new`.
    let expected = (ShadingModel::ALL.len() + 2) * 2;
    assert_eq!(renderer.pipeline_count(), expected);
    let created = renderer.resources_created();
    assert_eq!(created.pipelines, expected as u64);
    let scene = Scene::default();
    let target = target(48, 48);
    for i in 0..40 {
        let modes = all_modes();
        let mode = modes[i % modes.len()];
        renderer.prepare(&scene, target.aspect()).expect("prepare");
        let mut encoder = common::gpu()
            .device
            .create_command_encoder(&Default::default());
        renderer.encode_mode(&mut encoder, mode, &target);
        renderer.submit(encoder);
        assert_eq!(renderer.pipeline_count(), expected);
        assert_eq!(renderer.resources_created().pipelines, expected as u64);
    }
    renderer.wait_measurements().expect("wait").for_each(drop);
}

#[test]
fn the_unlit_baseline_draws_each_object_in_its_ambient_colour() {
    let mut renderer = common::renderer();
    let mut scene = full_target_plane();
    scene.objects[0].material.ambient = Vec3::new(1.0, 0.0, 0.0);
    scene.objects[0].material.diffuse = Vec3::ONE;
    let gpu = common::gpu();
    let target = target(16, 16);
    renderer.prepare(&scene, target.aspect()).expect("prepare");
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    renderer.encode_mode(&mut encoder, DrawMode::UnlitBaseline, &target);
    renderer.submit(encoder);
    let image = target
        .read_rgba(&gpu.device, &gpu.queue)
        .expect("read back");
    assert!(
        image.pixels().all(|p| p.0 == [255, 0, 0, 255]),
        "{:?}",
        image.get_pixel(8, 8)
    );
}
