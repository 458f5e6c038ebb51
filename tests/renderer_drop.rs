//! Dropping a renderer ends its pipeline-builder thread before the drop returns. A builder
//! left compiling inside the driver while the process exits crashed a test binary under
//! llvmpipe (SIGSEGV after every test had passed), so this is a binary with one test: no
//! other test's builder can be alive when it counts the threads.

mod common;

use shadelab::render::RenderTarget;
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;

/// Threads of this process whose name starts as the builder's does (Linux keeps 15 bytes).
fn builder_threads() -> usize {
    let tasks = std::fs::read_dir("/proc/self/task").expect("/proc/self/task lists threads");
    tasks
        .filter_map(|task| std::fs::read_to_string(task.ok()?.path().join("comm")).ok())
        .filter(|name| name.starts_with("shadelab-pipel"))
        .count()
}

#[test]
fn dropping_a_renderer_with_builds_queued_waits_for_its_builder_thread() {
    let gpu = common::gpu();
    assert_eq!(builder_threads(), 0, "no renderer yet");
    let mut renderer = common::renderer();
    // A new thread names itself once it runs, so its name may come a moment after the spawn.
    let named = (0..1000).any(|_| {
        std::thread::sleep(std::time::Duration::from_millis(10));
        builder_threads() == 1
    });
    assert!(named, "one builder per renderer, named within 10 s");
    let target = RenderTarget::new(&gpu.device, 64, 64, Default::default()).expect("target");
    let scene = Scene::default();
    // Each model asks for its specialised pipelines; none is waited for.
    for model in ShadingModel::ALL {
        renderer.render(&scene, model, &target).expect("render");
    }
    assert!(
        renderer.specialised_stats().building > 0,
        "the frames asked for specialised pipelines"
    );
    drop(renderer);
    assert_eq!(
        builder_threads(),
        0,
        "the builder thread outlived its renderer"
    );
}
