//! The recorder a measured frame's passes are timed through, and the log it keeps of them.
//!
//! Each timed pass takes the next begin/end pair of the frame's timestamp query set, so the
//! written queries stay contiguous (one resolve from 0 takes exactly them) and a pair's index
//! says which span it belongs to. The log is fixed-size: recording allocates nothing.

use super::measurement::{GpuSpan, GpuTime, PassTimestamps, SkippedSpan};

/// Timed passes (begin/end timestamp pairs) one measured frame can hold. A pass beyond them is
/// counted but not timed, and its span says so ([`super::GpuTime::OverCapacity`]).
pub const MAX_TIMED_PASSES: u32 = 64;
/// Distinct span names one frame can hold; a pass under a further name is not recorded.
const MAX_SPANS: usize = 16;
/// Skipped spans one frame can hold; a further one is not recorded.
const MAX_SKIPPED: usize = 4;

#[derive(Clone, Copy, Debug)]
pub(super) struct SpanEntry {
    pub name: &'static str,
    pub passes: u32,
    /// Passes of this span that found no free timestamp pair.
    pub untimed: u32,
}

const EMPTY: SpanEntry = SpanEntry {
    name: "",
    passes: 0,
    untimed: 0,
};

/// What one measured frame recorded: its spans in order and the span of each timestamp pair.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SpanLog {
    spans: [SpanEntry; MAX_SPANS],
    span_count: usize,
    /// `pair_span[k]`: the index in `spans` of the pass that wrote pair k (queries 2k, 2k + 1).
    pair_span: [u8; MAX_TIMED_PASSES as usize],
    pairs: u32,
    skipped: [SkippedSpan; MAX_SKIPPED],
    skipped_count: usize,
}

impl SpanLog {
    pub(super) fn new() -> Self {
        Self {
            spans: [EMPTY; MAX_SPANS],
            span_count: 0,
            pair_span: [0; MAX_TIMED_PASSES as usize],
            pairs: 0,
            skipped: [SkippedSpan {
                name: "",
                reason: "",
            }; MAX_SKIPPED],
            skipped_count: 0,
        }
    }

    /// Notes that span `name`'s passes were left out, for `reason`: once per name, and not
    /// for a name some pass of this frame ran under.
    fn skip(&mut self, name: &'static str, reason: &'static str) {
        let known = self.spans().iter().any(|s| s.name == name)
            || self.skipped[..self.skipped_count]
                .iter()
                .any(|s| s.name == name);
        if !known && self.skipped_count < MAX_SKIPPED {
            self.skipped[self.skipped_count] = SkippedSpan { name, reason };
            self.skipped_count += 1;
        }
    }

    /// The spans the frame skipped, in the order they were noted; none that also ran.
    pub(super) fn skipped(&self) -> Vec<SkippedSpan> {
        self.skipped[..self.skipped_count]
            .iter()
            .filter(|s| !self.spans().iter().any(|r| r.name == s.name))
            .copied()
            .collect()
    }

    /// Counts one pass of `name`; its index in `spans`, or `None` when the names are full.
    fn count(&mut self, name: &'static str) -> Option<usize> {
        let index = match self.spans[..self.span_count]
            .iter()
            .position(|s| s.name == name)
        {
            Some(index) => index,
            None if self.span_count < MAX_SPANS => {
                self.spans[self.span_count] = SpanEntry { name, ..EMPTY };
                self.span_count += 1;
                self.span_count - 1
            }
            None => return None,
        };
        self.spans[index].passes += 1;
        Some(index)
    }

    /// The next free timestamp pair for a pass of span `span`: the index of its begin query;
    /// `None` (and the pass counted as untimed) when the frame's pairs are used up.
    fn take_pair(&mut self, span: usize) -> Option<u32> {
        if self.pairs >= MAX_TIMED_PASSES {
            self.spans[span].untimed += 1;
            return None;
        }
        // `span` < MAX_SPANS ≤ u8::MAX.
        self.pair_span[self.pairs as usize] = span as u8;
        self.pairs += 1;
        Some(2 * (self.pairs - 1))
    }

    /// The spans recorded, in the order of their first pass.
    fn spans(&self) -> &[SpanEntry] {
        &self.spans[..self.span_count]
    }

    /// Timestamp pairs written: queries `0..2 * pairs`.
    pub(super) fn pairs(&self) -> u32 {
        self.pairs
    }

    /// The frame's spans with their times: `timestamps` are the queries read back (at least
    /// `2 * pairs` of them) and the tick period, or `None` where the device has no timestamps
    /// (every span is then `Unsupported` by `adapter`).
    pub(super) fn results(&self, timestamps: Option<(&[u64], f32)>, adapter: &str) -> Vec<GpuSpan> {
        self.spans()
            .iter()
            .enumerate()
            .map(|(index, entry)| GpuSpan {
                name: entry.name,
                passes: entry.passes,
                time: match timestamps {
                    None => GpuTime::Unsupported {
                        adapter: adapter.to_owned(),
                    },
                    Some(_) if entry.untimed > 0 => GpuTime::OverCapacity {
                        untimed_passes: entry.untimed,
                    },
                    Some((ticks, period_ns)) => {
                        let mut pairs = (0..self.pairs)
                            .filter(|&k| usize::from(self.pair_span[k as usize]) == index)
                            .map(|k| (ticks[2 * k as usize], ticks[2 * k as usize + 1]));
                        let begin = pairs.clone().next().map_or(0, |(begin, _)| begin);
                        let total: u64 = pairs.by_ref().map(|(b, e)| e.saturating_sub(b)).sum();
                        GpuTime::Measured(PassTimestamps {
                            begin,
                            end: begin + total,
                            period_ns,
                        })
                    }
                },
            })
            .collect()
    }
}

/// Handed to whatever records the passes of a frame: each render pass asks it for its
/// timestamp writes by name. An unmeasured frame gets [`SpanRecorder::off`], which answers
/// `None` to everything, so call sites are the same either way.
pub(crate) struct SpanRecorder<'a> {
    /// `None` for an unmeasured frame.
    log: Option<SpanLog>,
    timestamps: Option<&'a wgpu::QuerySet>,
    statistics: Option<&'a wgpu::QuerySet>,
}

impl<'a> SpanRecorder<'a> {
    /// For a frame that is not measured.
    pub fn off() -> Self {
        Self {
            log: None,
            timestamps: None,
            statistics: None,
        }
    }

    /// For a measured frame: `timestamps` and `statistics` are its slot's query sets where the
    /// device has them (without either, spans are still named and counted).
    pub(super) fn new(
        timestamps: Option<&'a wgpu::QuerySet>,
        statistics: Option<&'a wgpu::QuerySet>,
    ) -> Self {
        Self {
            log: Some(SpanLog::new()),
            timestamps,
            statistics,
        }
    }

    /// The timestamp writes for one render pass of span `name` (give them to its
    /// `RenderPassDescriptor`); `None` when the frame is not measured, the device has no
    /// timestamps, or the frame's [`MAX_TIMED_PASSES`] are used up. Ask only for a pass that
    /// is then begun: the queries it is given are resolved as written.
    pub fn pass(&mut self, name: &'static str) -> Option<wgpu::RenderPassTimestampWrites<'a>> {
        let log = self.log.as_mut()?;
        let span = log.count(name)?;
        let query_set = self.timestamps?;
        let first = log.take_pair(span)?;
        Some(wgpu::RenderPassTimestampWrites {
            query_set,
            beginning_of_pass_write_index: Some(first),
            end_of_pass_write_index: Some(first + 1),
        })
    }

    /// Notes that this frame leaves out span `name`'s passes because their earlier result still
    /// holds (`reason`, e.g. "nothing moved"): reported as skipped, not as a pass of no cost.
    pub fn skip(&mut self, name: &'static str, reason: &'static str) {
        if let Some(log) = self.log.as_mut() {
            log.skip(name, reason);
        }
    }

    /// The pipeline-statistics query (index 0) for the scene pass: given once per frame, since
    /// the slot holds one query; `None` when unmeasured or unsupported.
    pub fn statistics(&mut self) -> Option<&'a wgpu::QuerySet> {
        self.log.as_ref()?;
        self.statistics.take()
    }

    /// The log of a measured frame, once its passes are recorded.
    pub fn into_log(self) -> Option<SpanLog> {
        self.log
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_of_one_name_join_one_span_in_first_recorded_order() {
        let mut log = SpanLog::new();
        for name in ["shadow", "shadow", "ssao", "scene", "ssao", "shadow"] {
            assert!(log.count(name).is_some());
        }
        let spans: Vec<(&str, u32)> = log.spans().iter().map(|s| (s.name, s.passes)).collect();
        assert_eq!(spans, [("shadow", 3), ("ssao", 2), ("scene", 1)]);
    }

    #[test]
    fn a_skipped_span_is_reported_once_and_never_beside_a_pass_of_its_name() {
        let mut recorder = SpanRecorder::new(None, None);
        recorder.skip("shadow", "nothing moved");
        recorder.skip("shadow", "nothing moved");
        recorder.skip("tonemap", "same exposure");
        assert!(recorder.pass("tonemap").is_none(), "no timestamps here");
        assert!(recorder.pass("scene").is_none());
        let log = recorder.into_log().expect("a measured frame's log");
        let skipped = log.skipped();
        assert_eq!(
            skipped,
            [SkippedSpan {
                name: "shadow",
                reason: "nothing moved"
            }],
            "tonemap ran after all"
        );
        let names: Vec<&str> = log.results(None, "Test").iter().map(|s| s.name).collect();
        assert_eq!(names, ["tonemap", "scene"], "a skipped span has no span");
        let mut off = SpanRecorder::off();
        off.skip("shadow", "nothing moved");
        assert!(off.into_log().is_none());
    }

    #[test]
    fn an_unmeasured_frame_times_nothing() {
        let mut off = SpanRecorder::off();
        assert!(off.pass("scene").is_none());
        assert!(off.statistics().is_none());
        assert!(off.into_log().is_none());
    }

    #[test]
    fn without_timestamps_spans_are_still_counted() {
        let mut recorder = SpanRecorder::new(None, None);
        assert!(recorder.pass("shadow").is_none());
        assert!(recorder.pass("shadow").is_none());
        let log = recorder.into_log().expect("a measured frame's log");
        assert_eq!(log.pairs(), 0);
        let spans = log.results(None, "Test GPU");
        assert_eq!(spans.len(), 1);
        assert_eq!((spans[0].name, spans[0].passes), ("shadow", 2));
        assert!(matches!(spans[0].time, GpuTime::Unsupported { .. }));
    }

    #[test]
    fn a_span_sums_its_passes_and_one_beyond_capacity_is_not_summed() {
        let mut log = SpanLog::new();
        let shadow = log.count("shadow").expect("room");
        assert_eq!(log.take_pair(shadow), Some(0));
        let scene = log.count("scene").expect("room");
        assert_eq!(log.take_pair(scene), Some(2));
        let shadow = log.count("shadow").expect("room");
        assert_eq!(log.take_pair(shadow), Some(4));
        // Shadow passes 100→110 and 130→135; the scene 110→125.
        let ticks = [100, 110, 110, 125, 130, 135];
        let spans = log.results(Some((&ticks, 2.0)), "test");
        let times: Vec<(&str, u32, Option<u64>)> = spans
            .iter()
            .map(|s| match s.time {
                GpuTime::Measured(t) => (s.name, s.passes, Some(t.ticks())),
                _ => (s.name, s.passes, None),
            })
            .collect();
        assert_eq!(times, [("shadow", 2, Some(15)), ("scene", 1, Some(15))]);
        assert_eq!(
            spans[0].time,
            GpuTime::Measured(PassTimestamps {
                begin: 100,
                end: 115,
                period_ns: 2.0
            })
        );

        // Fill the frame: the next shadow pass is counted, untimed, and the span has no sum.
        while log.pairs() < MAX_TIMED_PASSES {
            let scene = log.count("scene").expect("room");
            assert!(log.take_pair(scene).is_some());
        }
        let shadow = log.count("shadow").expect("room");
        assert_eq!(log.take_pair(shadow), None);
        let ticks = vec![1; 2 * MAX_TIMED_PASSES as usize];
        let spans = log.results(Some((&ticks, 1.0)), "test");
        assert_eq!(spans[0].passes, 3);
        assert_eq!(spans[0].time, GpuTime::OverCapacity { untimed_passes: 1 });
        assert_eq!(spans[0].time.ms(), None);
        assert!(matches!(spans[1].time, GpuTime::Measured(_)));
        let unsupported = log.results(None, "Test GPU");
        assert_eq!(
            unsupported[1].time,
            GpuTime::Unsupported {
                adapter: "Test GPU".into()
            }
        );
    }

    #[test]
    fn names_beyond_the_limit_are_not_recorded() {
        const NAMES: [&str; MAX_SPANS + 1] = [
            "a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "m", "n", "o", "p", "q",
        ];
        let mut log = SpanLog::new();
        for name in &NAMES[..MAX_SPANS] {
            assert!(log.count(name).is_some());
        }
        assert_eq!(log.count(NAMES[MAX_SPANS]), None);
        assert_eq!(log.count("a"), Some(0), "a known name still counts");
        assert_eq!(log.spans().len(), MAX_SPANS);
    }
}
