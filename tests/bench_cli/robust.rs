//! `bench --repeat` and `--case effects` end to end (issue 25): the shape of what they write,
//! never how fast anything was.

use super::common::fresh_output_dir as out_dir;
use shadelab::scene::PcfKernel;

use super::{check_rows, json, models, rows, shadelab, succeeded, text};

/// A number of a row's JSON, by name.
fn number(r: &serde_json::Value, key: &str) -> Option<f64> {
    r[key].as_f64()
}

/// `bench --repeat 5` (issue 25): each ratio to the floor is the median of 5 blocks' ratios
/// with its 95 % interval, around it; the floor over itself is 1 exactly, with an interval of
/// width 0; the process's CPU time per frame has the same figures; the CSV has the same
/// columns and the table writes "1.00× [1.00, 1.00]".
#[test]
fn repeat_gives_each_ratio_an_interval_and_the_process_cpu_time() {
    let dir = out_dir("bench_repeat");
    let run = |out: &str| {
        let args = [
            "--size", "64x36", "--frames", "2", "--warmup", "0", "--repeat", "5",
        ];
        let output =
            shadelab(&[&["bench", "--case", "sphere-fill", "--out", out], &args[..]].concat());
        succeeded(&output);
        output
    };
    let file = dir.join("repeat.json");
    let output = run(file.to_str().expect("utf-8 path"));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).expect("the JSON")).expect("JSON");
    check_rows(&report, 1);
    assert_eq!(report["repeat"], 5);
    assert_eq!(report["measured_frames"], 2, "per block");
    let timestamps = report["gpu_time"]["supported"].as_bool() == Some(true);
    for r in rows(&report) {
        assert_eq!(r["blocks"], 5, "{r}");
        assert_eq!(r["frames"], 10, "5 blocks of 2: {r}");
        assert!(number(r, "frame_ms_median") > Some(0.0), "{r}");
        let floor = r["model"] == "unlit-baseline";
        for (ratio, timed) in [
            ("ratio_to_unlit", timestamps),
            ("process_cpu_ratio_to_unlit", cfg!(unix)),
        ] {
            let (low, mid, high) = (
                number(r, &format!("{ratio}_low")),
                number(r, ratio),
                number(r, &format!("{ratio}_high")),
            );
            assert_eq!(
                mid.is_some() && low.is_some() && high.is_some(),
                timed,
                "{r}"
            );
            if let (Some(low), Some(mid), Some(high)) = (low, mid, high) {
                assert!(0.0 < low && low <= mid && mid <= high, "{ratio}: {r}");
                if floor {
                    assert_eq!((low, mid, high), (1.0, 1.0, 1.0), "{ratio}: {r}");
                }
            }
        }
        assert_eq!(
            number(r, "process_cpu_ms").is_some_and(|ms| ms > 0.0),
            cfg!(unix),
            "{r}"
        );
    }
    let stdout = text(&output.stdout);
    assert!(stdout.contains("5 blocks of 2 measured frames"), "{stdout}");
    if timestamps {
        let floor = stdout
            .lines()
            .find(|l| l.contains("unlit-baseline"))
            .expect("the floor");
        assert!(floor.contains("1.00× [1.00, 1.00]"), "{stdout}");
        assert!(stdout.contains("  Cheapest first: "), "{stdout}");
    }

    // The CSV: the same figures as columns, every row with a value in each.
    let file = dir.join("repeat.csv");
    run(file.to_str().expect("utf-8 path"));
    let csv = std::fs::read_to_string(&file).expect("the CSV");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 1 + models().len(), "{csv}");
    let header: Vec<&str> = lines[0].split(',').collect();
    let field = |line: &str, column: &str| -> Option<f64> {
        let at = header.iter().position(|h| *h == column);
        let at = at.unwrap_or_else(|| panic!("no {column} column: {}", lines[0]));
        line.split(',').nth(at).and_then(|v| v.parse().ok())
    };
    for line in &lines[1..] {
        assert_eq!(field(line, "blocks"), Some(5.0), "{line}");
        if timestamps {
            let low = field(line, "ratio_to_unlit_low").expect("low");
            let high = field(line, "ratio_to_unlit_high").expect("high");
            let mid = field(line, "ratio_to_unlit").expect("ratio");
            assert!(low <= mid && mid <= high, "{line}");
        }
        if cfg!(unix) {
            assert!(field(line, "process_cpu_ms") > Some(0.0), "{line}");
            let low = field(line, "process_cpu_ratio_to_unlit_low").expect("low");
            let high = field(line, "process_cpu_ratio_to_unlit_high").expect("high");
            assert!(low <= high, "{line}");
        }
    }

    // Fewer than 5 blocks: the median of the blocks' ratios, no interval (null, never 0).
    let output = shadelab(&[
        "bench",
        "--case",
        "sphere-fill",
        "--size",
        "64x36",
        "--frames",
        "1",
        "--warmup",
        "0",
        "--repeat",
        "3",
        "--json",
    ]);
    succeeded(&output);
    let report = json(&output);
    for r in rows(&report) {
        assert_eq!(r["blocks"], 3, "{r}");
        assert!(
            r["ratio_to_unlit_low"].is_null() && r["ratio_to_unlit_high"].is_null(),
            "{r}"
        );
        assert!(r["process_cpu_ratio_to_unlit_low"].is_null(), "{r}");
        assert_eq!(r["ratio_to_unlit"].is_number(), timestamps, "{r}");
    }
}

/// `bench --case effects`: shadows.ron with each effect off in turn, still and orbiting, and a
/// moving light; each row has the passes its settings draw, the CPU time and the frame total.
#[test]
fn the_effects_case_has_a_row_per_effect_still_and_moving() {
    let output = shadelab(&[
        "bench", "--case", "effects", "--size", "64x40", "--frames", "1", "--warmup", "0", "--json",
    ]);
    succeeded(&output);
    let report = json(&output);
    let rows = rows(&report);
    // shadows.ron's own kernel is the hard one: maps with it, SSAO and both, then every other
    // kernel, each still and orbiting.
    let kernels = PcfKernel::ALL.map(PcfKernel::name);
    let mut effects = vec!["none", "maps hard", "ssao", "maps hard + ssao"];
    let others: Vec<String> = kernels
        .iter()
        .filter(|&&k| k != "hard")
        .map(|k| format!("maps {k}"))
        .collect();
    effects.extend(others.iter().map(String::as_str));
    let mut expected: Vec<String> = Vec::new();
    for effect in effects {
        for motion in ["still", "orbit"] {
            expected.push(format!("effects: {effect}, {motion}"));
        }
    }
    expected.push("effects: maps hard + ssao, light moving".into());
    let lit: Vec<&serde_json::Value> = rows.iter().filter(|r| r["model"] == "phong").collect();
    let names: Vec<&str> = lit.iter().filter_map(|r| r["scene"].as_str()).collect();
    assert_eq!(names, expected, "{report:#}");
    assert_eq!(
        rows.len(),
        2 * expected.len(),
        "the floor and the scene's model per case"
    );
    let timestamps = report["gpu_time"]["supported"].as_bool() == Some(true);
    for r in lit {
        let scene = r["scene"].as_str().unwrap_or_default();
        let (maps, ssao) = (scene.contains("maps"), scene.contains("ssao"));
        assert_eq!(
            (r["width"].as_u64(), r["height"].as_u64()),
            (Some(64), Some(40))
        );
        assert_eq!(
            r["shadow_technique"],
            if maps { "map" } else { "off" },
            "{r}"
        );
        assert_eq!(r["ao_technique"], if ssao { "ssao" } else { "off" }, "{r}");
        // With maps, how many depth passes run is the renderer's to say (a cache skips some).
        if !maps {
            assert!(r["passes"]["shadow"].is_null(), "{r}");
        }
        // SSAO reads the camera and the objects, not the lights: only an orbiting camera
        // runs it in every frame; still and moving-light frames keep the occlusion of the
        // case's first frames and report no SSAO time, never 0.
        let ssao_runs = ssao && scene.ends_with("orbit");
        assert_eq!(r["passes"]["ssao"].is_number(), ssao_runs, "{r}");
        assert_eq!(r["gpu_ms"]["scene"].is_number(), timestamps, "{r}");
        assert_eq!(
            r["gpu_ms"]["ssao"].is_number(),
            ssao_runs && timestamps,
            "{r}"
        );
        assert!(number(r, "frame_ms_median") > Some(0.0), "{r}");
        assert_eq!(number(r, "process_cpu_ms").is_some(), cfg!(unix), "{r}");
    }
    assert_eq!(report["objects_created_while_measuring"], 0, "{report:#}");
}
