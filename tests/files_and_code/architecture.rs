//! The structure the code is held to, checked on the source tree itself (no GPU): data flows
//! one way between the modules, the app's files import each other in no circle, no file grows
//! past what one person reads at once, and entry points live only in the evaluation parts (no
//! model has a shader file of its own).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use crate::import_graph::{circles, describe, import_graph};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Every file under `dir` (relative to the repository) whose name ends in `ext`.
fn files(dir: &str, ext: &str) -> Vec<PathBuf> {
    fn walk(dir: &Path, ext: &str, found: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).expect("a readable folder") {
            let path = entry.expect("a folder entry").path();
            if path.is_dir() {
                walk(&path, ext, found);
            } else if path.to_string_lossy().ends_with(ext) {
                found.push(path);
            }
        }
    }
    let mut found = Vec::new();
    walk(&Path::new(ROOT).join(dir), ext, &mut found);
    assert!(!found.is_empty(), "no {ext} files under {dir}");
    found
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn data_flows_one_way_between_the_modules() {
    // Each module, and the modules whose paths may not appear in it (`crate::NAME`).
    let rules: [(&str, &[&str]); 6] = [
        (
            "src/scene",
            &["shading", "radiosity", "render", "measure", "app", "cli"],
        ),
        (
            "src/shading",
            &["radiosity", "render", "measure", "app", "cli"],
        ),
        ("src/radiosity", &["render", "measure", "app", "cli"]),
        ("src/render", &["measure", "app", "cli"]),
        ("src/measure", &["app", "cli"]),
        ("src/app", &["cli"]),
    ];
    let mut broken = Vec::new();
    for (dir, forbidden) in rules {
        for path in files(dir, ".rs") {
            let text = read(&path);
            for module in forbidden {
                let needle = format!("crate::{module}");
                for (i, line) in text.lines().enumerate() {
                    if line.contains(&needle) {
                        broken.push(format!("{}:{}: {}", path.display(), i + 1, line.trim()));
                    }
                }
            }
        }
    }
    assert!(broken.is_empty(), "back-references:\n{}", broken.join("\n"));
}

#[test]
fn the_apps_files_import_each_other_in_no_circle() {
    let graph = import_graph("src/app");
    // The graph is read, not empty: arrows of each kind the reader follows are in it.
    let arrow = |from: &str, to: &str| {
        assert!(
            graph[&PathBuf::from(from)].contains(&PathBuf::from(to)),
            "{from} -> {to} not seen"
        );
    };
    // `use super::split_view::SplitView`, `use super::{Edits, ShadelabApp}` (an item of the
    // parent module), `use super::light_breakdown::{self, …}`, a `crate::…` path in the code.
    arrow("src/app/state.rs", "src/app/split_view.rs");
    arrow("src/app/explorer/recovery.rs", "src/app/explorer/mod.rs");
    arrow(
        "src/app/panels/inspector.rs",
        "src/app/panels/light_breakdown.rs",
    );
    arrow(
        "src/app/explorer/file_requests.rs",
        "src/app/panels/outliner.rs",
    );
    let no_arrow = |from: &str, to: &str| {
        assert!(
            !graph[&PathBuf::from(from)].contains(&PathBuf::from(to)),
            "{from} -> {to} seen"
        );
    };
    // Test code is not read (state.rs's tests take `super::*`); a folder's `pub use part::…`
    // hands a name on.
    no_arrow("src/app/state.rs", "src/app/mod.rs");
    no_arrow("src/app/radiosity/mod.rs", "src/app/radiosity/worker.rs");
    let found = circles(&graph);
    assert!(found.is_empty(), "{}", describe(&graph, &found));
}

#[test]
fn the_renderers_files_import_each_other_in_no_circle() {
    let graph = import_graph("src/render");
    // Read, not empty: a feature imports the frame's trait and the core's vocabulary, and the
    // renderer its features; the core imports no feature.
    let arrow = |from: &str, to: &str| graph[&PathBuf::from(from)].contains(&PathBuf::from(to));
    assert!(arrow(
        "src/render/shadow/mod.rs",
        "src/render/frame/feature.rs"
    ));
    assert!(arrow(
        "src/render/shadow/mod.rs",
        "src/render/core/bind_groups.rs"
    ));
    assert!(arrow(
        "src/render/renderer/features.rs",
        "src/render/ambient_occlusion/mod.rs"
    ));
    for (file, imports) in &graph {
        if file.starts_with("src/render/core") {
            let outside: Vec<_> = imports
                .iter()
                .filter(|i| !i.starts_with("src/render/core"))
                .filter(|i| !i.ends_with("error.rs") && !i.ends_with("readback.rs"))
                .collect();
            assert!(
                outside.is_empty(),
                "{} (the core) imports {outside:?}",
                file.display()
            );
        }
    }
    let found = circles(&graph);
    assert!(found.is_empty(), "{}", describe(&graph, &found));
}

#[test]
fn only_the_catalogue_names_a_shader_file() {
    // A feature asks for its own module by name (`Module::ShadowDepth`); which files a module is
    // made of is src/render/shaders/catalogue.rs's business alone.
    let catalogue = Path::new(ROOT).join("src/render/shaders/catalogue.rs");
    let mut named = Vec::new();
    for path in files("src/render", ".rs") {
        if path == catalogue {
            continue;
        }
        for (i, line) in read(&path).lines().enumerate() {
            let code = line.trim_start();
            if !code.starts_with("//") && code.contains(".wgsl\"") {
                named.push(format!("{}:{}: {}", path.display(), i + 1, code));
            }
        }
    }
    assert!(
        named.is_empty(),
        "shader files named outside the catalogue:\n{}",
        named.join("\n")
    );
    assert!(read(&catalogue).contains("\"shadow_depth.wgsl\""));
}

#[test]
fn no_feature_makes_gpu_objects_behind_a_lock_or_a_once_cell() {
    // A frame's GPU objects are made in its prepare, which holds `&mut`; a lock, a once-cell or
    // an atomic flag in the renderer is how they used to be made while recording under `&self`.
    // The few left are named here with why; a new one must be argued for.
    let allowed: [(&str, &str); 3] = [
        ("src/render/draw_mode.rs", "a table of names, no GPU object"),
        (
            "src/render/specialised.rs",
            "the builder thread's receiver, reached through get_mut only, so never locked",
        ),
        (
            "src/render/gpu_errors.rs",
            "the uncaptured-error log, shared with wgpu's callback",
        ),
    ];
    let mut found = Vec::new();
    for path in files("src/render", ".rs") {
        let relative = path
            .strip_prefix(ROOT)
            .unwrap_or(&path)
            .display()
            .to_string();
        let relative = relative.trim_start_matches('/').to_owned();
        if allowed.iter().any(|(file, _)| *file == relative) {
            continue;
        }
        for (i, line) in read(&path).lines().enumerate() {
            let code = line.trim_start();
            if !code.starts_with("//")
                && ["Mutex", "OnceLock", "AtomicBool", "RwLock", "OnceCell"]
                    .iter()
                    .any(|word| code.contains(word))
            {
                found.push(format!("{relative}:{}: {code}", i + 1));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn the_window_and_the_split_tests_draw_through_one_path() {
    // The viewport's paint callback and tests/split_views.rs make a frame the same way, through
    // render::split::ViewTargets; nothing in the app composites A and B by itself.
    let callback = read(&Path::new(ROOT).join("src/app/viewport/callback.rs"));
    let tests = read(&Path::new(ROOT).join("tests/split_views.rs"));
    for step in ["view.prepare(", "view.record(", "view.set_mode("] {
        assert!(callback.contains(step), "callback.rs does not call {step}");
        assert!(tests.contains(step), "split_views.rs does not call {step}");
    }
    assert!(callback.contains("view.draw(pass)"));
    for path in files("src/app", ".rs") {
        let text = read(&path);
        assert!(
            !text.contains("Compositor") && !text.contains("bind_pair"),
            "{} composites by itself",
            path.display()
        );
    }
}

#[test]
fn the_architecture_document_names_only_what_is_there() {
    // docs/architecture.md's "Adding an effect" is a list of places: each path it names exists,
    // and each feature the renderer walks is described there.
    let doc = read(&Path::new(ROOT).join("docs/architecture.md"));
    let mut missing = Vec::new();
    for quoted in doc.split('`').skip(1).step_by(2) {
        let path = quoted.trim_end_matches(['/', ',']);
        let named = ["src/", "shaders/", "tests/", "docs/"]
            .iter()
            .any(|p| path.starts_with(p));
        if named && !path.contains("NAME") && !Path::new(ROOT).join(path).exists() {
            missing.push(path.to_owned());
        }
    }
    assert!(missing.is_empty(), "named but not there: {missing:?}");
    let features = read(&Path::new(ROOT).join("src/render/renderer/features.rs"));
    for folder in [
        "shadow/",
        "ambient_occlusion/",
        "radiosity_view/",
        "wireframe.rs",
    ] {
        let module = folder.trim_end_matches('/').trim_end_matches(".rs");
        assert!(
            features.contains(&format!("crate::render::{module}::")),
            "{module}"
        );
        assert!(
            doc.contains(folder),
            "docs/architecture.md leaves out {folder}"
        );
    }
}

#[test]
fn circles_are_every_file_of_each_loop_and_only_those() {
    let graph: BTreeMap<PathBuf, BTreeSet<PathBuf>> = [
        ("a", vec!["b"]),
        ("b", vec!["c"]),
        ("c", vec!["a", "d"]),
        ("d", vec!["e"]),
        ("e", vec!["d"]),
        ("f", vec!["a"]),
    ]
    .into_iter()
    .map(|(from, to)| (from.into(), to.into_iter().map(PathBuf::from).collect()))
    .collect();
    let names = |c: &Vec<PathBuf>| {
        c.iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
    };
    let found: Vec<Vec<String>> = circles(&graph).iter().map(names).collect();
    assert_eq!(found, [vec!["a", "b", "c"], vec!["d", "e"]]);
}

#[test]
fn no_rust_file_is_over_six_hundred_lines() {
    let mut long = Vec::new();
    for dir in ["src", "tests"] {
        for path in files(dir, ".rs") {
            // Generated data: the Utah teapot's control points.
            if path.ends_with("src/scene/mesh/teapot_data.rs") {
                continue;
            }
            let lines = read(&path).lines().count();
            let limit = if path.ends_with("src/app/explorer/mod.rs") {
                400
            } else {
                600
            };
            if lines > limit {
                long.push(format!("{}: {lines} lines (limit {limit})", path.display()));
            }
        }
    }
    assert!(long.is_empty(), "{}", long.join("\n"));
}

#[test]
fn entry_points_live_only_in_the_evaluation_parts() {
    // A model's shader is the shared parts plus its row's lobe, diffuse form and evaluation;
    // only the evaluations (and the passes that are not models) have entry points.
    let own_passes = [
        "unlit.wgsl",
        "wireframe.wgsl",
        "radiosity.wgsl",
        "composite.wgsl",
        "shadow_depth.wgsl",
        "hemicube.wgsl",
        // The environment behind the scene (render/environment_light/).
        "sky.wgsl",
    ];
    for path in files("shaders", ".wgsl") {
        let text = read(&path);
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
        // The ambient-occlusion passes (pre-pass, SSAO, blur) and an environment's preparation
        // are passes of their own too.
        let allowed = path.parent().is_some_and(|p| {
            p.ends_with("evaluation")
                || p.ends_with("ambient_occlusion")
                || p.ends_with("environment")
        }) || name.is_some_and(|n| own_passes.contains(&n.as_str()))
            // The tone-mapping post pass (its operators, beside it, have none).
            || path.ends_with("tone/pass.wgsl");
        if !allowed {
            for stage in ["@vertex", "@fragment"] {
                assert!(
                    !text.contains(stage),
                    "{} has a {stage} entry point: entry points belong in shaders/evaluation/",
                    path.display()
                );
            }
        }
    }
}

/// Platform differences live behind `src/platform`'s interfaces (a native and a web
/// implementation each): besides them only the entry points ask which target they are built
/// for (the crate's module list, the binary's `main`, the desktop's `app::run`, the page's
/// `web`).
#[test]
fn only_the_platform_and_the_entry_points_ask_which_target_they_are_built_for() {
    let allowed = ["src/lib.rs", "src/main.rs", "src/web.rs", "src/app/mod.rs"];
    let mut asking: Vec<String> = files("src", ".rs")
        .into_iter()
        .filter(|path| read(path).contains("target_arch"))
        .map(|path| {
            let relative = path.strip_prefix(ROOT).expect("under the repository");
            relative.to_string_lossy().replace('\\', "/")
        })
        .filter(|file| !file.starts_with("src/platform/") && !allowed.contains(&file.as_str()))
        .collect();
    asking.sort();
    assert!(
        asking.is_empty(),
        "these files ask which target they are built for; put the difference behind an \
         interface in src/platform (native/ and web/) instead: {asking:?}"
    );
}
