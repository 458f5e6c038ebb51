//! Live shader editing: a renderer built from a shader directory rebuilds a module when its
//! file changes; a file that fails to compile is reported with its file, line and column, and
//! the last good pipelines keep drawing; reloading never grows the pipeline count.

mod common;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::shader_watch::ShaderWatch;
use shadelab::app::{AppOptions, ShadelabApp};
use shadelab::render::{Renderer, ShaderSet, Specialisation};
use shadelab::scene::Scene;
use shadelab::shading::{Evaluation, ShadingModel};

const SIZE: u32 = 96;

/// A fresh copy of the repository's shaders/ (with its subdirectories) under
/// target/test-output/.
fn shader_copy(name: &str) -> PathBuf {
    fn copy_dir(from: &Path, to: &Path) {
        std::fs::create_dir_all(to).expect("create the shader dir");
        for entry in std::fs::read_dir(from).expect("shaders/") {
            let path = entry.expect("dir entry").path();
            let target = to.join(path.file_name().expect("a file name"));
            if path.is_dir() {
                copy_dir(&path, &target);
            } else if path.extension().is_some_and(|e| e == "wgsl") {
                std::fs::copy(&path, target).expect("copy a shader");
            }
        }
    }
    let dir = common::output_path(name);
    let _ = std::fs::remove_dir_all(&dir);
    copy_dir(&Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders"), &dir);
    dir
}

/// Phong's lobe, shared by Phong, Gouraud and Flat (their rows say so; a test in
/// src/shading/model.rs holds them to it).
const PHONG_LOBE: &str = "lobes/phong.wgsl";
const PHONG_LOBE_USERS: [&str; 3] = ["phong", "gouraud", "flat"];

fn render(renderer: &mut Renderer) -> image::RgbaImage {
    common::render(renderer, &Scene::default(), ShadingModel::Phong, SIZE, SIZE)
}

fn files(names: &[&str]) -> Vec<String> {
    names.iter().map(|n| (*n).to_owned()).collect()
}

#[test]
fn a_syntax_error_is_reported_at_its_line_and_the_last_good_pipeline_keeps_drawing() {
    let dir = shader_copy("shader_reload_syntax");
    let set = ShaderSet::Dir(dir.clone());
    let gpu = common::gpu();
    let (mut renderer, report) = Renderer::with_shaders(&gpu.device, &gpu.queue, &set);
    // The counts below are the generic modules'; the specialised pipelines a reload rebuilds
    // are tests/specialised_pipelines.rs's.
    renderer.set_specialisation(Specialisation::Generic);
    assert!(report.errors.is_empty(), "{report:?}");
    assert!(
        report.reloaded.is_empty(),
        "an unchanged copy rebuilds nothing: {report:?}"
    );
    // After a frame: the tone pass makes its pipeline for the scene's operator in the first.
    let first = render(&mut renderer);
    let pipelines = renderer.pipeline_count();
    let created = renderer.resources_created();

    // A syntax error on the first line of Phong's lobe's body: every model with that lobe
    // fails, at that line.
    let phong = dir.join(PHONG_LOBE);
    let good = std::fs::read_to_string(&phong).expect("read the lobe");
    let bad_line = "    let broken: f32 = ;";
    let mut lines: Vec<&str> = good.lines().collect();
    let body = 1 + lines
        .iter()
        .position(|l| l.starts_with("fn specular_lobe"))
        .expect("the lobe's function");
    lines.insert(body, bad_line);
    std::fs::write(&phong, lines.join("\n")).expect("write the broken file");
    let (line, column) = (body + 1, bad_line.find(';').expect("a semicolon") + 1);

    let report = renderer.reload_shader_files(&set, &files(&[PHONG_LOBE]));
    assert!(report.reloaded.is_empty(), "{report:?}");
    let failed: Vec<&str> = report.errors.iter().map(|(pass, _)| *pass).collect();
    assert_eq!(failed, PHONG_LOBE_USERS, "{report:?}");
    let at = format!("{PHONG_LOBE}:{line}:{column}: ");
    for (_, message) in &report.errors {
        assert!(message.contains(&at), "'{message}' does not say {at}");
        assert!(
            !message.contains("common.wgsl") && !message.contains("prelude"),
            "the error is in the lobe: {message}"
        );
    }
    eprintln!("the reported error: {}", report.errors[0].1);
    assert_eq!(
        renderer.resources_created(),
        created,
        "naga caught it: nothing reached wgpu"
    );
    assert_eq!(renderer.pipeline_count(), pipelines);
    let after_error = render(&mut renderer);
    assert!(
        after_error == first,
        "the last good Phong pipeline must keep drawing the same picture"
    );

    // Fixed, and the per-fragment entry point changed visibly: every lit pixel magenta.
    std::fs::write(&phong, &good).expect("write the fixed file");
    let per_fragment = dir.join("evaluation/per_fragment.wgsl");
    let entry = std::fs::read_to_string(&per_fragment).expect("read the entry points");
    // Every return of fs_main (with AO off and on).
    let magenta = entry.replace(
        "return encode_lit(",
        "return vec4<f32>(1.0, 0.0, 1.0, 1.0) + 0.0 * encode_lit(",
    );
    assert_ne!(
        magenta, entry,
        "per_fragment.wgsl's fs_main changed: update this test"
    );
    std::fs::write(&per_fragment, magenta).expect("write the entry points");
    let changed = files(&[PHONG_LOBE, "evaluation/per_fragment.wgsl"]);
    let report = renderer.reload_shader_files(&set, &changed);
    assert!(report.errors.is_empty(), "{report:?}");
    // The lobe's users and the other per-fragment models, each once, in the table's order.
    let rebuilt: Vec<&str> = ShadingModel::ALL
        .into_iter()
        .filter(|m| {
            PHONG_LOBE_USERS.contains(&m.name()) || m.evaluation() == Evaluation::PerFragment
        })
        .map(ShadingModel::name)
        .collect();
    assert_eq!(report.reloaded, rebuilt);
    assert_eq!(
        report.summary(),
        Some(format!(
            "reloaded lobes/phong.wgsl, evaluation/per_fragment.wgsl ({})",
            rebuilt.join(", ")
        ))
    );
    let fixed = render(&mut renderer);
    let magenta_pixels = fixed.pixels().filter(|p| p.0 == [255, 0, 255, 255]).count();
    assert!(
        magenta_pixels > 100,
        "the reloaded shader draws the cube magenta ({magenta_pixels} pixels)"
    );
    assert_eq!(renderer.pipeline_count(), pipelines);
    let grown = renderer.resources_created();
    let modules = rebuilt.len() as u64;
    assert_eq!(grown.shader_modules, created.shader_modules + modules);
    assert_eq!(
        grown.pipelines,
        created.pipelines + 2 * modules,
        "one per MSAA setting"
    );
    assert_eq!(
        grown.total(),
        created.total() + 3 * modules,
        "nothing else is created"
    );
}

#[test]
fn reloading_replaces_pipelines_and_common_reloads_every_module() {
    let dir = shader_copy("shader_reload_bounded");
    let set = ShaderSet::Dir(dir.clone());
    let gpu = common::gpu();
    let (mut renderer, _) = Renderer::with_shaders(&gpu.device, &gpu.queue, &set);
    renderer.set_specialisation(Specialisation::Generic);
    let pipelines = renderer.pipeline_count();
    let before = renderer.resources_created();
    const RELOADS: u64 = 10;
    for _ in 0..RELOADS {
        let report = renderer.reload_shader_files(
            &set,
            &files(&["lobes/toon_spot.wgsl", "lobes/toon_spot.wgsl"]),
        );
        assert_eq!(report.reloaded, vec!["toon"], "{report:?}");
        assert_eq!(renderer.pipeline_count(), pipelines);
    }
    let after = renderer.resources_created();
    assert_eq!(after.total() - before.total(), RELOADS * 3);

    let report = renderer.reload_shader_files(&set, &files(&["common.wgsl"]));
    assert!(report.errors.is_empty(), "{report:?}");
    let modules = report.reloaded.len() as u64;
    // Every module made with common.wgsl that the renderer builds: each model, the unlit pass,
    // the wireframe, and the features' (shadow depth, SSAO's pre-pass, the radiosity views).
    let mut expected: Vec<&str> = ShadingModel::ALL.map(ShadingModel::name).to_vec();
    expected.extend([
        "unlit",
        "wireframe",
        "shadow-depth",
        "ao-prepass",
        "radiosity",
    ]);
    assert_eq!(report.reloaded, expected);
    // Built now: the scene passes and the wireframe, a shader module and a pipeline per MSAA
    // setting each. The features have drawn nothing yet: they only take the new source.
    let built = ShadingModel::ALL.len() as u64 + 2;
    assert_eq!(
        renderer.resources_created().total() - after.total(),
        built * 3
    );
    assert_eq!(renderer.pipeline_count(), pipelines);

    // A file none of the renderer's modules uses (the window's compositor's) reloads nothing.
    let report = renderer.reload_shader_files(&set, &files(&["composite.wgsl"]));
    assert_eq!(report, Default::default());

    // An error in common.wgsl is reported in common.wgsl, once per module, and nothing changes.
    let common_wgsl = dir.join("common.wgsl");
    let text = std::fs::read_to_string(&common_wgsl).expect("read common.wgsl");
    std::fs::write(&common_wgsl, format!("const OOPS: f32 = ;\n{text}")).expect("write");
    let report = renderer.reload_shader_files(&set, &files(&["common.wgsl"]));
    assert!(report.reloaded.is_empty());
    assert_eq!(report.errors.len() as u64, modules);
    for (_, message) in &report.errors {
        assert!(message.contains("common.wgsl:1:19: "), "{message}");
    }
    assert_eq!(renderer.pipeline_count(), pipelines);
    assert_eq!(
        ShaderSet::Dir(dir).files_differing_from_embedded(),
        vec!["common.wgsl"]
    );
}

#[test]
fn a_features_shader_is_live_too() {
    // SSAO's blur edited to call everything fully occluded: the ambient term goes black.
    let dir = shader_copy("shader_reload_feature");
    let set = ShaderSet::Dir(dir.clone());
    let gpu = common::gpu();
    let (mut renderer, _) = Renderer::with_shaders(&gpu.device, &gpu.queue, &set);
    let mut scene = Scene::default();
    scene.settings.ambient_occlusion.technique = shadelab::scene::AoTechnique::Ssao;
    scene.settings.term = shadelab::scene::TermView::Ambient;
    let draw =
        |renderer: &mut Renderer| common::render(renderer, &scene, ShadingModel::Phong, SIZE, SIZE);
    let before = draw(&mut renderer);

    let blur = dir.join("ambient_occlusion/blur.wgsl");
    let text = std::fs::read_to_string(&blur).expect("read the blur");
    // Both blurs' results: the square one (full resolution) and the separable one's (half, the
    // default), which keeps its depth for the lit pass's depth-aware read.
    let square = text.replace(
        "return vec4<f32>(select(own, sum / weight, weight > 0.0));",
        "return vec4<f32>(0.0);",
    );
    let edited = square.replace(
        "return vec4<f32>(select(own, sum / weight, weight > 0.0), centre.w, 0.0, 0.0);",
        "return vec4<f32>(0.0, centre.w, 0.0, 0.0);",
    );
    assert!(
        square != text && edited != square,
        "blur.wgsl's result lines changed: update this test"
    );
    std::fs::write(&blur, edited).expect("write the blur");
    let pipelines = renderer.resources_created().pipelines;
    let report = renderer.reload_shader_files(&set, &files(&["ambient_occlusion/blur.wgsl"]));
    assert!(report.errors.is_empty(), "{report:?}");
    assert_eq!(report.reloaded, vec!["ao-blur"]);
    assert_eq!(
        renderer.resources_created().pipelines,
        pipelines + 3,
        "the blur's three pipelines (square, across, down), built again"
    );
    let after = draw(&mut renderer);
    // The objects' pixels (the background is not occluded) are darker, none brighter.
    let sum = |p: &image::Rgba<u8>| p.0[..3].iter().map(|&c| u32::from(c)).sum::<u32>();
    let darker = before
        .pixels()
        .zip(after.pixels())
        .filter(|(b, a)| sum(a) < sum(b))
        .count();
    let brighter = before
        .pixels()
        .zip(after.pixels())
        .filter(|(b, a)| sum(a) > sum(b))
        .count();
    assert!(
        darker > 100 && brighter == 0,
        "the edited blur darkens the ambient term: {darker} pixels darker, {brighter} brighter"
    );
}

#[test]
fn a_renderer_built_from_a_changed_directory_uses_it() {
    let dir = shader_copy("shader_reload_start");
    // The lobe only Lambert uses.
    let none = dir.join("lobes/none.wgsl");
    let text = std::fs::read_to_string(&none).expect("read lobes/none.wgsl");
    std::fs::write(&none, format!("{text}\n// edited\n")).expect("write");
    let set = ShaderSet::Dir(dir);
    assert_eq!(set.files_differing_from_embedded(), vec!["lobes/none.wgsl"]);
    let gpu = common::gpu();
    let (renderer, report) = Renderer::with_shaders(&gpu.device, &gpu.queue, &set);
    assert_eq!(report.reloaded, vec!["lambert"]);
    assert_eq!(
        renderer.pipeline_count(),
        common::renderer().pipeline_count()
    );
}

#[test]
fn the_watcher_reports_a_changed_file_once_after_the_debounce() {
    let dir = shader_copy("shader_reload_watch");
    let mut watch = ShaderWatch::start(&dir, None).expect("watch the directory");
    assert!(watch.poll(Instant::now()).is_empty());
    // In a subdirectory: the watcher sees the whole tree and names files as the renderer does.
    let phong = dir.join(PHONG_LOBE);
    let text = std::fs::read_to_string(&phong).expect("read the lobe");
    // A burst of writes, as an editor's save can be.
    for i in 0..3 {
        std::fs::write(&phong, format!("{text}\n// save {i}\n")).expect("write");
    }
    let start = Instant::now();
    let changed = loop {
        let changed = watch.poll(Instant::now());
        if !changed.is_empty() {
            break changed;
        }
        assert!(
            start.elapsed() < Duration::from_secs(5),
            "no change reported within 5 s"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(changed, vec![PHONG_LOBE]);
    assert!(
        start.elapsed() >= shadelab::app::shader_watch::DEBOUNCE,
        "reported before the debounce"
    );
    std::thread::sleep(Duration::from_millis(300));
    assert!(watch.poll(Instant::now()).is_empty(), "reported only once");
}

/// Steps the app until its status line satisfies `done`, for at most 5 s.
fn step_until(harness: &mut Harness<'_, ShadelabApp>, what: &str, done: impl Fn(&str) -> bool) {
    let start = Instant::now();
    loop {
        harness.step();
        if harness.state().status().is_some_and(&done) {
            return;
        }
        assert!(
            start.elapsed() < Duration::from_secs(5),
            "{what}: status is {:?} after 5 s",
            harness.state().status()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn the_window_reloads_a_saved_shader_and_shows_its_error() {
    let dir = shader_copy("shader_reload_app");
    let shaders = ShaderSet::Dir(dir.clone());
    let mut harness = Harness::builder()
        .with_size([1400.0, 800.0])
        .with_step_dt(1.0 / 60.0)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = ShadelabApp::new(
                cc,
                AppOptions {
                    reset: true,
                    shaders,
                    ..AppOptions::default()
                },
            );
            app.state.show_plot = false;
            app
        });
    harness.run_steps(2);
    harness.get_by_label("shader source").click();
    harness.run_steps(2);
    // The pane shows the parts of Phong (the default model) and says it is live.
    assert!(
        harness
            .query_by_label_contains("Live: saving a change")
            .is_some()
    );
    // In the heading "Phong = lobes/phong.wgsl + …" and as a section each.
    for part in [
        PHONG_LOBE,
        "diffuse/lambert.wgsl",
        "evaluation/per_fragment.wgsl",
    ] {
        assert_eq!(
            harness.query_all_by_label_contains(part).count(),
            2,
            "{part}"
        );
    }

    let phong = dir.join(PHONG_LOBE);
    let good = std::fs::read_to_string(&phong).expect("read the lobe");
    let mut lines: Vec<&str> = good.lines().collect();
    lines.insert(4, "    let broken: f32 = ;");
    std::fs::write(&phong, lines.join("\n")).expect("write the broken file");
    step_until(&mut harness, "the error", |s| s.contains("phong.wgsl:5:"));
    // Left for a person to look at: the pane with the error above the source.
    if let Ok(image) = harness.render() {
        common::save(&image, "shader_source_pane.png");
    }
    // In the status bar and in the pane, beside the source.
    assert_eq!(
        harness.query_all_by_label_contains("phong.wgsl:5:").count(),
        2
    );

    std::fs::write(&phong, &good).expect("write the fixed file");
    step_until(&mut harness, "the reload", |s| {
        s == "reloaded lobes/phong.wgsl (phong, gouraud, flat)"
    });
    harness.run_steps(2);
    assert_eq!(
        harness.query_all_by_label_contains("phong.wgsl:5:").count(),
        0
    );
}
