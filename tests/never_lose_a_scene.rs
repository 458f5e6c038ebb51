//! Never lose a scene to a bad file (issue 15), as a user meets it: the app is driven by
//! egui_kittest (buttons found by their labels), on files in target/test-output/lose/.
//!
//! - An autosave or window state that cannot be read is kept aside, renamed, and reported.
//! - Saving keeps the previous version as `FILE.bak`; the autosave keeps its last 3 versions.
//! - Save asks before it overwrites a file another program changed; Reload takes the file
//!   only if it parses.
//! - The restore offer says when and what; Discard keeps the autosave until a clean exit.

mod common;

use std::path::{Path, PathBuf};
use std::time::{Duration, UNIX_EPOCH};

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use shadelab::app::autosave::Autosave;
use shadelab::app::{AppOptions, ShadelabApp};
use shadelab::scene::{Light, Scene, load_scene_file, save_scene_file, scene_to_ron};
use shadelab::shading::ShadingModel;

const STEP: f32 = 1.0 / 60.0;

/// The app, without a GPU (these tests read dialogs, not pictures), autosaving to `data_dir`.
fn app(data_dir: Option<&Path>) -> Harness<'static, ShadelabApp> {
    let data_dir = data_dir.map(Path::to_path_buf);
    let mut harness = Harness::builder()
        .with_size([1200.0, 800.0])
        .with_step_dt(STEP)
        .build_eframe(move |cc| {
            let mut app = ShadelabApp::new(
                cc,
                AppOptions {
                    data_dir,
                    ..AppOptions::default()
                },
            );
            app.state.show_plot = false;
            app
        });
    harness.run_steps(2);
    harness
}

fn dir(name: &str) -> PathBuf {
    common::fresh_output_dir(&format!("lose/{name}"))
}

/// Files in `dir` whose names start with `prefix`, sorted.
fn files_starting(dir: &Path, prefix: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("read dir")
        .map(|e| e.expect("entry").path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(prefix))
        })
        .collect();
    files.sort();
    files
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A scene unlike the default: two objects, two lights, Toon.
fn two_of_everything() -> Scene {
    let mut scene = Scene::default();
    scene.objects.push(scene.objects[0].clone());
    scene.objects[1].name = "second cube".into();
    scene.lights.push(Light::default());
    scene.settings.model = ShadingModel::Toon;
    scene
}

fn scene_with_shininess(n: f32) -> Scene {
    let mut scene = Scene::default();
    scene.objects[0].material.shininess = n;
    scene
}

/// The labels on screen that contain `part`.
fn notes(harness: &Harness<'_, ShadelabApp>, part: &str) -> Vec<String> {
    harness
        .query_all_by_label_contains(part)
        .map(|node| {
            // A Role::Label node holds its text as its value.
            let node = node.accesskit_node();
            node.value().or_else(|| node.label()).unwrap_or_default()
        })
        .collect()
}

fn messages(harness: &Harness<'_, ShadelabApp>) -> Vec<String> {
    harness
        .state()
        .messages()
        .iter()
        .map(|m| m.text.clone())
        .collect()
}

/// An autosave cut in half, as a full disk or a power cut leaves it.
fn write_truncated_autosave(dir: &Path, scene: &Scene) -> Vec<u8> {
    let text = scene_to_ron(scene).expect("encode");
    // Halfway, moved back to the end of a token: a cut that ends in white space would end
    // the file on a line of its own, after the token the parser stops at.
    let mut end = text.len() / 2;
    while end > 1 && text.as_bytes()[end - 1].is_ascii_whitespace() {
        end -= 1;
    }
    let cut = text.as_bytes()[..end].to_vec();
    std::fs::write(dir.join("autosave.ron"), &cut).expect("write");
    cut
}

#[test]
fn a_truncated_autosave_and_a_stale_lock_start_cleanly_report_it_and_keep_the_file() {
    let dir = dir("truncated_after_crash");
    let cut = write_truncated_autosave(&dir, &two_of_everything());
    std::fs::write(dir.join("session.lock"), "4242").expect("lock");
    // Where the text stops: the parser's error must point at its last line.
    let last_line = cut.iter().filter(|&&b| b == b'\n').count() + 1;

    let mut harness = app(Some(&dir));
    assert_eq!(harness.state().state.scene, Scene::default());
    let kept = files_starting(&dir, "autosave.unreadable-");
    assert_eq!(kept.len(), 1, "the truncated autosave was not kept aside");
    assert_eq!(
        read(&kept[0]),
        cut,
        "the kept file is not the truncated one"
    );
    assert!(!dir.join("autosave.ron").exists());

    // Said in the window (a dialog and the status bar), with the error's place and the file.
    assert_eq!(notes(&harness, "autosave could not be read").len(), 2);
    let note = notes(&harness, "autosave could not be read").remove(0);
    let place = format!("autosave.ron:{last_line}:");
    assert!(note.contains(&place), "no {place} in: {note}");
    assert!(
        note.contains(&kept[0].display().to_string()),
        "where it is now is not said: {note}"
    );
    assert!(messages(&harness).contains(&note), "not in the message log");

    // Seconds later the new autosave is written; the kept file is still there, unchanged.
    harness.run_steps(240);
    assert!(dir.join("autosave.ron").exists(), "no autosave after 4 s");
    assert_eq!(read(&kept[0]), cut);
    harness.get_by_label("OK").click();
    harness.run_steps(2);
    assert_eq!(
        notes(&harness, "autosave could not be read").len(),
        1,
        "the dialog stayed after OK (the status bar keeps the line)"
    );
}

#[test]
fn a_truncated_autosave_after_a_clean_exit_is_reported_and_the_version_before_offered() {
    let dir = dir("truncated_after_clean_exit");
    let older = two_of_everything();
    // The rotation as the app leaves it: the newest (cut short, no lock: a clean exit) and
    // the one before.
    save_scene_file(&dir.join("autosave.1.ron"), &older).expect("older");
    let cut = write_truncated_autosave(&dir, &scene_with_shininess(50.0));

    let mut harness = app(Some(&dir));
    assert_eq!(
        harness.state().state.scene,
        Scene::default(),
        "opened, not offered"
    );
    let kept = files_starting(&dir, "autosave.unreadable-");
    assert_eq!(kept.len(), 1);
    assert_eq!(read(&kept[0]), cut);
    assert!(!notes(&harness, "autosave could not be read").is_empty());
    harness.get_by_label_contains("This is an older autosave");
    harness.get_by_label("Restore").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.scene, older);
}

#[test]
fn unreadable_window_state_is_reported_moved_aside_and_reset() {
    let dir = dir("window_state");
    // eframe writes app.ron in place: cut short, it does not parse.
    std::fs::write(dir.join("app.ron"), "{\n  \"shadelab\": \"(camera_mode: Or").expect("write");
    let harness = app(Some(&dir));
    let note = notes(&harness, "window state could not be read").remove(0);
    assert!(note.contains("app.ron:2:"), "no line:column: {note}");
    let kept = files_starting(&dir, "app.unreadable-");
    assert_eq!(kept.len(), 1, "not kept aside");
    assert!(note.contains(&kept[0].display().to_string()), "{note}");
    assert!(!dir.join("app.ron").exists());
    assert_eq!(
        harness.state().state.camera_mode,
        shadelab::app::camera_control::CameraMode::Fly,
        "not reset to the default"
    );
}

#[test]
fn saving_twice_keeps_the_first_version_as_bak() {
    let dir = dir("backup");
    let file = dir.join("scene.ron");
    let mut harness = app(None);
    harness.state_mut().state.scene = scene_with_shininess(10.0);
    harness.state_mut().save_to(&file);
    harness.run_steps(2);
    assert!(!dir.join("scene.ron.bak").exists(), "a backup of nothing");
    let first = read(&file);

    harness.state_mut().state.scene = scene_with_shininess(20.0);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    harness.run_steps(2);
    assert_eq!(
        read(&dir.join("scene.ron.bak")),
        first,
        "the .bak is not the first version"
    );
    assert_eq!(
        load_scene_file(&file).expect("saved"),
        scene_with_shininess(20.0)
    );
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(status.contains("scene.ron.bak"), "{status}");
}

/// Opens `file` (holding `on_disk`) in a fresh app and edits the scene.
fn open_and_edit(file: &Path, on_disk: &Scene) -> Harness<'static, ShadelabApp> {
    save_scene_file(file, on_disk).expect("write the file");
    let mut harness = app(None);
    harness.state_mut().open(file);
    harness.run_steps(2);
    assert_eq!(&harness.state().state.scene, on_disk);
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 50.0;
    harness.run_steps(2);
    harness
}

fn ctrl_s(harness: &mut Harness<'_, ShadelabApp>) {
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    harness.run_steps(2);
}

#[test]
fn an_external_edit_between_open_and_save_is_not_overwritten_without_a_yes() {
    let dir = dir("external_edit");
    let file = dir.join("scene.ron");
    let mut harness = open_and_edit(&file, &scene_with_shininess(10.0));
    // Another program saves its own version.
    save_scene_file(&file, &two_of_everything()).expect("external edit");
    let theirs = read(&file);

    ctrl_s(&mut harness);
    harness.get_by_label_contains("was changed by another program");
    assert_eq!(read(&file), theirs, "overwritten before the user answered");
    harness.get_by_label("Cancel").click();
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label_contains("was changed by another program")
            .is_none()
    );
    assert_eq!(read(&file), theirs, "Cancel wrote");
    assert!(!dir.join("scene.ron.bak").exists());

    // File ▸ Save goes the same way; Overwrite is the yes, and their version is the .bak.
    harness.get_by_label("File").click();
    harness.run_steps(2);
    harness.get_by_label("Save  (Ctrl+S)").click();
    harness.run_steps(2);
    assert_eq!(read(&file), theirs);
    harness.get_by_label("Overwrite").click();
    harness.run_steps(2);
    assert_eq!(
        load_scene_file(&file).expect("saved"),
        scene_with_shininess(50.0)
    );
    assert_eq!(read(&dir.join("scene.ron.bak")), theirs);
    // Now the file is as the app left it: the next save does not ask.
    ctrl_s(&mut harness);
    assert!(
        harness
            .query_by_label_contains("was changed by another program")
            .is_none()
    );
}

#[test]
fn reload_takes_the_version_on_disk_only_if_it_parses() {
    let dir = dir("reload");
    let file = dir.join("scene.ron");
    let mut harness = open_and_edit(&file, &scene_with_shininess(10.0));
    let ours = harness.state().state.scene.clone();

    // Their version is broken: Reload reports it and changes nothing.
    std::fs::write(&file, "(version: 1,\n objects: [ (mesh: blob) ])").expect("write");
    ctrl_s(&mut harness);
    harness.get_by_label("Reload").click();
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.scene,
        ours,
        "a broken file replaced the scene"
    );
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(status.contains("scene.ron:2:"), "{status}");
    harness.get_by_label_contains("The current scene was not changed.");
    harness.get_by_label("OK").click();
    harness.run_steps(2);
    assert_eq!(read(&file), b"(version: 1,\n objects: [ (mesh: blob) ])");

    // Their version loads: Reload takes it, and the next save does not ask.
    save_scene_file(&file, &two_of_everything()).expect("external edit");
    ctrl_s(&mut harness);
    harness.get_by_label("Reload").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.scene, two_of_everything());
    ctrl_s(&mut harness);
    assert!(
        harness
            .query_by_label_contains("was changed by another program")
            .is_none()
    );
    assert_eq!(load_scene_file(&file).expect("saved"), two_of_everything());
}

#[test]
fn a_file_deleted_on_disk_is_saved_again_and_the_user_told() {
    let dir = dir("deleted");
    let file = dir.join("scene.ron");
    let mut harness = open_and_edit(&file, &scene_with_shininess(10.0));
    std::fs::remove_file(&file).expect("delete");
    ctrl_s(&mut harness);
    assert_eq!(
        load_scene_file(&file).expect("saved again"),
        scene_with_shininess(50.0)
    );
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(
        status.contains("deleted") && status.contains("scene.ron"),
        "{status}"
    );
}

#[test]
fn the_autosave_rotation_and_the_kept_files_are_bounded() {
    let dir = dir("bounded");
    let (mut autosave, _) = Autosave::start(dir.clone());
    for i in 1..=10 {
        assert_eq!(autosave.save(&scene_with_shininess(i as f32)), None);
    }
    autosave.finish(&scene_with_shininess(10.0));
    let names: Vec<String> = files_starting(&dir, "")
        .iter()
        .map(|p| {
            p.file_name()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    assert_eq!(names, ["autosave.1.ron", "autosave.2.ron", "autosave.ron"]);
    for (name, n) in [
        ("autosave.ron", 10.0),
        ("autosave.1.ron", 9.0),
        ("autosave.2.ron", 8.0),
    ] {
        assert_eq!(
            load_scene_file(&dir.join(name)).expect(name),
            scene_with_shininess(n)
        );
    }
    // A broken autosave at every start: the five newest are kept, no more.
    let mut broken = Vec::new();
    for i in 0..8 {
        let text = format!("(version: 1, objects: [ broken {i}");
        std::fs::write(dir.join("autosave.ron"), &text).expect("write");
        broken.push(text);
        let (mut autosave, _) = Autosave::start(dir.clone());
        autosave.finish(&Scene::default());
    }
    let kept: Vec<String> = files_starting(&dir, "autosave.unreadable-")
        .iter()
        .map(|p| String::from_utf8(read(p)).expect("text"))
        .collect();
    assert_eq!(kept, broken[3..].to_vec());
}

/// A crashed session's autosave of [`two_of_everything`], written at a known time.
fn crashed_session(dir: &Path) -> Vec<u8> {
    let autosave = dir.join("autosave.ron");
    save_scene_file(&autosave, &two_of_everything()).expect("autosave");
    // 2026-01-02 03:04:05 UTC (`date -u -d @1767323045`).
    let written = UNIX_EPOCH + Duration::from_secs(1_767_323_045);
    std::fs::File::options()
        .write(true)
        .open(&autosave)
        .and_then(|f| f.set_modified(written))
        .expect("set the time");
    std::fs::write(dir.join("session.lock"), "4242").expect("lock");
    read(&autosave)
}

#[test]
fn the_restore_offer_says_when_and_what_differs_and_restore_opens_it() {
    let dir = dir("offer");
    crashed_session(&dir);
    let mut harness = app(Some(&dir));
    harness.get_by_label_contains("did not close cleanly");
    // In this machine's time zone, which a test cannot choose for the app it runs: jiff
    // says what that time reads as there ("2026-01-02 03:04:05 UTC" where the zone is UTC).
    let written = jiff::Timestamp::from_second(1_767_323_045)
        .expect("a valid time")
        .to_zoned_datetime(jiff::tz::TimeZone::system())
        .strftime("%Y-%m-%d %H:%M:%S %Z")
        .to_string();
    harness.get_by_label_contains(&format!("Autosaved {written} ("));
    // The table: what the autosave has beside what opened.
    for label in [
        "objects",
        "lights",
        "model",
        "autosave",
        "opened now",
        "Toon",
        "2",
    ] {
        assert!(
            harness.query_all_by_label(label).count() >= 1,
            "'{label}' is not in the offer"
        );
    }
    assert_ne!(
        harness.state().state.scene,
        two_of_everything(),
        "opened, not offered"
    );
    harness.get_by_label("Restore").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.scene, two_of_everything());
    assert!(harness.query_by_label("Restore").is_none());
}

#[test]
fn declining_keeps_the_autosave_aside_until_the_next_clean_exit() {
    let dir = dir("declined");
    let offered = crashed_session(&dir);
    let mut harness = app(Some(&dir));
    harness.get_by_label("Discard").click();
    harness.run_steps(2);
    let kept = files_starting(&dir, "autosave.declined-");
    assert_eq!(kept.len(), 1, "the declined autosave was not kept");
    assert_eq!(read(&kept[0]), offered);
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(status.contains(&kept[0].display().to_string()), "{status}");
    // The autosave goes on; the declined one stays.
    harness.run_steps(240);
    assert!(dir.join("autosave.ron").exists());
    assert_eq!(read(&kept[0]), offered);
    // A clean exit drops it.
    eframe::App::on_exit(harness.state_mut());
    assert!(files_starting(&dir, "autosave.declined-").is_empty());
    assert!(!dir.join("session.lock").exists());
}

#[test]
fn closing_with_the_question_open_asks_it_again_next_time() {
    let dir = dir("unanswered");
    let offered = crashed_session(&dir);
    let mut harness = app(Some(&dir));
    harness.get_by_label("Restore");
    harness.run_steps(240);
    eframe::App::on_exit(harness.state_mut());
    drop(harness);
    assert_eq!(
        read(&dir.join("autosave.ron")),
        offered,
        "written over while unanswered"
    );
    let harness = app(Some(&dir));
    harness.get_by_label_contains("before this question was answered");
    harness.get_by_label("Restore");
}

/// The close request the window system sends when the user closes the window.
fn request_close(harness: &mut Harness<'_, ShadelabApp>) {
    harness
        .input_mut()
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .events
        .push(egui::ViewportEvent::Close);
    harness.step();
}

/// What the app told the window to do in the last frame.
fn commands(harness: &Harness<'_, ShadelabApp>) -> Vec<egui::ViewportCommand> {
    harness
        .output()
        .viewport_output
        .get(&egui::ViewportId::ROOT)
        .map(|v| v.commands.clone())
        .unwrap_or_default()
}

/// Issue 22: with a data directory that cannot be written, an edit that is in no file is not
/// thrown away by closing: the close is cancelled and a dialog asks (Save as… / Discard /
/// Cancel). With the autosave working, closing does not ask.
#[test]
fn closing_asks_before_discarding_edits_the_autosave_could_not_keep() {
    let data = dir("unwritable");
    let mut harness = app(Some(&data));
    // The data directory goes away and a file takes its name: nothing can be written there.
    std::fs::remove_dir_all(&data).expect("remove the data dir");
    std::fs::write(&data, "not a directory").expect("a file in its place");
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 3.0;
    // Past the autosave's delay: it tries, fails and says so.
    harness.run_steps(240);
    let status = harness.state().status().unwrap_or_default().to_owned();
    assert!(status.contains("autosave failed"), "{status}");

    request_close(&mut harness);
    assert!(
        commands(&harness).contains(&egui::ViewportCommand::CancelClose),
        "the close went through: {:?}",
        commands(&harness)
    );
    harness.run_steps(2);
    harness.get_by_label_contains("the autosave that would keep them for the next start failed");
    harness.get_by_label("Cancel").click();
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label_contains("the autosave that would keep them")
            .is_none(),
        "Cancel leaves the dialog open"
    );
    assert_eq!(
        harness.state().state.scene.objects[0].material.shininess,
        3.0
    );

    request_close(&mut harness);
    assert!(commands(&harness).contains(&egui::ViewportCommand::CancelClose));
    harness.run_steps(2);
    harness.get_by_label("Discard").click();
    harness.step();
    assert!(
        commands(&harness).contains(&egui::ViewportCommand::Close),
        "Discard closes: {:?}",
        commands(&harness)
    );
    let _ = std::fs::remove_file(&data);
}

#[test]
fn closing_with_a_working_autosave_does_not_ask() {
    let data = dir("writable");
    let mut harness = app(Some(&data));
    harness.state_mut().state.scene.objects[0]
        .material
        .shininess = 4.0;
    harness.step();
    request_close(&mut harness);
    assert!(
        !commands(&harness).contains(&egui::ViewportCommand::CancelClose),
        "asked although the autosave works"
    );
    let saved = load_scene_file(&data.join("autosave.ron")).expect("saved at the close");
    assert_eq!(saved.objects[0].material.shininess, 4.0);
}
