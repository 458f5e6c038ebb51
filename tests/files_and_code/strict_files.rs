//! Strict scene files (issue 22): unknown fields and values refused with their path and the
//! name meant, every number finite and usable, the scene's memory budget and object limit
//! checked before anything is built — by every way a file comes in.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use shadelab::app::documents;
use shadelab::app::state::AppState;
use shadelab::scene::{MAX_OBJECTS, MaterialLibrary, load_scene_file, parse_scene};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn out_dir(name: &str) -> PathBuf {
    let dir = root().join("target/test-output/strict").join(name);
    std::fs::create_dir_all(&dir).expect("output dir");
    dir
}

fn error_of(text: &str) -> String {
    parse_scene(text, Path::new("bad.ron"))
        .expect_err(text)
        .to_string()
}

fn ron_files(dir: &Path, found: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("a folder") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            ron_files(&path, found);
        } else if path.extension().is_some_and(|e| e == "ron") {
            found.push(path);
        }
    }
}

/// Strictness must not cost an old file: every scene the repository ships or tests with, and
/// every example built into the window, still loads.
#[test]
fn every_ron_file_and_built_in_example_still_loads() {
    let mut files = Vec::new();
    ron_files(&root().join("assets"), &mut files);
    ron_files(&root().join("tests"), &mut files);
    let mut scenes = 0;
    for path in &files {
        if path.file_name().is_some_and(|n| n == "materials.ron") {
            let text = std::fs::read_to_string(path).expect("read");
            let library = MaterialLibrary::parse(&text, "assets/materials.ron")
                .unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(library.all().len(), 24);
            continue;
        }
        load_scene_file(path).unwrap_or_else(|e| panic!("{e}"));
        scenes += 1;
    }
    assert!(
        scenes >= 6,
        "expected the six example scenes, found {files:?}"
    );
    for (name, _, _) in shadelab::app::examples::EXAMPLES {
        shadelab::app::examples::load(name).unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn typos_are_refused_with_what_was_meant() {
    let cases = [
        (
            "(version: 3, objects: [(), (), (material: (shinines: 1000.0))])",
            "objects[2].material.shinines: unknown field; did you mean `shininess`?",
        ),
        (
            "(version: 3,\n light: [(position: (0.0, 2.0, 0.0))])",
            "bad.ron:2:2: light: unknown field; did you mean `lights`?",
        ),
        (
            "(version: 3, settings: (colour_space: \"aces\"))",
            "settings.colour_space: unknown field; did you mean `output`?",
        ),
        (
            "(version: 3, settings: (output: aces))",
            "settings.output: unknown value `aces` (expected `display` or `linear`)",
        ),
        (
            "(version: 3, lights: [(kind: directonal)])",
            "lights[0].kind: unknown value `directonal`; did you mean `directional`?",
        ),
        (
            "(version: 3, objects: [(mesh: sphere(segmets: 8, rings: 4))])",
            "objects[0].mesh.segmets: unknown field; did you mean `segments`?",
        ),
        (
            "(version: 3, objects: [(transform: (scale: (1.0, 1.0, 1.0), rotate: (0.0, 9.0, 0.0)))])",
            "objects[0].transform.rotate: unknown field; did you mean `rotation`?",
        ),
    ];
    for (text, expected) in cases {
        let err = error_of(text);
        assert!(
            err.contains(expected),
            "{text}:\n  {err}\n  lacks: {expected}"
        );
    }
    // No suggestion where nothing is close, but the list of what is allowed.
    let err = error_of("(version: 3, camera: (zoom: 2.0))");
    assert!(
        err.contains("camera.zoom: unknown field (the fields here: `position`, `yaw`")
            && !err.contains("did you mean"),
        "{err}"
    );
}

#[test]
fn a_tuple_style_mesh_is_told_its_field_names() {
    let err = error_of("(version: 3, objects: [(mesh: sphere(32, 16))])");
    assert!(
        err.contains(
            "objects[0].mesh: `sphere` takes named fields: write `sphere(segments: 32, rings: 16)`"
        ),
        "{err}"
    );
    let err = error_of("(version: 3, objects: [(mesh: torus(48, 24))])");
    assert!(err.contains("`torus(segments: 48, rings: 24)`"), "{err}");
}

#[test]
fn a_byte_order_mark_is_skipped() {
    let dir = out_dir("bom");
    let path = dir.join("bom.ron");
    std::fs::write(&path, "\u{feff}(version: 3, settings: (wireframe: true))").expect("write");
    let scene = load_scene_file(&path).unwrap_or_else(|e| panic!("{e}"));
    assert!(scene.settings.wireframe);
}

/// Each value legal as a number but not as what it stands for: the error names its field.
#[test]
fn non_finite_and_unusable_values_name_their_field() {
    let cases = [
        ("camera: (position: (NaN, 0.0, 3.0))", "camera.position"),
        ("camera: (position: (0.0, 0.0, inf))", "camera.position"),
        ("camera: (yaw: NaN)", "camera.yaw"),
        ("camera: (pitch: -inf)", "camera.pitch"),
        ("camera: (far: inf)", "camera.near/far"),
        ("camera: (near: 1e-30, far: 1e30)", "camera.near/far"),
        ("camera: (near: 0.001, far: 100000.0)", "camera.near/far"),
        ("camera: (near: 0.0)", "camera.near/far"),
        ("settings: (roughness: Some(NaN))", "settings.roughness"),
        ("settings: (roughness: Some(3.0))", "settings.roughness"),
        (
            "settings: (background: (NaN, 0.0, 0.0))",
            "settings.background",
        ),
        (
            "settings: (background: (2.0, 0.0, 0.0))",
            "settings.background",
        ),
        (
            "settings: (light_marker_size: NaN)",
            "settings.light_marker_size",
        ),
        (
            "settings: (light_marker_size: inf)",
            "settings.light_marker_size",
        ),
        (
            "settings: (light_marker_size: 1e9)",
            "settings.light_marker_size",
        ),
        (
            "settings: (light_marker_size: -1.0)",
            "settings.light_marker_size",
        ),
        (
            "settings: (ambient_occlusion: (intensity: NaN))",
            "settings.ambient_occlusion.intensity",
        ),
        (
            "settings: (radiosity: (exposure: inf))",
            "settings.radiosity.exposure",
        ),
        (
            "lights: [(kind: directional, direction: (1e-30, 0.0, 0.0))]",
            "lights[0].direction",
        ),
        (
            "lights: [(position: (1e30, 0.0, 0.0))]",
            "lights[0].position",
        ),
        (
            "objects: [(transform: (rotation: (NaN, 0.0, 0.0)))]",
            "objects[0].transform.rotation",
        ),
        (
            "objects: [(transform: (translation: (0.0, -inf, 0.0)))]",
            "objects[0].transform.translation",
        ),
        (
            "objects: [(transform: (translation: (1e20, 0.0, 0.0)))]",
            "objects[0].transform.translation",
        ),
        (
            "objects: [(transform: (scale: (1e20, 1.0, 1e20)))]",
            "objects[0].transform.scale",
        ),
        (
            "objects: [(transform: (scale: (1e-9, 1.0, 1.0)))]",
            "objects[0].transform.scale",
        ),
        (
            "objects: [(material: (emission: (inf, 0.0, 0.0)))]",
            "objects[0].material.emission",
        ),
    ];
    for (body, field) in cases {
        let text = format!("(version: 3, {body})");
        let err = error_of(&text);
        assert!(
            err.starts_with(&format!("bad.ron: {field}: ")),
            "{text}: {err}"
        );
    }
    // What stays legal: a mirror, a far but usable camera, a direction of any usable length.
    let fine = "(version: 3, objects: [(transform: (scale: (-1.0, 1.0, 1.0)))], \
                camera: (near: 0.1, far: 100000.0), \
                lights: [(kind: directional, direction: (0.0, -0.00001, 0.0))])";
    parse_scene(fine, Path::new("fine.ron")).unwrap_or_else(|e| panic!("{e}"));
}

fn spheres(count: u32) -> String {
    let objects: Vec<String> = (0..count)
        .map(|i| format!("(mesh: sphere(segments: 2048, rings: {}))", 2048 - i))
        .collect();
    format!("(version: 3, objects: [{}])", objects.join(", "))
}

/// The two scenes that ended in SIGSEGV at about 4 GB: refused before any mesh is
/// built, at once, with the sentence that names the cause and the fix.
#[test]
fn scenes_over_the_memory_budget_are_refused_at_once() {
    let start = Instant::now();
    let err = error_of(&spheres(4));
    assert!(
        err.contains(
            "bad.ron: objects: 4 spheres (the largest sphere 2048×2048) need 16.8 M vertices"
        ) && err.contains("the scene budget is 6.0 M vertices; lower segments/rings"),
        "{err}"
    );
    let teapots: Vec<String> = (113..=128)
        .map(|l| format!("(mesh: teapot(level: {l}))"))
        .collect();
    let err = error_of(&format!("(version: 3, objects: [{}])", teapots.join(", ")));
    assert!(
        err.contains("objects: 16 teapots (the largest teapot 128×128) need")
            && err.ends_with("lower their level"),
        "{err}"
    );
    assert!(
        start.elapsed() < Duration::from_millis(200),
        "took {:?}",
        start.elapsed()
    );
    // One sphere of the largest size is within the budget (and is not built to say so).
    let start = Instant::now();
    parse_scene(&spheres(1), Path::new("one.ron")).unwrap_or_else(|e| panic!("{e}"));
    assert!(start.elapsed() < Duration::from_millis(200));
}

fn objects(count: usize) -> String {
    format!("(version: 3, objects: [{}])", vec!["()"; count].join(", "))
}

#[test]
fn the_object_limit_names_the_file() {
    parse_scene(&objects(MAX_OBJECTS), Path::new("full.ron")).unwrap_or_else(|e| panic!("{e}"));
    let err = error_of(&objects(1000));
    assert!(
        err.starts_with("bad.ron: objects: has 1000 objects, at most 256 can be drawn"),
        "{err}"
    );
    assert_eq!(
        MAX_OBJECTS,
        shadelab::render::MAX_OBJECTS,
        "the scene's limit is the renderer's"
    );
}

/// File › Open (and so the window's --scene, recent files and Reload) refuses a file over the
/// budget or the object limit as it refuses a broken one: a message naming the file, the scene
/// untouched.
#[test]
fn the_window_refuses_such_files_and_keeps_its_scene() {
    let dir = out_dir("window");
    let mut state = AppState::default();
    state.scene.objects[0].material.shininess = 77.0;
    let before = state.clone();
    for (name, text, says) in [
        ("budget.ron", spheres(4), "16.8 M vertices"),
        ("many.ron", objects(300), "at most 256 can be drawn"),
        (
            "typo.ron",
            "(version: 3, light: [])".to_owned(),
            "did you mean `lights`?",
        ),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text).expect("write");
        let message = documents::open(&mut state, &path, |_| Ok(())).expect_err(name);
        assert!(
            message.contains(name) && message.contains(says),
            "{message}"
        );
        assert_eq!(state, before, "{name} changed the scene");
    }
}

/// The command line says the same and exits 2 (a bad value), writing nothing.
#[test]
fn the_command_line_refuses_such_files_with_exit_2() {
    let dir = out_dir("cli");
    let scene = dir.join("many.ron");
    std::fs::write(&scene, objects(1000)).expect("write");
    let out = dir.join("never.png");
    let _ = std::fs::remove_file(&out);
    let result = std::process::Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args(["render", "--scene"])
        .arg(&scene)
        .arg("--out")
        .arg(&out)
        .env("XDG_RUNTIME_DIR", "/tmp/xdg")
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("many.ron: objects: has 1000 objects, at most 256"),
        "{stderr}"
    );
    assert!(!out.exists());
}

/// A relative OBJ path is found beside the scene file, wherever the program runs; a missing one
/// is named as resolved and as written.
#[test]
fn relative_obj_paths_are_relative_to_the_scene_file() {
    let dir = out_dir("relative_obj");
    std::fs::create_dir_all(dir.join("models")).expect("models");
    std::fs::write(
        dir.join("models/tri.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    )
    .expect("obj");
    let scene_path = dir.join("scene.ron");
    std::fs::write(
        &scene_path,
        "(version: 3, objects: [(mesh: obj(path: \"models/tri.obj\"))])",
    )
    .expect("scene");
    let scene = load_scene_file(&scene_path).unwrap_or_else(|e| panic!("{e}"));
    let shadelab::scene::MeshKind::Obj { path, .. } = &scene.objects[0].mesh else {
        panic!("an OBJ mesh");
    };
    assert_eq!(path, &dir.join("models/tri.obj"));
    assert_eq!(scene.objects[0].mesh.generate().triangle_count(), 1);

    std::fs::write(
        &scene_path,
        "(version: 3, objects: [(mesh: obj(path: \"models/gone.obj\"))])",
    )
    .expect("scene");
    let err = load_scene_file(&scene_path)
        .expect_err("missing")
        .to_string();
    let resolved = dir.join("models/gone.obj");
    assert!(
        err.contains(&resolved.display().to_string())
            && err.contains("the file says models/gone.obj, relative to the scene file's folder"),
        "{err}"
    );
}

/// The README's limits are the code's.
#[test]
fn the_readme_lists_each_limit_with_its_value() {
    use shadelab::scene::mesh::{
        MAX_SPHERE_SEGMENTS, MAX_SUBDIVISIONS, MAX_TEAPOT_LEVEL, ObjLimits,
    };
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    let start = readme.find("## Limits").expect("a Limits section");
    let section = &readme[start
        ..start
            + readme[start..]
                .find("\n## ")
                .unwrap_or(readme.len() - start)];
    let millions = |n: u64| format!("{} M", n / 1_000_000);
    for expected in [
        format!("| objects in a scene | {MAX_OBJECTS} "),
        format!("| lights | {},", shadelab::scene::MAX_LIGHTS),
        format!(
            "{} vertices and {} triangles",
            millions(shadelab::scene::MAX_SCENE_VERTICES),
            millions(shadelab::scene::MAX_SCENE_TRIANGLES)
        ),
        format!("≈ {} bytes a vertex", shadelab::scene::BYTES_PER_VERTEX),
        format!("subdivisions 1–{MAX_SUBDIVISIONS}"),
        format!("rings 2–{MAX_SPHERE_SEGMENTS}"),
        format!("teapot level 1–{MAX_TEAPOT_LEVEL}"),
        format!("| OBJ files | {} MiB", ObjLimits::DEFAULT.bytes >> 20),
        format!(
            "| scene files | {} MiB",
            shadelab::files::MAX_READ_BYTES >> 20
        ),
        format!("{} patches", "65,536"),
        format!(
            "{} GiB on a software adapter",
            shadelab::render::GpuMemoryBudget::SOFTWARE_DEFAULT >> 30
        ),
        format!(
            "{} GiB on a GPU",
            shadelab::render::GpuMemoryBudget::HARDWARE_DEFAULT >> 30
        ),
        format!("far / near ≤ {:.0e}", shadelab::scene::MAX_DEPTH_RATIO),
        format!("within ±{:.0e}", shadelab::scene::MAX_COORDINATE),
    ] {
        assert!(
            section.contains(&expected),
            "README's Limits lacks: {expected}"
        );
    }
    assert_eq!(shadelab::radiosity::MAX_PATCHES, 65_536);
}
