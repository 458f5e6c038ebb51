//! Helpers of the GPU measurement tests: scenes whose counts can be worked out by hand, and one
//! measured frame waited for.

use glam::Vec3;
use shadelab::render::{
    DrawMode, Msaa, PassMeasurement, PipelineCounts, PipelineStats, RenderTarget, Renderer,
};
use shadelab::scene::{Camera, Light, MeshKind, Object, RenderSettings, Scene, Transform};

/// The baseline and every model, as the bench and the Measure window time them.
pub fn all_modes() -> Vec<DrawMode> {
    shadelab::measure::timed_modes()
}

/// The adapter and its driver, for failure messages: "llvmpipe / llvmpipe Mesa 25.0.7 …".
pub fn driver_description() -> String {
    let info = super::gpu().adapter.get_info();
    format!("{} / {} {}", info.name, info.driver, info.driver_info)
}

pub fn is_llvmpipe() -> bool {
    super::gpu()
        .adapter
        .get_info()
        .name
        .to_lowercase()
        .contains("llvmpipe")
}

/// Objects in front of a camera on +Z looking at the origin; no light markers.
pub fn scene_of(objects: Vec<Object>) -> Scene {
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

pub fn object(mesh: MeshKind, translation: Vec3, rotation: Vec3, scale: f32) -> Object {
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
pub fn full_target_plane() -> Scene {
    scene_of(vec![object(
        MeshKind::Plane { subdivisions: 1 },
        Vec3::ZERO,
        Vec3::new(90.0, 0.0, 0.0),
        10.0,
    )])
}

pub fn target(width: u32, height: u32) -> RenderTarget {
    RenderTarget::new(&super::gpu().device, width, height, Msaa::Off).expect("render target")
}

/// Renders one measured frame and waits for its result.
pub fn measure(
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
pub fn counts(m: &PassMeasurement) -> Option<PipelineCounts> {
    match &m.stats {
        PipelineStats::Measured(c) => Some(*c),
        PipelineStats::Unsupported { adapter } => {
            assert!(!adapter.is_empty());
            assert!(
                !super::gpu()
                    .device
                    .features()
                    .contains(wgpu::Features::PIPELINE_STATISTICS_QUERY)
            );
            eprintln!("pipeline statistics not supported by {adapter}: counts not checked");
            None
        }
    }
}
