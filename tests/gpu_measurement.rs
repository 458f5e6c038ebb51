//! The renderer's GPU measurement: timestamps, what a device without the query features
//! reports, the read-back ring, and a frame path that creates nothing. (The invocation counts
//! themselves, worked out by hand: `gpu_counts.rs`.)

mod common;

use common::measuring::{all_modes, full_target_plane, measure, object, scene_of, target};
use glam::Vec3;
use shadelab::render::{
    DrawMode, FramePlan, GpuTime, MEASUREMENT_RING, MeasurementId, Msaa, PassMeasurement,
    PipelineStats, RenderTarget, Renderer, SCENE_SPAN, Specialisation,
};
use shadelab::scene::{BlinnFactor, Light, MaterialLibrary, MeshKind, OutputMode, Scene};
use shadelab::shading::ShadingModel;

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
            matches!(m.scene_time(), Some(GpuTime::Measured(_))),
            support.timestamps
        );
        // One scene pass, counted whether or not it could be timed.
        assert_eq!(m.span(SCENE_SPAN).map(|s| s.passes), Some(1));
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
    // The spans are still named and counted, their times unsupported: never zeros.
    let scene = results[0].span(SCENE_SPAN).expect("the scene span");
    assert_eq!(
        scene.time,
        GpuTime::Unsupported {
            adapter: adapter.clone()
        }
    );
    assert_eq!(scene.passes, 1);
    assert_eq!(results[0].stats, PipelineStats::Unsupported { adapter });
    assert_eq!(scene.time.ms(), None);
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
        assert!(matches!(m.scene_time(), Some(GpuTime::Unsupported { .. })));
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
        let Some(&GpuTime::Measured(t)) = m.scene_time() else {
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
fn results_arrive_late_through_a_bounded_ring_without_waiting() {
    let mut renderer = common::renderer();
    // The ring's objects are the subject here, not the specialised pipelines a first frame of
    // each model builds (tests/specialised_pipelines.rs).
    renderer.set_specialisation(Specialisation::Generic);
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
        let plan = FramePlan::of(&target, &[DrawMode::Lit(ShadingModel::Phong)]);
        renderer.prepare(&scene, &plan).expect("prepare");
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
        renderer
            .prepare(&scene, &FramePlan::of(&target, &[mode]))
            .expect("prepare");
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
    // Every edit below is a new combination of draw constants, each of which builds a
    // specialised pipeline once (tests/specialised_pipelines.rs); the generic pipelines alone
    // must never create anything.
    renderer.set_specialisation(Specialisation::Generic);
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
        let mode = modes[i % modes.len()];
        renderer
            .prepare(scene, &FramePlan::of(target, &[mode]))
            .expect("prepare");
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        if i.is_multiple_of(3) {
            renderer.encode_measured(&mut encoder, mode, target);
        } else {
            renderer.encode_mode(&mut encoder, mode, target);
        }
        renderer.submit(encoder);
        renderer.poll_measurements().for_each(drop);
    };

    frame(&mut renderer, &scene, 0);
    // The scene target of each MSAA setting is made when a frame first needs it (frame 7 is
    // the first with MSAA), and so is the tone pass's pipeline for each output the loop
    // switches between: what follows is steady.
    frame(&mut renderer, &scene, 7);
    let mut linear = scene.clone();
    linear.settings.output = OutputMode::Linear;
    frame(&mut renderer, &linear, 0);
    frame(&mut renderer, &linear, 7);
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
    renderer.set_specialisation(Specialisation::Generic);
    // Each shading model, the unlit pass and the wireframe overlay, with and without MSAA: all
    // built in `new`. The tone pass makes its pipeline for the scene's operator and output in
    // the first frame (this scene's: clip, display, one sample a pixel), and none after.
    let in_new = (ShadingModel::ALL.len() + 2) * 2;
    assert_eq!(renderer.pipeline_count(), in_new);
    let created = renderer.resources_created();
    assert_eq!(created.pipelines, in_new as u64);
    let expected = in_new + 1;
    let scene = Scene::default();
    let target = target(48, 48);
    for i in 0..40 {
        let modes = all_modes();
        let mode = modes[i % modes.len()];
        renderer
            .prepare(&scene, &FramePlan::of(&target, &[mode]))
            .expect("prepare");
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
    let plan = FramePlan::of(&target, &[DrawMode::UnlitBaseline]);
    renderer.prepare(&scene, &plan).expect("prepare");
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
