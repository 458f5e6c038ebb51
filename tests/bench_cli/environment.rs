//! `bench --case environment` end to end (issue 24): every model under each environment case,
//! steady frames, and the preparation's rows.

use super::{json, models, rows, shadelab, succeeded, text};

/// The five cases in order, as (scene, point lights, environment, background).
const CASES: [(&str, u64, &str, &str); 5] = [
    ("environment: none, 1 light", 1, "none", "colour"),
    ("environment: lobby, no light", 0, "lobby", "colour"),
    ("environment: lobby + 1 light", 1, "lobby", "colour"),
    (
        "environment: lobby + 1 light, background environment",
        1,
        "lobby",
        "environment",
    ),
    (
        "environment: lobby, no light, sampled specular",
        0,
        "lobby",
        "colour",
    ),
];

#[test]
fn the_environment_case_times_every_model_in_steady_frames_and_each_preparation() {
    let output = shadelab(&[
        "bench",
        "--case",
        "environment",
        "--quick",
        "--size",
        "64x40",
        "--frames",
        "1",
        "--warmup",
        "0",
        "--json",
    ]);
    succeeded(&output);
    let report = json(&output);
    let rows = rows(&report);
    let models = models();
    assert_eq!(rows.len(), CASES.len() * models.len(), "{report:#}");
    let timestamps = report["gpu_time"]["supported"].as_bool() == Some(true);
    for (case, chunk) in rows.chunks(models.len()).enumerate() {
        let (scene, lights, environment, background) = CASES[case];
        let found: Vec<&str> = chunk.iter().filter_map(|r| r["model"].as_str()).collect();
        assert_eq!(found, models, "case {case}: every model and the baseline");
        for r in chunk {
            assert_eq!(r["scene"], scene, "{r}");
            assert_eq!(r["lights"].as_u64(), Some(lights), "{r}");
            assert_eq!(r["environment"], environment, "{r}");
            assert_eq!(r["background"], background, "{r}");
            assert_eq!(
                (r["width"].as_u64(), r["height"].as_u64()),
                (Some(64), Some(40))
            );
            // The warm-up prepared the maps: no measured frame prepares them again.
            assert!(r["passes"]["environment"].is_null(), "{r}");
            assert_eq!(r["gpu_ms"]["scene"].is_number(), timestamps, "{r}");
        }
    }
    assert_eq!(report["objects_created_while_measuring"], 0, "{report:#}");

    let preparation = report["environment_preparation"]
        .as_array()
        .expect("an environment_preparation array");
    let sizes: Vec<(u64, u64)> = preparation
        .iter()
        .map(|p| {
            (
                p["width"].as_u64().unwrap_or(0),
                p["height"].as_u64().unwrap_or(0),
            )
        })
        .collect();
    assert_eq!(sizes, [(256, 128), (512, 256)], "--quick's two sizes");
    for p in preparation {
        let (w, h) = (
            p["width"].as_u64().unwrap_or(0),
            p["height"].as_u64().unwrap_or(0),
        );
        // At least the image itself, w × h Rgba32Float texels.
        assert!(p["map_bytes"].as_u64() > Some(w * h * 16), "{p}");
        assert_eq!(p["preparations"], 2, "{p}");
        if timestamps {
            let times = p["gpu_ms"].as_array().expect("times");
            assert_eq!(times.len(), 2, "{p}");
            assert!(times.iter().all(|t| t.as_f64() > Some(0.0)), "{p}");
            assert!(p["gpu_ms_median"].as_f64() > Some(0.0), "{p}");
            assert!(p["passes"].as_u64() > Some(0), "{p}");
            // A slice a frame, as the window prepares: several frames, each's span within the
            // whole's.
            assert!(p["frames"].as_u64() > Some(1), "{p}");
            let worst = p["slice_gpu_ms_max"].as_f64().unwrap_or(0.0);
            assert!(
                worst > 0.0 && worst < p["gpu_ms_median"].as_f64().unwrap_or(0.0),
                "{p}"
            );
            assert!(p["note"].is_null(), "{p}");
        } else {
            assert!(p["gpu_ms_median"].is_null(), "never a zero: {p}");
            let note = p["note"].as_str().unwrap_or_default();
            assert!(note.contains("not supported"), "{p}");
        }
    }
}

#[test]
fn the_environment_case_checks_its_lights_before_the_gpu() {
    let output = shadelab(&["bench", "--case", "environment", "--lights", "9"]);
    assert_eq!(output.status.code(), Some(2), "{}", text(&output.stderr));
    assert!(
        text(&output.stderr).contains("--lights 9"),
        "{}",
        text(&output.stderr)
    );
}
