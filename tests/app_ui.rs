//! The explorer as a person uses it: egui_kittest drives the real app with a real wgpu
//! renderer, so the viewport's paint callback renders with the core renderer.

mod common;

use common::explorer::{open_split_view, show_section};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use glam::Vec3;
use shadelab::app::open_windows::WindowId;
use shadelab::app::{AppOptions, ShadelabApp};
use shadelab::scene::MaterialLibrary;
use shadelab::shading::ShadingModel;

const STEP: f32 = 1.0 / 60.0;

fn harness() -> Harness<'static, ShadelabApp> {
    harness_on(egui_kittest::wgpu::default_wgpu_setup())
}

/// The app with a fresh scene, on a wgpu device made by `setup`.
fn harness_on(setup: egui_wgpu::WgpuSetup) -> Harness<'static, ShadelabApp> {
    let options = AppOptions {
        reset: true,
        ..AppOptions::default()
    };
    let builder = Harness::builder().with_step_dt(STEP).wgpu_setup(setup);
    let mut harness = common::explorer::explorer_on(builder, options);
    harness.run_steps(2);
    harness
}

/// The viewport's pixels: right of the side panel, above the status bar.
fn viewport_pixels(harness: &mut Harness<'_, ShadelabApp>) -> image::RgbaImage {
    let image = harness.render().expect("render");
    let (w, h) = image.dimensions();
    image::imageops::crop_imm(&image, w * 2 / 5, h / 8, w / 2, h * 5 / 8).to_image()
}

fn changed_pixels(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count()
}

fn viewport_centre() -> egui::Pos2 {
    egui::pos2(800.0, 350.0)
}

#[test]
fn picking_gouraud_changes_the_model_and_the_picture() {
    let mut harness = harness();
    let before = viewport_pixels(&mut harness);
    // The thesis cube must actually be drawn.
    let lit = before.pixels().filter(|p| p.0[0] > 60).count();
    assert!(
        lit > 2000,
        "the viewport shows no lit cube ({lit} bright pixels)"
    );

    harness
        .get_by_role_and_label(Role::RadioButton, "Gouraud")
        .click();
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.settings.model,
        ShadingModel::Gouraud
    );
    let after = viewport_pixels(&mut harness);
    assert!(
        changed_pixels(&before, &after) > 500,
        "the picture did not change"
    );
}

#[test]
fn number_keys_switch_models() {
    let mut harness = harness();
    harness.hover_at(viewport_centre());
    harness.key_press(egui::Key::Num2);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.settings.model,
        ShadingModel::BlinnPhong
    );
    harness.key_press(egui::Key::Num4);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.settings.model,
        ShadingModel::Flat
    );
}

#[test]
fn choosing_a_material_from_the_dropdown_sets_its_values() {
    let mut harness = harness();
    show_section(&mut harness, "Material");
    harness
        .get_by_role_and_label(Role::ComboBox, "preset")
        .click();
    harness.run_steps(2);
    harness.get_by_label("emerald").click();
    harness.run_steps(2);
    let emerald = MaterialLibrary::builtin()
        .get("emerald")
        .cloned()
        .expect("emerald");
    assert_eq!(harness.state().state.scene.objects[0].material, emerald);
}

#[test]
fn shininess_slider_moves_the_highlight() {
    let mut harness = harness();
    show_section(&mut harness, "Material");
    let before = viewport_pixels(&mut harness);
    let slider = harness.get_by_role_and_label(Role::Slider, "shininess n");
    slider.set_value_accesskit(300.0);
    harness.run_steps(2);
    let shininess = harness.state().state.scene.objects[0].material.shininess;
    assert!((shininess - 300.0).abs() < 1.0, "shininess is {shininess}");
    let after = viewport_pixels(&mut harness);
    assert!(
        changed_pixels(&before, &after) > 200,
        "the highlight did not change"
    );
}

#[test]
fn holding_w_moves_the_camera_by_speed_times_time() {
    let mut harness = harness();
    let start = harness.state().state.scene.camera.clone();
    let speed = harness.state().state.fly_speed;
    harness.hover_at(viewport_centre());
    harness.run_steps(1);
    harness.key_down(egui::Key::W);
    let frames = 30;
    harness.run_steps(frames);
    harness.key_up(egui::Key::W);
    harness.run_steps(1);
    let end = &harness.state().state.scene.camera;
    let moved = end.position - start.position;
    let expected = speed * STEP * frames as f32;
    assert!(
        (moved.length() - expected).abs() < 1e-3,
        "moved {} not {expected}",
        moved.length()
    );
    assert!(
        moved.normalize().dot(start.forward()) > 0.9999,
        "not forward: {moved:?}"
    );
}

#[test]
fn keys_do_not_move_the_camera_while_typing() {
    let mut harness = harness();
    show_section(&mut harness, "Material");
    let start = harness.state().state.scene.camera.position;
    harness
        .get_by_role_and_label(Role::TextInput, "name")
        .focus();
    harness.run_steps(1);
    harness.hover_at(viewport_centre());
    harness.key_down(egui::Key::W);
    harness.run_steps(10);
    harness.key_up(egui::Key::W);
    harness.run_steps(1);
    assert_eq!(harness.state().state.scene.camera.position, start);
}

#[test]
fn undo_restores_the_previous_value() {
    let mut harness = harness();
    let original = harness.state().state.scene.objects[0].material.diffuse;
    harness.state_mut().state.scene.objects[0].material.diffuse = Vec3::new(0.1, 0.9, 0.1);
    harness.run_steps(3);
    harness.hover_at(viewport_centre());
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.objects[0].material.diffuse,
        original
    );
    harness.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene.objects[0].material.diffuse,
        Vec3::new(0.1, 0.9, 0.1)
    );
}

#[test]
fn resizing_to_zero_and_back_is_harmless() {
    let mut harness = harness();
    // A minimised window: the UI runs with no room for the viewport. (egui_kittest itself
    // cannot render a 0×0 frame, so only the UI pass runs here.)
    harness.set_size(egui::vec2(0.0, 0.0));
    harness.run_steps(2);
    // The smallest real window: the viewport gets no pixels, or a sliver.
    harness.set_size(egui::vec2(1.0, 1.0));
    harness.run_steps(2);
    harness.render().expect("render at 1×1");
    harness.set_size(egui::vec2(700.0, 300.0));
    harness.run_steps(2);
    harness.render().expect("render at 700×300");
    harness.set_size(egui::vec2(900.0, 600.0));
    harness.run_steps(2);
    let image = harness.render().expect("render after resize");
    assert_eq!(image.dimensions(), (900, 600));
    let lit = image
        .pixels()
        .filter(|p| p.0[0] > 60 && p.0[1] > 40)
        .count();
    assert!(lit > 1000, "the viewport is empty after resizing back");
}

#[test]
fn default_window_per_model_matches_snapshots() {
    let mut harness = harness();
    for model in ShadingModel::ALL {
        harness.state_mut().set_model(model);
        harness.run_steps(2);
        harness.snapshot(format!("window-{}", model.name()));
    }
}

#[test]
fn add_a_sphere_change_its_material_save_and_load_in_a_fresh_app() {
    let dir =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/test-output/app_save");
    std::fs::create_dir_all(&dir).expect("dir");
    let file = dir.join("two-objects.ron");
    let _ = std::fs::remove_file(&file);

    let mut harness = harness();
    harness.get_by_label("add object").click();
    harness.run_steps(2);
    harness.get_by_label("sphere").click();
    harness.run_steps(2);
    show_section(&mut harness, "Material");
    assert_eq!(harness.state().state.scene.objects.len(), 2);
    assert_eq!(harness.state().state.selected_object, 1);
    harness
        .get_by_role_and_label(Role::ComboBox, "preset")
        .click();
    harness.run_steps(2);
    harness.get_by_label("ruby").click();
    harness.run_steps(2);
    let ruby = MaterialLibrary::builtin()
        .get("ruby")
        .cloned()
        .expect("ruby");
    assert_eq!(harness.state().state.scene.objects[1].material, ruby);

    // File ▸ Save writes the current file without asking when there is one.
    harness.state_mut().state.current_file = Some(file.clone());
    harness.get_by_label("File").click();
    harness.run_steps(2);
    harness.get_by_label("Save  (Ctrl+S)").click();
    harness.run_steps(2);
    assert!(file.exists(), "nothing saved");
    let saved = harness.state().state.scene.clone();

    let mut fresh = self::harness();
    fresh.state_mut().open(&file);
    fresh.run_steps(2);
    assert_eq!(fresh.state().state.scene, saved);
    let image = fresh.render().expect("render");
    // Ruby is red: the loaded scene shows it.
    let red = image
        .pixels()
        .filter(|p| p.0[0] > 120 && p.0[1] < 60 && p.0[2] < 60)
        .count();
    assert!(red > 200, "no ruby sphere on screen ({red} red pixels)");
}

#[test]
fn a_file_that_will_not_open_waits_in_a_dialog_and_the_status_bar_keeps_the_latest() {
    let dir =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/test-output/app_errors");
    std::fs::create_dir_all(&dir).expect("dir");
    let bad = dir.join("broken.ron");
    std::fs::write(&bad, "(objects: [ (mesh: nonsense) ])").expect("write");
    let mut harness = harness();
    let before = harness.state().state.scene.clone();
    harness.state_mut().open(&bad);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene,
        before,
        "a failed open changed the scene"
    );
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(status.contains("broken.ron"), "status: {status}");
    // The dialog names the file too, until dismissed; the status bar shows the same line.
    assert!(harness.query_all_by_label_contains("broken.ron").count() >= 2);
    harness.get_by_label_contains("The current scene was not changed.");
    harness.get_by_label("OK").click();
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label_contains("The current scene was not changed.")
            .is_none(),
        "the dialog stayed after OK"
    );
    // A later success takes the status bar.
    let good = dir.join("good.ron");
    // A new file: the line has no backup to mention.
    let _ = std::fs::remove_file(&good);
    harness.state_mut().save_to(&good);
    harness.run_steps(2);
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert_eq!(status, format!("saved {}", good.display()));
    assert_eq!(harness.state().messages().iter().count(), 2);
}

#[test]
fn the_inspector_agrees_with_the_reference_and_the_gpu_pixel() {
    let mut harness = harness();
    harness.get_by_label("inspect").click();
    harness.run_steps(2);
    assert!(harness.state().state.windows.is_open(WindowId::Inspector));
    harness.render().expect("render the viewport once");
    // Click the middle of the viewport (between the side panel and the inspector), on the cube.
    let at = egui::pos2(560.0, 400.0);
    harness.hover_at(at);
    harness.step();
    for pressed in [true, false] {
        harness.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        harness.step();
    }
    harness.run_steps(2);
    let status = harness.state().status().unwrap_or_default().to_owned();
    let report = harness
        .state()
        .pixel_report()
        .unwrap_or_else(|| panic!("the click inspected no pixel; status: {status}"));
    let i = &report.inspection;
    assert!((i.n.length() - 1.0).abs() < 1e-4 && (i.l.length() - 1.0).abs() < 1e-4);
    // R is L mirrored about N: the angle to N is the same on both sides.
    assert!((i.r.dot(i.n) - i.l.dot(i.n)).abs() < 1e-4);
    let gpu = report.gpu.expect("the GPU pixel was read");
    let cpu = i.expected * 255.0;
    for c in 0..3 {
        let d = (f32::from(gpu[c]) - cpu[c].round()).abs();
        assert!(d <= 2.0, "channel {c}: GPU {} vs CPU {}", gpu[c], cpu[c]);
    }
    let total = i.terms.total().clamp(glam::Vec3::ZERO, glam::Vec3::ONE);
    assert!(
        (total - i.expected).abs().max_element() < 1e-5,
        "terms do not add up to the pixel"
    );
}

/// Like [`harness`], on a device with the measuring features the window asks for (timestamp
/// and pipeline-statistics queries where the adapter has them; llvmpipe does).
fn measuring_harness() -> Harness<'static, ShadelabApp> {
    harness_on(common::explorer::measuring_setup())
}

/// Whether the harness's device has timestamp queries (it depends on the adapter).
fn has_timestamps(harness: &Harness<'_, ShadelabApp>) -> bool {
    harness
        .state()
        .device()
        .is_some_and(|d| d.features().contains(wgpu::Features::TIMESTAMP_QUERY))
}

#[test]
fn rendered_frames_put_the_viewport_gpu_time_in_the_frame_history() {
    let mut harness = measuring_harness();
    if !has_timestamps(&harness) {
        eprintln!("skipped: this adapter has no timestamp queries");
        return;
    }
    // Each render runs the paint callback: it measures this frame's pass and reads back an
    // earlier one; the next UI frame puts that into the history.
    for _ in 0..20 {
        harness.step();
        harness.render().expect("render");
        if harness.state().history().gpu_stats().is_some() {
            break;
        }
    }
    let gpu: Vec<f32> = harness
        .state()
        .history()
        .samples()
        .filter_map(|s| s.gpu.get(shadelab::render::SCENE_SPAN))
        .collect();
    assert!(!gpu.is_empty(), "no GPU samples after 20 rendered frames");
    assert!(gpu.iter().all(|&ms| ms > 0.0 && ms.is_finite()), "{gpu:?}");
}

#[test]
fn without_timestamp_queries_the_plot_says_not_supported() {
    // egui_kittest's default device asks for no optional features.
    let mut harness = harness();
    if has_timestamps(&harness) {
        return;
    }
    harness.state_mut().state.show_plot = true;
    for _ in 0..4 {
        harness.step();
        harness.render().expect("render");
    }
    assert!(harness.state().history().gpu_stats().is_none());
    harness.get_by_label_contains("GPU time: not supported by");
}

#[test]
fn time_models_measures_every_model_and_the_baseline() {
    let mut harness = measuring_harness();
    harness.render().expect("render the viewport once");
    harness.get_by_label("measure").click();
    harness.run_steps(2);
    harness.state_mut().measure_mut().frames = 4;
    harness.get_by_label("Time models").click();
    // The timing runs a few frames per UI frame; this bounds it generously (9 modes × 6
    // frames, at least one frame per UI frame).
    let mut steps = 0;
    harness.step();
    while harness.state().measure().is_running() {
        assert!(steps < 200, "the timing did not finish");
        let progress = harness.state().measure().progress().unwrap_or(0.0);
        assert!((0.0..=1.0).contains(&progress));
        harness.step();
        steps += 1;
    }
    harness.run_steps(1);
    let app = harness.state();
    let result = app.measure().result().expect("a result").clone();
    let modes = shadelab::measure::timed_modes();
    assert_eq!(result.rows.len(), ShadingModel::ALL.len() + 1);
    assert_eq!(
        result.rows.iter().map(|r| r.mode).collect::<Vec<_>>(),
        modes
    );
    for row in &result.rows {
        assert_eq!([row.width, row.height], app.viewport_pixels(), "{row:?}");
        assert_eq!(row.lights, app.state.scene.lights.len());
        assert!(row.vertices > 0 && row.triangles > 0, "{row:?}");
    }
    assert_eq!(result.measured_frames, 4);
    if result.gpu_time.supported {
        for row in &result.rows {
            assert!(row.frames >= 1 && row.frames <= 4, "{row:?}");
            let median = row.scene_ms_median().expect("GPU time");
            assert!(median > 0.0, "{row:?}");
            assert!(row.scene_ms_p95().expect("p95") >= median);
            assert!(row.ratio_to_unlit.expect("ratio") > 0.0);
        }
        assert_eq!(result.rows[0].ratio_to_unlit, Some(1.0));
    } else {
        assert!(result.rows.iter().all(|r| r.scene_ms_median().is_none()));
    }
    if result.pipeline_statistics.supported {
        // Every mode rasterises the same triangles with the same depth test, so the fragment
        // shader runs as often for the unlit baseline as for any lit model.
        let baseline = result.rows[0].fragment_invocations.expect("counts");
        assert!(baseline > 0);
        for row in &result.rows {
            assert_eq!(row.fragment_invocations, Some(baseline), "{row:?}");
            assert!(row.vertex_invocations.expect("counts") > 0);
        }
    }
    // The table is on screen, one row per mode (a model's name is also on its radio button).
    harness.get_by_label("GPU median ms");
    for mode in &modes {
        assert!(
            harness.query_all_by_label(mode.label()).count() >= 1,
            "{mode:?} is not in the table"
        );
    }
    harness.get_by_label("Export CSV…");
    harness.get_by_label("Export JSON…");

    // The export has `shadelab bench --csv`'s columns: the model is the eighth.
    let csv = result.to_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), result.rows.len() + 1, "{csv}");
    assert!(lines[0].starts_with("case,scene,vertices,triangles,width,height,lights,model,"));
    for (line, mode) in lines[1..].iter().zip(&modes) {
        assert_eq!(line.split(',').nth(7), Some(mode.name()), "{line}");
    }
}

#[test]
fn split_view_divider_drag_moves_the_split_in_the_picture() {
    let mut harness = harness();
    open_split_view(&mut harness);
    harness.get_by_role_and_label(Role::ComboBox, "B:").click();
    harness.run_steps(2);
    // "Flat" may also be the shading section's radio button; the open dropdown's entry is the last.
    harness
        .get_all_by_label("Flat")
        .last()
        .expect("Flat in the dropdown")
        .click();
    harness.run_steps(2);
    {
        let c = &harness.state().state.split_view;
        assert_eq!(c.second_model, ShadingModel::Flat);
        assert_eq!(c.divider, 0.5);
    }
    let rect = harness.state().viewport_rect();
    let before = harness.render().expect("render");
    // Drag the divider from the middle to a quarter of the view.
    let start = egui::pos2(rect.center().x, rect.center().y);
    let end = egui::pos2(rect.left() + rect.width() * 0.25, rect.center().y);
    common::explorer::drag(&mut harness, start, end);
    let divider = harness.state().state.split_view.divider;
    assert!((divider - 0.25).abs() < 0.03, "divider at {divider}");
    let after = harness.render().expect("render");
    // Between the old and the new divider the view now shows Flat (B) where it showed Phong
    // (A): pixels there change; left of the new divider nothing changes.
    let (y0, y1) = (rect.top() as u32 + 30, rect.bottom() as u32 - 30);
    let column_diff = |x0: f32, x1: f32| {
        let mut n = 0;
        for y in y0..y1 {
            for x in (x0 as u32)..(x1 as u32) {
                if before.get_pixel(x, y) != after.get_pixel(x, y) {
                    n += 1;
                }
            }
        }
        n
    };
    let between = column_diff(
        rect.left() + rect.width() * 0.3,
        rect.left() + rect.width() * 0.45,
    );
    let left = column_diff(rect.left() + 5.0, rect.left() + rect.width() * 0.2);
    assert!(
        between > 200,
        "the split did not move in the picture ({between} changed pixels)"
    );
    assert_eq!(left, 0, "pixels left of both dividers changed");
}
