//! What a frame costs, for the status bar: "GPU frame 400 ms: ssao 61 %, shadow 20 %, scene
//! 19 %". On a software adapter a frame of `shadows.ron` takes hundreds of milliseconds, and
//! this says which pass to turn down without opening the plot. It is the latest measured
//! frame's, not the time between frames, which an idle window stretches to seconds.

use super::frame_history::FrameHistory;

/// The GPU's whole frame and each pass's share of it, largest first.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameCosts {
    pub total_ms: f32,
    /// Each span's name and percentage of the whole.
    pub shares: Vec<(&'static str, f32)>,
    /// Spans the frame skipped (their earlier result held): no share, named after the shares.
    pub skipped: Vec<&'static str>,
}

impl FrameCosts {
    /// The latest measured frame's costs; `None` before one, or where its spans were not
    /// all timed (no timestamps on this device).
    pub fn of(history: &FrameHistory) -> Option<Self> {
        let sample = history.latest_measured()?;
        let total_ms = sample.gpu.total_ms().filter(|&t| t > 0.0)?;
        let mut shares: Vec<(&'static str, f32)> = sample
            .gpu
            .iter()
            .filter_map(|(name, ms)| Some((name, 100.0 * ms? / total_ms)))
            .collect();
        shares.sort_by(|a, b| b.1.total_cmp(&a.1));
        let skipped = sample.gpu.skipped().iter().map(|&(name, _)| name).collect();
        Some(Self {
            total_ms,
            shares,
            skipped,
        })
    }

    /// "GPU frame 400 ms: ssao 61 %, shadow 20 %, scene 19 %"; one pass alone is not split; a
    /// skipped pass follows as "(shadow skipped)".
    pub fn line(&self) -> String {
        let mut line = format!("GPU frame {}", milliseconds(self.total_ms));
        if self.shares.len() >= 2 {
            let shares: Vec<String> = self
                .shares
                .iter()
                .map(|(name, percent)| format!("{name} {percent:.0} %"))
                .collect();
            line = format!("{line}: {}", shares.join(", "));
        }
        if !self.skipped.is_empty() {
            line = format!("{line} ({} skipped)", self.skipped.join(", "));
        }
        line
    }
}

/// "420 ms", "16.7 ms", "0.85 ms": three significant places at most.
fn milliseconds(ms: f32) -> String {
    if ms >= 100.0 {
        format!("{ms:.0} ms")
    } else if ms >= 10.0 {
        format!("{ms:.1} ms")
    } else {
        format!("{ms:.2} ms")
    }
}

/// The status bar's part: the line, with what it means on hover; nothing before a frame.
pub fn status(ui: &mut egui::Ui, history: &FrameHistory) {
    let Some(costs) = FrameCosts::of(history) else {
        return;
    };
    ui.separator();
    ui.label(costs.line()).on_hover_text(
        "The latest measured frame's GPU time and each pass's share of it. Turn down the largest (a shadow map's \
         resolution, SSAO's samples) to speed the view up. A skipped pass did not run: what it drew before \
         still holds (the shadow maps while nothing moves).",
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::frame_history::{FrameSample, SpanTimes};

    fn sample(time: f64, cpu_ms: f32, spans: &[(&'static str, Option<f32>)]) -> FrameSample {
        let mut gpu = SpanTimes::default();
        for &(name, ms) in spans {
            gpu.push(name, ms);
        }
        FrameSample { time, cpu_ms, gpu }
    }

    #[test]
    fn shares_are_of_the_latest_measured_frame_largest_first() {
        let mut history = FrameHistory::default();
        history.push(sample(1.0, 400.0, &[("scene", Some(100.0))]));
        history.push(sample(
            1.4,
            420.0,
            &[
                ("shadow", Some(80.0)),
                ("ssao", Some(244.0)),
                ("scene", Some(76.0)),
            ],
        ));
        // Its measurement has not arrived: the shares stay the last measured frame's.
        history.push(sample(1.8, 5000.0, &[]));
        let costs = FrameCosts::of(&history).expect("a measured frame");
        assert_eq!(costs.total_ms, 400.0);
        // 244 / 400 = 61 %, 80 / 400 = 20 %, 76 / 400 = 19 %.
        assert_eq!(
            costs.line(),
            "GPU frame 400 ms: ssao 61 %, shadow 20 %, scene 19 %"
        );
    }

    /// A still frame's shadow maps are skipped: they take no share of the frame.
    #[test]
    fn a_skipped_pass_claims_no_share() {
        let mut history = FrameHistory::default();
        let mut still = sample(1.0, 300.0, &[("ssao", Some(150.0)), ("scene", Some(50.0))]);
        still.gpu.skip("shadow", "nothing moved");
        history.push(still);
        let costs = FrameCosts::of(&history).expect("a measured frame");
        assert_eq!(costs.total_ms, 200.0);
        assert!(costs.shares.iter().all(|(name, _)| *name != "shadow"));
        assert_eq!(
            costs.line(),
            "GPU frame 200 ms: ssao 75 %, scene 25 % (shadow skipped)"
        );
    }

    #[test]
    fn one_pass_is_not_split_and_untimed_frames_say_nothing() {
        let mut history = FrameHistory::default();
        assert_eq!(FrameCosts::of(&history), None);
        history.push(sample(1.0, 16.7, &[("scene", Some(2.5))]));
        assert_eq!(
            FrameCosts::of(&history).map(|c| c.line()),
            Some("GPU frame 2.50 ms".to_owned())
        );
        history.push(sample(1.1, 16.7, &[("shadow", Some(1.0)), ("scene", None)]));
        assert_eq!(FrameCosts::of(&history), None, "a pass not timed: no whole");
    }
}
