//! The window's start-up warm-up (`Renderer::warm_up_effects`): after it, the first frame of a
//! scene with shadow maps and SSAO on (`shadows.ron`, opened as the Examples menu opens it)
//! builds no pipeline and no shader module; without it, that frame builds the depth pipeline.
//! Whether the driver also compiled their code is a matter of time, measured in
//! docs/performance.md ("Opening an example"), not here.

use crate::common;

use shadelab::render::{Msaa, RenderTarget, Renderer, Specialisation};
use shadelab::scene::{AoTechnique, Scene, ShadowTechnique};

fn shadows_example() -> Scene {
    crate::fixtures::shadows_ron()
}

/// (pipelines, shader modules) the first frame of `scene` builds, drawn with the generic
/// pipelines as a scene's first frames are (its specialised ones are built on another thread).
fn built_by_first_frame(renderer: &mut Renderer, scene: &Scene) -> (u64, u64) {
    let gpu = common::gpu();
    let target = RenderTarget::new(&gpu.device, 96, 64, Msaa::Off).expect("render target");
    let before = renderer.resources_created();
    renderer
        .render(scene, scene.settings.model, &target)
        .expect("render");
    let after = renderer.resources_created();
    (
        after.pipelines - before.pipelines,
        after.shader_modules - before.shader_modules,
    )
}

#[test]
fn after_the_warm_up_opening_a_scene_with_shadows_and_ssao_builds_no_pipeline() {
    let scene = shadows_example();
    assert_eq!(scene.settings.shadows.technique, ShadowTechnique::Map);
    assert_eq!(
        scene.settings.ambient_occlusion.technique,
        AoTechnique::Ssao
    );

    let mut cold = common::renderer();
    cold.set_specialisation(Specialisation::Generic);
    let (pipelines, modules) = built_by_first_frame(&mut cold, &scene);
    assert!(
        pipelines >= 1 && modules >= 1,
        "without the warm-up the first shadowed frame builds its depth pipeline \
         ({pipelines} pipelines, {modules} modules): the test would prove nothing"
    );

    let mut warm = common::renderer();
    warm.set_specialisation(Specialisation::Generic);
    warm.warm_up_effects().expect("warm-up");
    assert_eq!(
        warm.shadow_pipeline_count(),
        3,
        "one depth pipeline per cull mode"
    );
    assert_eq!(
        built_by_first_frame(&mut warm, &scene),
        (0, 0),
        "after the warm-up, opening shadows.ron built (pipelines, modules)"
    );
}

#[test]
fn the_warm_up_leaves_the_renderer_drawing_as_before() {
    let scene = shadows_example();
    let mut warm = common::renderer();
    warm.warm_up_effects().expect("warm-up");
    let mut cold = common::renderer();
    assert_eq!(warm.specialisation(), cold.specialisation());
    let a = common::render(&mut warm, &scene, scene.settings.model, 96, 64);
    let b = common::render(&mut cold, &scene, scene.settings.model, 96, 64);
    assert!(
        a.pixels().zip(b.pixels()).all(|(p, q)| p == q),
        "shadows.ron drawn after the warm-up differs from a fresh renderer's image"
    );
}
