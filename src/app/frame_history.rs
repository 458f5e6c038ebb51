//! The last few seconds of frame times, for the plot. Bounded in time and in count. Each
//! sample holds whatever GPU spans its frame recorded, by name, so a new timed pass shows up
//! here with no change.

use std::collections::VecDeque;

use crate::measure::merge_in_order;
use crate::render::{GpuSpan, PassMeasurement};

/// Seconds of history kept.
pub const HISTORY_SECONDS: f64 = 10.0;
/// Upper bound on samples, whatever the frame rate.
pub const MAX_SAMPLES: usize = 20_000;
const MAX_MARKERS: usize = 64;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameSample {
    /// Seconds since the app started.
    pub time: f64,
    /// CPU time between this frame and the last, ms.
    pub cpu_ms: f32,
    /// The GPU spans of the viewport's latest measured frame, if one arrived for this frame.
    pub gpu: SpanTimes,
}

/// GPU spans one frame sample keeps; a frame's further spans are left out of the plot.
pub const MAX_SPANS: usize = 8;
/// Skipped spans one frame sample keeps.
pub const MAX_SKIPPED: usize = 4;

/// The GPU time of each span of one measured viewport frame, by name, in recording order;
/// empty when no measurement arrived. Fixed-size, so the bounded history allocates nothing
/// per frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpanTimes {
    names: [&'static str; MAX_SPANS],
    /// `None`: the span ran but was not timed (no timestamps on this device).
    ms: [Option<f32>; MAX_SPANS],
    len: usize,
    /// More than [`MAX_SPANS`] spans ran: the kept ones are not the whole frame.
    truncated: bool,
    /// Spans whose passes the frame skipped (their earlier result held), with why: neither
    /// a time nor a share of the frame.
    skipped: [(&'static str, &'static str); MAX_SKIPPED],
    skipped_len: usize,
}

impl SpanTimes {
    /// The spans of a measured frame.
    pub fn of(spans: &[GpuSpan]) -> Self {
        let mut times = Self::default();
        for span in spans {
            times.push(span.name, span.time.ms().map(|ms| ms as f32));
        }
        times
    }

    /// A measured frame's spans and the ones it skipped.
    pub fn of_measurement(measurement: &PassMeasurement) -> Self {
        let mut times = Self::of(&measurement.spans);
        for skipped in &measurement.skipped {
            times.skip(skipped.name, skipped.reason);
        }
        times
    }

    /// Span `name`'s passes were skipped this frame, for `reason`.
    pub fn skip(&mut self, name: &'static str, reason: &'static str) {
        if self.skipped_len < MAX_SKIPPED && self.skipped_reason(name).is_none() {
            self.skipped[self.skipped_len] = (name, reason);
            self.skipped_len += 1;
        }
    }

    /// The spans skipped this frame, with why.
    pub fn skipped(&self) -> &[(&'static str, &'static str)] {
        &self.skipped[..self.skipped_len]
    }

    /// Why span `name` was skipped this frame; `None` where it ran or stopped.
    pub fn skipped_reason(&self, name: &str) -> Option<&'static str> {
        self.skipped()
            .iter()
            .find(|(n, _)| *n == name)
            .map(|&(_, reason)| reason)
    }

    pub fn push(&mut self, name: &'static str, ms: Option<f32>) {
        if self.len == MAX_SPANS {
            self.truncated = true;
            return;
        }
        self.names[self.len] = name;
        self.ms[self.len] = ms.filter(|m| m.is_finite());
        self.len += 1;
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn names(&self) -> &[&'static str] {
        &self.names[..self.len]
    }

    /// Each span's name and time, in order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, Option<f32>)> + '_ {
        self.names()
            .iter()
            .copied()
            .zip(self.ms[..self.len].iter().copied())
    }

    /// Span `name`'s time; `None` when it did not run or was not timed.
    pub fn get(&self, name: &str) -> Option<f32> {
        self.iter().find(|(n, _)| *n == name).and_then(|(_, ms)| ms)
    }

    /// The whole frame's GPU time: every span timed and kept; `None` otherwise (never a
    /// partial sum).
    pub fn total_ms(&self) -> Option<f32> {
        if self.is_empty() || self.truncated {
            return None;
        }
        self.iter().map(|(_, ms)| ms).sum()
    }
}

/// One point of each stacked line of the plot: line k is the sum of the spans `names[..=k]`.
/// A span that did not run in this frame adds nothing (its line lies on the one below); one
/// the frame skipped has no point (its line is absent there, not drawn as costing nothing);
/// from a span that ran untimed on, the frame has no points (a sum without it would be wrong).
pub fn stacked(sample: &FrameSample, names: &[&'static str]) -> Vec<Option<f64>> {
    let mut sum = Some(0.0);
    let levels = names.iter().map(|name| {
        sum = match sample.gpu.iter().find(|(n, _)| n == name) {
            None => sum,
            Some((_, ms)) => sum.zip(ms).map(|(s, ms)| s + f64::from(ms)),
        };
        sum.filter(|_| sample.gpu.skipped_reason(name).is_none())
    });
    // A frame without any timed span has no GPU point at all.
    let any_timed = sample.gpu.iter().any(|(_, ms)| ms.is_some());
    levels.map(|level| level.filter(|_| any_timed)).collect()
}

/// One line of the frame-time plot: span `name` stacked on the spans before it.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub name: &'static str,
    /// (seconds before `now`, ms).
    pub points: Vec<[f64; 2]>,
}

/// A moment worth marking on the plot, e.g. "→ Gouraud".
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    pub time: f64,
    pub label: String,
}

#[derive(Clone, Debug, Default)]
pub struct FrameHistory {
    samples: VecDeque<FrameSample>,
    markers: VecDeque<Marker>,
}

impl FrameHistory {
    pub fn push(&mut self, sample: FrameSample) {
        self.samples.push_back(sample);
        while self.samples.len() > MAX_SAMPLES
            || self
                .samples
                .front()
                .is_some_and(|s| sample.time - s.time > HISTORY_SECONDS)
        {
            self.samples.pop_front();
        }
        while self
            .markers
            .front()
            .is_some_and(|m| sample.time - m.time > HISTORY_SECONDS)
        {
            self.markers.pop_front();
        }
    }

    pub fn mark(&mut self, time: f64, label: impl Into<String>) {
        if self.markers.len() >= MAX_MARKERS {
            self.markers.pop_front();
        }
        self.markers.push_back(Marker {
            time,
            label: label.into(),
        });
    }

    pub fn samples(&self) -> impl Iterator<Item = &FrameSample> {
        self.samples.iter()
    }

    pub fn markers(&self) -> impl Iterator<Item = &Marker> {
        self.markers.iter()
    }

    pub fn len(&self) -> usize {
        self.samples.len()
    }

    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// Current, mean and 1%-worst CPU frame time, ms.
    pub fn cpu_stats(&self) -> Option<Stats> {
        Stats::of(self.samples.iter().map(|s| s.cpu_ms))
    }

    /// The whole GPU frame (every span together), where it was timed.
    pub fn gpu_stats(&self) -> Option<Stats> {
        Stats::of(self.samples.iter().filter_map(|s| s.gpu.total_ms()))
    }

    /// Span `name`'s GPU time, where it ran and was timed.
    pub fn span_stats(&self, name: &str) -> Option<Stats> {
        Stats::of(self.samples.iter().filter_map(|s| s.gpu.get(name)))
    }

    /// The latest frame whose GPU measurement arrived: what "now" is for the spans. A frame
    /// whose measurement has not come back (they arrive a frame or two late) is skipped.
    pub fn latest_measured(&self) -> Option<&FrameSample> {
        self.samples.iter().rev().find(|s| !s.gpu.is_empty())
    }

    /// Whether span `name` ran in the latest measured frame. A pass that stopped (shadows or
    /// SSAO turned off, another scene opened) is not current, though the history still
    /// holds its older times.
    pub fn span_is_current(&self, name: &str) -> bool {
        self.latest_measured()
            .is_some_and(|s| s.gpu.names().contains(&name))
    }

    /// Why span `name` was skipped in the latest measured frame (its earlier result held),
    /// if it was.
    pub fn span_skipped(&self, name: &str) -> Option<&'static str> {
        self.latest_measured()?.gpu.skipped_reason(name)
    }

    /// The spans the latest measured frame skipped, with why.
    pub fn skipped_now(&self) -> &[(&'static str, &'static str)] {
        self.latest_measured().map_or(&[], |s| s.gpu.skipped())
    }

    /// Every span the history's frames recorded, in recording order.
    pub fn span_names(&self) -> Vec<&'static str> {
        let mut names = Vec::new();
        let mut last: &[&'static str] = &[];
        for sample in &self.samples {
            // Frames mostly repeat the last one's spans: only a change can add a name.
            if sample.gpu.names() != last {
                last = sample.gpu.names();
                merge_in_order(&mut names, last.iter().copied());
            }
        }
        names
    }

    /// The plot's GPU lines, bottom to top: each span stacked on the ones before it, so the
    /// top line is the GPU's whole frame. Times are seconds before `now`; a span that never
    /// got a point (never timed) has no line.
    pub fn stacked_series(&self, now: f64) -> Vec<Series> {
        let names = self.span_names();
        let mut series: Vec<Series> = names
            .iter()
            .map(|&name| Series {
                name,
                points: Vec::with_capacity(self.samples.len()),
            })
            .collect();
        for sample in &self.samples {
            for (line, level) in series.iter_mut().zip(stacked(sample, &names)) {
                if let Some(ms) = level {
                    line.points.push([sample.time - now, ms]);
                }
            }
        }
        series.retain(|s| !s.points.is_empty());
        series
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stats {
    pub current: f32,
    pub mean: f32,
    /// The mean of the slowest 1% of frames.
    pub worst_1_percent: f32,
}

impl Stats {
    fn of(values: impl Iterator<Item = f32>) -> Option<Self> {
        let mut all: Vec<f32> = values.collect();
        let current = *all.last()?;
        let mean = all.iter().sum::<f32>() / all.len() as f32;
        all.sort_by(|a, b| b.total_cmp(a));
        let n = (all.len() / 100).max(1);
        let worst_1_percent = all[..n].iter().sum::<f32>() / n as f32;
        Some(Self {
            current,
            mean,
            worst_1_percent,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(time: f64, cpu_ms: f32) -> FrameSample {
        FrameSample {
            time,
            cpu_ms,
            gpu: SpanTimes::default(),
        }
    }

    fn spans(list: &[(&'static str, Option<f32>)]) -> SpanTimes {
        let mut times = SpanTimes::default();
        for &(name, ms) in list {
            times.push(name, ms);
        }
        times
    }

    #[test]
    fn spans_stack_in_order_and_missing_ones_add_nothing() {
        let names = ["shadow", "ssao", "scene"];
        let full = FrameSample {
            gpu: spans(&[
                ("shadow", Some(0.5)),
                ("ssao", Some(1.25)),
                ("scene", Some(2.0)),
            ]),
            ..sample(0.0, 16.0)
        };
        assert_eq!(stacked(&full, &names), [Some(0.5), Some(1.75), Some(3.75)]);
        assert_eq!(full.gpu.total_ms(), Some(3.75));
        let no_shadows = FrameSample {
            gpu: spans(&[("ssao", Some(1.25)), ("scene", Some(2.0))]),
            ..full
        };
        assert_eq!(
            stacked(&no_shadows, &names),
            [Some(0.0), Some(1.25), Some(3.25)]
        );
        assert_eq!(
            stacked(&sample(0.0, 16.0), &names),
            [None, None, None],
            "no GPU time"
        );
        // A span that ran untimed: no sum from it on.
        let untimed = FrameSample {
            gpu: spans(&[("shadow", Some(0.5)), ("ssao", None), ("scene", Some(2.0))]),
            ..full
        };
        assert_eq!(stacked(&untimed, &names), [Some(0.5), None, None]);
        assert_eq!(untimed.gpu.total_ms(), None);
    }

    /// The shadow maps of a still scene: a frame that skips them has no point on their line
    /// (not one lying on the line below, as a pass costing nothing would), and the lines
    /// above stack on what ran.
    #[test]
    fn a_skipped_span_has_no_point_and_no_share_of_the_total() {
        let names = ["shadow", "ssao", "scene"];
        let mut gpu = spans(&[("ssao", Some(1.25)), ("scene", Some(2.0))]);
        gpu.skip("shadow", "nothing moved");
        let still = FrameSample {
            gpu,
            ..sample(1.0, 16.0)
        };
        assert_eq!(stacked(&still, &names), [None, Some(1.25), Some(3.25)]);
        assert_eq!(still.gpu.total_ms(), Some(3.25));
        assert_eq!(still.gpu.get("shadow"), None);
        assert_eq!(still.gpu.skipped_reason("shadow"), Some("nothing moved"));
        assert_eq!(still.gpu.skipped_reason("ssao"), None);

        let mut h = FrameHistory::default();
        h.push(FrameSample {
            gpu: spans(&[
                ("shadow", Some(0.5)),
                ("ssao", Some(1.25)),
                ("scene", Some(2.0)),
            ]),
            ..sample(0.5, 16.0)
        });
        h.push(still);
        assert_eq!(h.span_skipped("shadow"), Some("nothing moved"));
        assert!(!h.span_is_current("shadow"));
        assert_eq!(h.skipped_now(), [("shadow", "nothing moved")]);
        let series = h.stacked_series(1.0);
        assert_eq!(series[0].name, "shadow");
        assert_eq!(
            series[0].points,
            [[-0.5, 0.5]],
            "only the frame that drew them"
        );
        assert_eq!(series[2].points, [[-0.5, 3.75], [0.0, 3.25]]);
        // Ten seconds of still frames: no shadow line at all.
        let mut h = FrameHistory::default();
        h.push(still);
        assert_eq!(
            h.stacked_series(1.0)
                .iter()
                .map(|s| s.name)
                .collect::<Vec<_>>(),
            ["ssao", "scene"]
        );
        assert_eq!(h.skipped_now(), [("shadow", "nothing moved")]);
    }

    #[test]
    fn spans_beyond_the_limit_are_dropped_and_the_frame_has_no_total() {
        let names: [&'static str; MAX_SPANS + 1] = ["a", "b", "c", "d", "e", "f", "g", "h", "i"];
        let mut times = SpanTimes::default();
        for name in names {
            times.push(name, Some(1.0));
        }
        assert_eq!(times.names(), &names[..MAX_SPANS]);
        assert_eq!(times.get("i"), None);
        assert_eq!(times.total_ms(), None);
    }

    #[test]
    fn the_series_follow_the_spans_of_every_frame_in_order() {
        let mut h = FrameHistory::default();
        h.push(FrameSample {
            gpu: spans(&[("scene", Some(2.0))]),
            ..sample(1.0, 16.0)
        });
        h.push(sample(1.5, 16.0));
        h.push(FrameSample {
            gpu: spans(&[("shadow", Some(1.0)), ("scene", Some(3.0))]),
            ..sample(2.0, 16.0)
        });
        assert_eq!(h.span_names(), ["shadow", "scene"]);
        let series = h.stacked_series(2.0);
        let lines: Vec<(&str, Vec<[f64; 2]>)> =
            series.iter().map(|s| (s.name, s.points.clone())).collect();
        assert_eq!(
            lines,
            [
                ("shadow", vec![[-1.0, 0.0], [0.0, 1.0]]),
                ("scene", vec![[-1.0, 2.0], [0.0, 4.0]])
            ]
        );
        assert_eq!(h.span_stats("shadow").map(|s| s.current), Some(1.0));
        assert_eq!(h.gpu_stats().map(|s| s.current), Some(4.0));
    }

    #[test]
    fn a_span_is_current_only_while_the_latest_measured_frame_ran_it() {
        let mut h = FrameHistory::default();
        assert!(!h.span_is_current("ssao"), "no frames");
        h.push(FrameSample {
            gpu: spans(&[("ssao", Some(60.0)), ("scene", Some(20.0))]),
            ..sample(1.0, 90.0)
        });
        // A frame whose measurement has not arrived yet changes nothing.
        h.push(sample(1.1, 90.0));
        assert!(h.span_is_current("ssao"));
        assert!(h.span_is_current("scene"));
        // SSAO turned off: the next measured frame has only the scene pass.
        h.push(FrameSample {
            gpu: spans(&[("scene", Some(20.0))]),
            ..sample(1.2, 30.0)
        });
        assert!(!h.span_is_current("ssao"));
        assert!(h.span_is_current("scene"));
        // Its older times stay in the history (and the plot) for ten seconds.
        assert_eq!(h.span_names(), ["ssao", "scene"]);
        assert_eq!(h.span_stats("ssao").map(|s| s.current), Some(60.0));
        assert_eq!(h.latest_measured().map(|s| s.time), Some(1.2));
    }

    #[test]
    fn keeps_only_the_last_ten_seconds() {
        let mut h = FrameHistory::default();
        for i in 0..2000 {
            h.push(sample(f64::from(i) * 0.01, 10.0));
        }
        let first = h.samples().next().map(|s| s.time).unwrap_or_default();
        assert!(first >= 19.99 - HISTORY_SECONDS - 1e-9, "{first}");
        assert!(h.len() <= 1001);
    }

    #[test]
    fn count_is_bounded_at_any_frame_rate() {
        let mut h = FrameHistory::default();
        for i in 0..(MAX_SAMPLES + 500) {
            h.push(sample(i as f64 * 1e-6, 0.001));
        }
        assert_eq!(h.len(), MAX_SAMPLES);
    }

    #[test]
    fn stats_by_hand() {
        let mut h = FrameHistory::default();
        for i in 0..200 {
            h.push(sample(
                f64::from(i) * 0.001,
                if i == 50 || i == 51 { 100.0 } else { 10.0 },
            ));
        }
        let s = h.cpu_stats().expect("samples");
        assert_eq!(s.current, 10.0);
        assert!((s.mean - (198.0 * 10.0 + 200.0) / 200.0).abs() < 1e-4);
        // 1% of 200 frames is the two slowest: both 100 ms.
        assert_eq!(s.worst_1_percent, 100.0);
        assert!(h.gpu_stats().is_none());
    }
}
