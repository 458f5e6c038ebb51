//! The last few seconds of frame times, for the plot. Bounded in time and in count.

use std::collections::VecDeque;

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
    /// GPU time of the scene pass, ms, where the adapter measures it.
    pub gpu_ms: Option<f32>,
    /// GPU time of all the frame's shadow-map passes together, ms, where measured.
    pub shadow_ms: Option<f32>,
    /// GPU time of the SSAO pass (with its blur), ms, where measured.
    pub ao_ms: Option<f32>,
}

/// The GPU times of one measured viewport frame, by pass, ms. `None`: the pass did not run
/// (shadows or AO off) or was not measured.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GpuPassTimes {
    pub scene_ms: f64,
    pub shadow_ms: Option<f64>,
    pub ao_ms: Option<f64>,
}

/// One point of each stacked line of the plot: scene, scene + shadows, scene + shadows + AO.
/// A pass that did not run adds nothing, so its line lies on the one below.
pub fn stacked(sample: &FrameSample) -> Option<[f64; 3]> {
    let scene = f64::from(sample.gpu_ms.filter(|g| g.is_finite())?);
    let part = |ms: Option<f32>| ms.filter(|m| m.is_finite()).map_or(0.0, f64::from);
    let shadows = scene + part(sample.shadow_ms);
    Some([scene, shadows, shadows + part(sample.ao_ms)])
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

    pub fn gpu_stats(&self) -> Option<Stats> {
        Stats::of(self.samples.iter().filter_map(|s| s.gpu_ms))
    }

    pub fn shadow_stats(&self) -> Option<Stats> {
        Stats::of(self.samples.iter().filter_map(|s| s.shadow_ms))
    }

    pub fn ao_stats(&self) -> Option<Stats> {
        Stats::of(self.samples.iter().filter_map(|s| s.ao_ms))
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
            gpu_ms: None,
            shadow_ms: None,
            ao_ms: None,
        }
    }

    #[test]
    fn passes_stack_on_the_scene_pass_and_missing_ones_add_nothing() {
        let full = FrameSample {
            gpu_ms: Some(2.0),
            shadow_ms: Some(0.5),
            ao_ms: Some(1.25),
            ..sample(0.0, 16.0)
        };
        assert_eq!(stacked(&full), Some([2.0, 2.5, 3.75]));
        let no_shadows = FrameSample {
            shadow_ms: None,
            ..full
        };
        assert_eq!(stacked(&no_shadows), Some([2.0, 2.0, 3.25]));
        assert_eq!(stacked(&sample(0.0, 16.0)), None, "no GPU time, no point");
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
