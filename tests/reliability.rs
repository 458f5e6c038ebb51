//! Never crash, never lose a scene: GPU errors are reported, not fatal; a missing GPU is one
//! clear sentence; a save or an autosave killed half way leaves a file that parses; an
//! autosave cut short anywhere is kept aside with the place it stops.

use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use egui_kittest::Harness;
use shadelab::app::autosave::Autosave;
use shadelab::app::{AppOptions, ShadelabApp};
use shadelab::scene::{Scene, load_scene_file, save_scene_file, scene_to_ron};

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/test-output")
        .join(name);
    std::fs::create_dir_all(&dir).expect("output dir");
    dir
}

#[test]
fn a_gpu_validation_error_is_reported_in_the_status_bar_not_a_panic() {
    let mut harness = Harness::builder()
        .with_size([900.0, 600.0])
        .wgpu()
        .build_eframe(|cc| {
            ShadelabApp::new(
                cc,
                AppOptions {
                    reset: true,
                    ..AppOptions::default()
                },
            )
        });
    harness.run_steps(2);
    let device = harness
        .state()
        .device()
        .expect("the harness has a wgpu device")
        .clone();
    // MAP_READ may only be combined with COPY_DST: a validation error, on purpose.
    let bad = || {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("reliability::invalid_buffer"),
            size: 16,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::VERTEX,
            mapped_at_creation: false,
        })
    };
    let _ = bad();
    harness.run_steps(2);
    let status = harness.state().status().expect("a status line").to_owned();
    assert!(status.starts_with("GPU error"), "{status}");
    assert!(
        status.contains("reliability::invalid_buffer") || status.contains("Usage"),
        "{status}"
    );
    let _ = bad();
    harness.run_steps(2);
    let status = harness.state().status().expect("a status line").to_owned();
    assert!(
        status.starts_with("GPU error (×2)"),
        "the repeat is not counted: {status}"
    );
    // The app goes on rendering.
    harness.render().expect("renders after the error");
}

/// A backend this machine does not have: no adapter. Every entry point says so in one
/// sentence with the fix, exits non-zero, and does not panic.
#[test]
fn without_an_adapter_every_entry_point_says_how_to_get_one() {
    let dir = out_dir("no_adapter");
    let out = dir.join("never.png");
    let runs: [&[&str]; 2] = [
        &[
            "render",
            "--size",
            "32x32",
            "--out",
            out.to_str().expect("utf-8"),
        ],
        &["--reset"],
    ];
    for args in runs {
        let output = Command::new(env!("CARGO_BIN_EXE_shadelab"))
            .args(args)
            .env("WGPU_BACKEND", "dx12")
            .env("SHADELAB_DATA_DIR", dir.join("data"))
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .expect("run shadelab");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(
            !output.status.success(),
            "{args:?} succeeded without an adapter"
        );
        assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
        let line = stderr
            .lines()
            .find(|l| l.contains("no GPU adapter"))
            .unwrap_or_else(|| panic!("{args:?}: no 'no GPU adapter' sentence in: {stderr}"));
        assert!(
            line.contains("dx12"),
            "the backends tried are not named: {line}"
        );
        assert!(
            line.contains("mesa-vulkan-drivers"),
            "the fix is not named: {line}"
        );
        assert!(!out.exists());
    }
}

/// Two scenes that differ, saved alternately by the child.
fn scene(i: u32) -> Scene {
    let mut scene = Scene::default();
    scene.objects[0].material.shininess = 1.0 + i as f32;
    scene.objects[0].name = "x".repeat(200 + (i as usize % 2) * 5000);
    scene
}

#[test]
fn a_save_killed_half_way_leaves_the_old_file_or_the_new_one() {
    let file = std::env::var_os("SHADELAB_SAVE_LOOP_FILE");
    if let Some(file) = file {
        // Child mode: save forever until killed.
        let file = PathBuf::from(file);
        for i in 0.. {
            save_scene_file(&file, &scene(i)).expect("save");
        }
    }
    let dir = out_dir("killed_save");
    let file = dir.join("scene.ron");
    save_scene_file(&file, &scene(0)).expect("first save");
    let mut kills = 0;
    let mut versions_seen = std::collections::BTreeSet::new();
    let started = Instant::now();
    while kills < 25 && started.elapsed() < Duration::from_secs(60) {
        let mut child = Command::new(std::env::current_exe().expect("test binary"))
            .args([
                "a_save_killed_half_way_leaves_the_old_file_or_the_new_one",
                "--exact",
                "--nocapture",
            ])
            .env("SHADELAB_SAVE_LOOP_FILE", &file)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn saver");
        // Let it start and save a while, at a varying moment.
        std::thread::sleep(Duration::from_millis(40 + (kills * 7) % 50));
        child.kill().expect("kill saver");
        child.wait().expect("reap saver");
        kills += 1;
        let loaded = load_scene_file(&file).unwrap_or_else(|e| panic!("after kill {kills}: {e}"));
        let n = loaded.objects[0].material.shininess as u32 - 1;
        assert_eq!(
            loaded,
            scene(n),
            "after kill {kills}: a mixture of two saves"
        );
        versions_seen.insert(n);
    }
    assert!(kills >= 10, "only {kills} kills in a minute");
    // The children really were saving when killed: the file kept changing.
    assert!(
        versions_seen.len() > 3,
        "the saver barely ran: {versions_seen:?}"
    );
}

#[test]
fn an_autosave_killed_half_way_always_leaves_a_version_that_reads() {
    if let Some(dir) = std::env::var_os("SHADELAB_AUTOSAVE_LOOP_DIR") {
        // Child mode: autosave forever until killed, as the app does every few seconds.
        let (mut autosave, _) = Autosave::start(PathBuf::from(dir));
        for i in 0.. {
            assert_eq!(autosave.save(&scene(i)), None, "autosave failed");
        }
    }
    let dir = out_dir("killed_autosave");
    for entry in std::fs::read_dir(&dir).expect("dir").flatten() {
        let _ = std::fs::remove_file(entry.path());
    }
    let (mut kills, mut older_offered) = (0, 0);
    let mut versions_seen = std::collections::BTreeSet::new();
    let started = Instant::now();
    while kills < 25 && started.elapsed() < Duration::from_secs(60) {
        let mut child = Command::new(std::env::current_exe().expect("test binary"))
            .args([
                "an_autosave_killed_half_way_always_leaves_a_version_that_reads",
                "--exact",
                "--nocapture",
            ])
            .env("SHADELAB_AUTOSAVE_LOOP_DIR", &dir)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn autosaver");
        if kills == 0 {
            // The first child must have written once before anything can be found: on a loaded
            // machine starting the test binary alone can take longer than the kill delay.
            let waiting = Instant::now();
            while std::fs::read_dir(&dir).expect("dir").next().is_none()
                && waiting.elapsed() < Duration::from_secs(20)
            {
                std::thread::sleep(Duration::from_millis(5));
            }
        }
        std::thread::sleep(Duration::from_millis(40 + (kills * 7) % 50));
        child.kill().expect("kill autosaver");
        child.wait().expect("reap autosaver");
        kills += 1;
        // What the next start of the app finds.
        let (_, last) = Autosave::start(dir.clone());
        assert!(
            last.unreadable.is_empty(),
            "after kill {kills}: {:?}",
            last.unreadable
        );
        let found = last
            .found
            .unwrap_or_else(|| panic!("after kill {kills}: no autosave at all"));
        if !found.newest {
            older_offered += 1;
        }
        let n = found.scene.objects[0].material.shininess as u32 - 1;
        assert_eq!(found.scene, scene(n), "after kill {kills}: a mixture");
        versions_seen.insert(n);
        let temporaries = std::fs::read_dir(&dir)
            .expect("dir")
            .flatten()
            .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
            .count();
        assert_eq!(temporaries, 0, "after kill {kills}: temporary files left");
    }
    assert!(kills >= 10, "only {kills} kills in a minute");
    assert!(
        versions_seen.len() > 3,
        "the autosaver barely ran: {versions_seen:?}"
    );
    eprintln!(
        "{kills} kills: a readable version every time; {older_offered} times the newest was \
         missing (killed between the rotation's renames) and the one before was found; {} \
         distinct versions",
        versions_seen.len()
    );
}

#[test]
fn an_autosave_cut_short_at_any_length_is_kept_aside_with_its_place() {
    let dir = out_dir("truncated_autosaves");
    for entry in std::fs::read_dir(&dir).expect("dir").flatten() {
        let _ = std::fs::remove_file(entry.path());
    }
    let text = scene_to_ron(&scene(4)).expect("encode");
    let bytes = text.as_bytes();
    let (mut read, mut kept) = (0, 0);
    let started = Instant::now();
    for cut in 0..bytes.len() {
        std::fs::write(dir.join("autosave.ron"), &bytes[..cut]).expect("write");
        let (mut autosave, last) = Autosave::start(dir.clone());
        match (&last.found, last.unreadable.as_slice()) {
            (Some(found), []) => {
                assert_eq!(found.scene, scene(4), "cut at {cut}: a different scene");
                read += 1;
            }
            (None, [unreadable]) => {
                // "…/autosave.ron:LINE:COLUMN: message"
                let place = unreadable
                    .error
                    .split("autosave.ron:")
                    .nth(1)
                    .and_then(|rest| {
                        let mut parts = rest.splitn(3, ':');
                        Some((
                            parts.next()?.parse::<usize>().ok()?,
                            parts.next()?.parse::<usize>().ok()?,
                        ))
                    });
                assert!(
                    place.is_some(),
                    "cut at {cut}: no line:column in {}",
                    unreadable.error
                );
                let moved = unreadable.kept_as.as_ref().expect("moved aside");
                assert_eq!(std::fs::read(moved).expect("kept"), &bytes[..cut]);
                kept += 1;
            }
            other => panic!("cut at {cut}: {other:?}"),
        }
        autosave.finish(&Scene::default());
        let _ = std::fs::remove_file(dir.join("autosave.ron"));
    }
    let kept_files = std::fs::read_dir(&dir)
        .expect("dir")
        .flatten()
        .filter(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with("autosave.unreadable-")
        })
        .count();
    assert_eq!(kept_files, 5, "the kept files are not bounded");
    eprintln!(
        "{} cuts of a {}-byte autosave in {:.1} s: {read} still read as the scene, {kept} kept \
         aside with line:column",
        bytes.len(),
        bytes.len(),
        started.elapsed().as_secs_f64()
    );
}
