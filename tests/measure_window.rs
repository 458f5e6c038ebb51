//! The Measure window's words: a ranking that orders two models only where their intervals
//! separate and says so plainly where they overlap, and each model's cost over the floor with
//! its interval (never "1.00×?").

mod common;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shadelab::app::ShadelabApp;
use shadelab::shading::ShadingModel;

/// Opens the window and times `frames` frames per model to the end.
fn time_models(frames: u32) -> Harness<'static, ShadelabApp> {
    let mut harness = common::explorer::measuring_explorer();
    harness.render().expect("render the viewport once");
    harness.get_by_label("measure").click();
    harness.run_steps(2);
    harness.state_mut().measure_mut().frames = frames;
    harness.get_by_label("Time models").click();
    harness.step();
    let mut steps = 0;
    while harness.state().measure().is_running() {
        assert!(steps < 2000, "the timing did not finish");
        harness.step();
        steps += 1;
    }
    harness.run_steps(2);
    harness
}

#[test]
fn the_window_ranks_only_separate_intervals_and_says_which_overlap() {
    let harness = time_models(15);
    let measure = harness.state().measure();
    let report = measure.result().expect("a result");
    if !report.gpu_time.supported {
        eprintln!("skipped: this adapter has no timestamp queries");
        return;
    }
    // 15 frames are 5 blocks of 3: every model has an interval.
    let mut estimates: Vec<(&str, _)> = measure
        .estimates()
        .iter()
        .map(|(mode, e)| (mode.label(), e.expect("an estimate from 5 blocks")))
        .collect();
    assert_eq!(estimates.len(), ShadingModel::ALL.len());
    harness.get_by_label_contains("Cheapest first: ");
    // Neighbours by cost whose intervals overlap form runs, each named in one sentence as
    // not ranked; a model whose interval is apart from both neighbours' is in none.
    estimates.sort_by(|a, b| a.1.ratio.total_cmp(&b.1.ratio));
    let mut runs: Vec<Vec<&str>> = vec![vec![estimates[0].0]];
    for pair in estimates.windows(2) {
        let ((_, ea), (b, eb)) = (pair[0], pair[1]);
        if ea.high >= eb.low {
            runs.last_mut().expect("a run").push(b);
        } else {
            runs.push(vec![b]);
        }
    }
    let mut sentences = 0;
    for run in runs.iter().filter(|r| r.len() > 1) {
        let (last, rest) = run.split_last().expect("two or more");
        let sentence = if rest.len() == 1 {
            format!(
                "{} and {last}: within each other's spread, not ranked.",
                rest[0]
            )
        } else {
            format!(
                "{} and {last}: each within the next one's spread, not ranked.",
                rest.join(", ")
            )
        };
        harness.get_by_label(&sentence);
        sentences += 1;
    }
    assert_eq!(
        harness
            .query_all_by_label_contains("spread, not ranked.")
            .count(),
        sentences
    );
    for (name, e) in &estimates {
        assert!(e.low <= e.ratio && e.ratio <= e.high, "{name}: {e:?}");
        // The bench's table writes the same words: "2.13× [2.05, 2.21]".
        let cell = format!("{:.2}× [{:.2}, {:.2}]", e.ratio, e.low, e.high);
        assert!(
            harness.query_all_by_label(&cell).count() >= 1,
            "{name}: no cell {cell}"
        );
    }
    harness.get_by_label("1× (the floor)");
    assert!(harness.query_by_label_contains("×?").is_none());
    assert!(harness.query_by_label_contains("oo noisy").is_none());
}

#[test]
fn too_few_frames_say_so_in_words() {
    let harness = time_models(4);
    if !harness
        .state()
        .measure()
        .result()
        .expect("a result")
        .gpu_time
        .supported
    {
        eprintln!("skipped: this adapter has no timestamp queries");
        return;
    }
    // 4 frames are one block: no interval, no rank, and the window says what would do.
    assert!(
        harness
            .state()
            .measure()
            .estimates()
            .iter()
            .all(|(_, e)| e.is_none())
    );
    harness.get_by_label_contains("Too few timed blocks to rank");
    harness.get_by_label_contains("15 frames per model or more");
    assert!(harness.query_by_label_contains("Cheapest first").is_none());
    assert!(
        harness
            .query_all_by_label_contains("no interval (too few blocks)")
            .count()
            >= ShadingModel::ALL.len()
    );
}
