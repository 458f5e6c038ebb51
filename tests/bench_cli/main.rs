//! `shadelab bench` end to end, as a person runs it. No assertion here is about speed.

#[path = "../common/mod.rs"]
mod common;
/// `--case environment` (issue 24).
mod environment;
/// `--repeat`'s intervals and CPU time, and `--case effects` (issue 25).
mod robust;

use std::process::{Command, Output};

use shadelab::shading::{Evaluation, ShadingModel};

/// Each case's rows, in order: the unlit baseline, then every shading model.
fn models() -> Vec<&'static str> {
    std::iter::once("unlit-baseline")
        .chain(ShadingModel::ALL.map(ShadingModel::name))
        .collect()
}

use common::{fresh_output_dir as out_dir, run_shadelab as shadelab};

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn succeeded(output: &Output) {
    assert!(
        output.status.success(),
        "bench failed ({:?}): {}",
        output.status,
        text(&output.stderr)
    );
}

fn json(output: &Output) -> serde_json::Value {
    serde_json::from_slice(&output.stdout)
        .unwrap_or_else(|e| panic!("stdout is not JSON ({e}): {}", text(&output.stdout)))
}

fn rows(report: &serde_json::Value) -> &Vec<serde_json::Value> {
    report["rows"].as_array().expect("a rows array")
}

/// What the cases on assets/scenes/shadows.ron time, in order.
const SHADOW_CASE_MODELS: [&str; 3] = ["unlit-baseline", "phong", "gouraud"];
/// `--quick`'s shadows.ron cases, appended to its sphere cases.
const QUICK_SHADOW_CASES: usize = 3;

/// Every case has exactly one row per model and the baseline (the shadows.ron cases: per
/// [`SHADOW_CASE_MODELS`]), with what was measured.
fn check_rows(report: &serde_json::Value, cases: usize) {
    check_cases(report, cases, 0);
}

/// `cases` cases timing every model, then `shadow_cases` on shadows.ron.
fn check_cases(report: &serde_json::Value, cases: usize, shadow_cases: usize) {
    let rows = rows(report);
    assert_eq!(
        rows.len(),
        cases * models().len() + shadow_cases * SHADOW_CASE_MODELS.len(),
        "{report:#}"
    );
    let timestamps = report["gpu_time"]["supported"].as_bool().expect("gpu_time");
    let statistics = report["pipeline_statistics"]["supported"]
        .as_bool()
        .expect("pipeline_statistics");
    for case in 0..cases + shadow_cases {
        let shadows = case >= cases;
        let expected: Vec<&str> = if shadows {
            SHADOW_CASE_MODELS.to_vec()
        } else {
            models()
        };
        let of_case: Vec<&serde_json::Value> = rows
            .iter()
            .filter(|r| r["case"].as_u64() == Some(case as u64))
            .collect();
        let models: Vec<&str> = of_case
            .iter()
            .map(|r| r["model"].as_str().expect("model"))
            .collect();
        assert_eq!(models, expected, "case {case}");
        for r in &of_case {
            assert!(r["wall_ms_median"].as_f64().expect("wall") > 0.0, "{r}");
            assert!(r["cpu_ms_median"].as_f64().expect("cpu") > 0.0, "{r}");
            assert!(r["width"].as_u64().expect("width") > 0);
            // Measured values are numbers; unmeasurable ones are null, never 0.
            assert_eq!(r["gpu_ms"]["scene"].is_number(), timestamps, "{r}");
            assert_eq!(r["passes"]["scene"], 1, "{r}");
            assert_eq!(r["ratio_to_unlit"].is_number(), timestamps, "{r}");
            assert_eq!(r["vertex_invocations"].is_number(), statistics, "{r}");
            assert_eq!(r["fragment_invocations"].is_number(), statistics, "{r}");
            if timestamps {
                assert!(r["gpu_ms"]["scene"].as_f64().expect("gpu") > 0.0, "{r}");
                assert!(
                    r["gpu_ms_p95"]["scene"].as_f64() >= r["gpu_ms"]["scene"].as_f64(),
                    "{r}"
                );
            }
        }
        if timestamps {
            assert_eq!(of_case[0]["ratio_to_unlit"].as_f64(), Some(1.0));
        }
        // shadows.ron's scene pass also draws its light markers: not its objects' triangles.
        if statistics && !shadows {
            // Same triangles in every mode; per-face models (Flat) draw three vertices of their
            // own per triangle, the others share the baseline's indexed vertices.
            let tris = of_case[0]["triangles"].as_u64();
            let shared = of_case[0]["vertex_invocations"].as_u64();
            for r in &of_case {
                assert_eq!(r["clipper_invocations"].as_u64(), tris, "{r}");
                let per_face = ShadingModel::ALL
                    .iter()
                    .any(|m| r["model"] == m.name() && m.evaluation() == Evaluation::PerFace);
                let expected = if per_face {
                    tris.map(|t| 3 * t)
                } else {
                    shared
                };
                assert_eq!(r["vertex_invocations"].as_u64(), expected, "{r}");
            }
        }
    }
    assert_eq!(report["objects_created_while_measuring"].as_u64(), Some(0));
}

#[test]
fn quick_json_has_a_row_per_model_and_case() {
    let output = shadelab(&["bench", "--quick", "--json"]);
    succeeded(&output);
    let report = json(&output);
    assert!(
        report["adapter"].as_str().is_some_and(|a| !a.is_empty()),
        "{report:#}"
    );
    assert!(report["backend"].as_str().is_some());
    // The quick sweep: 3 sphere details × 1 size × 2 light counts, then shadows.ron's cases.
    check_cases(&report, 6, QUICK_SHADOW_CASES);
    let lights: Vec<u64> = rows(&report)
        .iter()
        .filter_map(|r| r["lights"].as_u64())
        .collect();
    assert!(lights.contains(&1) && lights.contains(&8));
}

#[test]
fn the_table_names_the_adapter_and_csv_goes_to_a_file() {
    let dir = out_dir("bench_csv");
    let csv = dir.join("bench.csv");
    let output = shadelab(&[
        "bench",
        "--quick",
        "--frames",
        "2",
        "--warmup",
        "0",
        "--size",
        "64x36",
        "--out",
        csv.to_str().expect("utf-8 path"),
    ]);
    succeeded(&output);
    let stdout = text(&output.stdout);
    let first = stdout.lines().next().unwrap_or_default();
    assert!(
        first.starts_with("shadelab bench on ") && first.contains("backend"),
        "{stdout}"
    );
    for model in models() {
        assert!(stdout.contains(model), "{model} missing:\n{stdout}");
    }
    assert!(stdout.contains("64×36"), "{stdout}");
    let written = std::fs::read_to_string(&csv).expect("the CSV file");
    let lines: Vec<&str> = written.lines().collect();
    assert!(lines[0].starts_with("case,scene,vertices,triangles,width,height,lights,model,"));
    assert_eq!(
        lines.len(),
        1 + 6 * models().len() + QUICK_SHADOW_CASES * SHADOW_CASE_MODELS.len(),
        "{written}"
    );
    assert!(
        lines[1..].iter().all(|l| l.contains(",64,36,")),
        "{written}"
    );
}

/// `bench --quick --json` times the shadow and AO passes on their own: per shadows.ron case,
/// the settings it was drawn with, the depth passes and their GPU time, and the SSAO passes'
/// GPU time; null where a pass did not run or cannot be timed, never 0. The cases' camera and
/// lights stand still, so their shadow maps are drawn once, in a warm-up frame, and the
/// measured frames skip them (issue 25): no shadow passes, no shadow time.
#[test]
fn quick_json_times_the_shadow_and_ao_passes() {
    let output = shadelab(&[
        "bench", "--quick", "--json", "--frames", "2", "--warmup", "1", "--size", "320x180",
    ]);
    succeeded(&output);
    let report = json(&output);
    check_cases(&report, 6, QUICK_SHADOW_CASES);
    let timestamps = report["gpu_time"]["supported"].as_bool().expect("gpu_time");
    let of = |scene: &str| -> Vec<&serde_json::Value> {
        let found: Vec<_> = rows(&report)
            .iter()
            .filter(|r| r["scene"] == scene)
            .collect();
        assert_eq!(found.len(), SHADOW_CASE_MODELS.len(), "{scene}: {report:#}");
        found
    };
    for r in of("shadows.ron off") {
        assert_eq!(r["shadow_technique"], "off", "{r}");
        assert_eq!(r["ao_technique"], "off", "{r}");
        assert!(r["shadow_resolution"].is_null(), "{r}");
        assert!(r["shadow_kernel"].is_null(), "{r}");
        // No depth pass and no SSAO pass ran: no spans of theirs, so no times, never 0.
        assert!(r["passes"]["shadow"].is_null(), "{r}");
        assert!(r["gpu_ms"]["shadow"].is_null(), "{r}");
        assert!(r["gpu_ms"]["ssao"].is_null(), "{r}");
    }
    for r in of("shadows.ron map 1024 hard") {
        assert_eq!(r["shadow_technique"], "map", "{r}");
        assert_eq!(r["shadow_resolution"], 1024, "{r}");
        assert_eq!(r["shadow_kernel"], "hard", "{r}");
        assert_eq!(r["ao_technique"], "off", "{r}");
        // Nothing moves, but the shadow case draws every layer again each frame so that its
        // rows time the maps (a still window keeps them, issue 25): the point light's six
        // faces, the directional light's and the spot's, every model (the unlit baseline's
        // frames too: the maps are the frame's, not the model's).
        assert_eq!(r["passes"]["shadow"].as_u64(), Some(8), "{r}");
        assert_eq!(r["gpu_ms"]["shadow"].is_number(), timestamps, "{r}");
        assert!(r["gpu_ms"]["ssao"].is_null(), "{r}");
    }
    for r in of("shadows.ron map 2048 5x5 ssao") {
        assert_eq!(r["shadow_resolution"], 2048, "{r}");
        assert_eq!(r["shadow_kernel"], "5x5", "{r}");
        assert_eq!(r["ao_technique"], "ssao", "{r}");
        assert_eq!(r["passes"]["shadow"].as_u64(), Some(8), "{r}");
        assert_eq!(r["gpu_ms"]["shadow"].is_number(), timestamps, "{r}");
        // The unlit baseline never runs AO; the lit models do, at half resolution (the
        // default) in four passes: the half-size pre-pass, SSAO, the blur across and down (the
        // upsample is the lit pass's own AO read); timed where the device has timestamps.
        let lit = r["model"] != "unlit-baseline";
        assert_eq!(r["passes"]["ssao"].as_u64(), lit.then_some(4), "{r}");
        assert_eq!(r["gpu_ms"]["ssao"].is_number(), timestamps && lit, "{r}");
        if timestamps && lit {
            assert!(r["gpu_ms"]["ssao"].as_f64() > Some(0.0), "{r}");
        }
    }
    // The sphere cases have neither.
    for r in rows(&report)
        .iter()
        .filter(|r| r["scene"].as_str().is_some_and(|s| s.starts_with("sphere")))
    {
        assert!(r["passes"]["shadow"].is_null(), "{r}");
        assert!(r["gpu_ms"]["shadow"].is_null(), "{r}");
        assert!(r["gpu_ms"]["ssao"].is_null(), "{r}");
    }
}

#[test]
fn a_scene_file_is_measured_with_every_model() {
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenes/gouraud-vs-phong.ron"
    );
    let output = shadelab(&[
        "bench", "--scene", scene, "--size", "160x90", "--frames", "3", "--warmup", "1", "--json",
    ]);
    succeeded(&output);
    let report = json(&output);
    check_rows(&report, 1);
    let first = &rows(&report)[0];
    assert_eq!(first["scene"], "gouraud-vs-phong.ron");
    assert_eq!(first["lights"], 1);
    // Two spheres: 12×6 and 96×48 segments.
    assert_eq!(first["vertices"], 13 * 7 + 97 * 49);
    assert_eq!(report["measured_frames"], 3);
}

#[test]
fn bad_arguments_are_named_with_exit_code_2() {
    let dir = out_dir("bench_bad");
    let missing_dir = dir.join("no/such/dir/out.json");
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenes/gouraud-vs-phong.ron"
    );
    let cases: [(&[&str], &str); 13] = [
        (&["bench", "--repeat", "0"], "--repeat 0"),
        (&["bench", "--repeat", "101"], "--repeat 101"),
        (
            &["bench", "--case", "effects", "--lights", "2"],
            "the effects case uses assets/scenes/shadows.ron",
        ),
        (&["bench", "--frames", "0"], "--frames 0"),
        // Issue 22: --lights beside --scene was silently ignored.
        (
            &["bench", "--scene", scene, "--lights", "4"],
            "--lights is for --case sphere-fill: --scene measures the file's own lights",
        ),
        (
            &["bench", "--scene", scene, "--detail", "16"],
            "--detail is for --case",
        ),
        (
            &["bench", "--case", "radiosity", "--size", "64x64"],
            "--case radiosity times shots",
        ),
        (
            &["bench", "--case", "radiosity", "--frames", "0"],
            "--frames 0",
        ),
        (&["bench", "--warmup", "100000"], "--warmup 100000"),
        (&["bench", "--size", "0x5"], "0x5"),
        (&["bench", "--out", "results.txt"], "results.txt"),
        (
            &["bench", "--scene", "no-such-scene.ron"],
            "no-such-scene.ron",
        ),
        (
            &[
                "bench",
                "--json",
                "--out",
                missing_dir.to_str().expect("utf-8"),
            ],
            "does not exist",
        ),
    ];
    for (args, named) in cases {
        let output = shadelab(args);
        assert_eq!(
            output.status.code(),
            Some(2),
            "{args:?}: {}",
            text(&output.stderr)
        );
        let stderr = text(&output.stderr);
        let message: Vec<&str> = stderr
            .lines()
            .filter(|l| l.starts_with("shadelab: error:"))
            .collect();
        assert_eq!(message.len(), 1, "{args:?}: {stderr}");
        assert!(message[0].contains(named), "{args:?}: {stderr}");
        assert!(output.stdout.is_empty(), "{args:?}");
    }
    // --json and --csv together is clap's own usage error, also exit code 2.
    let output = shadelab(&["bench", "--json", "--csv"]);
    assert_eq!(output.status.code(), Some(2));
}

#[test]
fn no_gpu_adapter_is_a_clear_failure() {
    let output = Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args(["bench", "--quick"])
        .env("WGPU_ADAPTER_NAME", "no adapter is called this")
        .output()
        .expect("run shadelab");
    assert!(!output.status.success());
    assert_ne!(output.status.code(), Some(2), "not a usage error");
    let stderr = text(&output.stderr);
    assert!(stderr.contains("no GPU adapter found"), "{stderr}");
    assert!(output.stdout.is_empty());
}

#[test]
fn the_sphere_fill_case_measures_each_kind_of_pipeline_in_one_run() {
    let output = shadelab(&[
        "bench",
        "--case",
        "sphere-fill",
        "--lights",
        "8",
        "--size",
        "64x36",
        "--frames",
        "1",
        "--warmup",
        "0",
        "--specialise",
        "generic,constants",
        "--json",
    ]);
    succeeded(&output);
    let report = json(&output);
    check_rows(&report, 2);
    assert_eq!(report["objects_created_while_measuring"], 0, "{report:#}");
    for (case, pipelines) in [(0, "generic"), (1, "constants")] {
        for r in rows(&report).iter().filter(|r| r["case"] == case) {
            assert_eq!(r["pipelines"], pipelines, "{r}");
            assert_eq!(r["lights"], 8, "{r}");
            assert_eq!(r["scene"], "sphere-fill", "{r}");
            assert_eq!(r["vertices"], 65 * 65, "a 64×64 sphere: {r}");
        }
    }
    // An unknown case or kind of pipeline is refused before the GPU is touched.
    let bad = shadelab(&["bench", "--case", "sphere-fill", "--specialise", "fast"]);
    assert_eq!(bad.status.code(), Some(2), "{}", text(&bad.stderr));
    assert!(
        text(&bad.stderr).contains("'fast'"),
        "{}",
        text(&bad.stderr)
    );
}

/// `bench --case radiosity --quick`: a row per patch count and method, each with its shots
/// timed, and a GPU time for the hemicube only (where the adapter has timestamps).
#[test]
fn the_radiosity_case_times_shots_by_patch_count_and_method() {
    let output = shadelab(&["bench", "--case", "radiosity", "--quick", "--json"]);
    succeeded(&output);
    let report = json(&output);
    let rows = rows(&report);
    let found: Vec<(u64, &str)> = rows
        .iter()
        .map(|r| {
            (
                r["patches"].as_u64().unwrap_or(0),
                r["method"].as_str().unwrap_or(""),
            )
        })
        .collect();
    // The Cornell box as it ships has 916 patches; ×0.5 halves every subdivision: 229.
    assert_eq!(
        found,
        [
            (229, "hemicube"),
            (229, "raycast"),
            (916, "hemicube"),
            (916, "raycast")
        ],
        "{report:#}"
    );
    let timestamps = report["gpu_time"]["supported"].as_bool();
    for r in rows {
        assert_eq!(r["shots"], report["measured_shots"], "{r}");
        assert!(
            r["shot_ms_median"].as_f64().is_some_and(|ms| ms > 0.0),
            "{r}"
        );
        let gpu = r["shot_gpu_ms_median"].as_f64();
        if r["method"] == "raycast" {
            assert!(gpu.is_none(), "the ray caster uses no GPU: {r}");
        } else {
            assert_eq!(gpu.is_some(), timestamps == Some(true), "{r}");
        }
        let unshot = r["unshot_fraction"].as_f64().unwrap_or(1.0);
        assert!(unshot < 1.0, "the lamp has shot: {r}");
    }
}
