//! The app's own clock: frames drawn, their times for the frame-time plot, and a marker on the
//! plot at each model switch.

use crate::app::frame_history::{FrameHistory, FrameSample, SpanTimes};
use crate::shading::ShadingModel;

pub(super) struct Timeline {
    /// Frames drawn so far (`--screenshot-after` counts them).
    pub frames: u64,
    pub history: FrameHistory,
    /// The model of the last frame, to mark a switch once.
    last_model: ShadingModel,
}

impl Timeline {
    pub fn new(model: ShadingModel) -> Self {
        Self {
            frames: 0,
            history: FrameHistory::default(),
            last_model: model,
        }
    }

    /// A frame begins at egui time `now`, `dt_seconds` after the last one; `gpu` holds the
    /// viewport's latest measured spans, if a new measurement arrived.
    pub fn frame(&mut self, now: f64, dt_seconds: f32, gpu: Option<SpanTimes>) {
        // The first frame has no previous one to be timed against.
        if self.frames > 0 {
            self.history.push(FrameSample {
                time: now,
                cpu_ms: dt_seconds * 1000.0,
                gpu: gpu.unwrap_or_default(),
            });
        }
        self.frames += 1;
    }

    /// Marks the plot where the model changed.
    pub fn note_model(&mut self, now: f64, model: ShadingModel) {
        if model != self.last_model {
            // Words, not "→": the bundled fonts have no arrow, and the legend showed "▯ Phong".
            self.history.mark(now, format!("to {}", model.label()));
            self.last_model = model;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_after_the_first_are_timed_and_switches_marked_once() {
        let mut timeline = Timeline::new(ShadingModel::Phong);
        timeline.frame(0.0, 0.5, None);
        let mut gpu = SpanTimes::default();
        gpu.push("shadow", Some(0.5));
        gpu.push("scene", Some(2.0));
        timeline.frame(0.016, 0.016, Some(gpu));
        assert_eq!(timeline.frames, 2);
        let samples: Vec<&FrameSample> = timeline.history.samples().collect();
        assert_eq!(samples.len(), 1, "the first frame has no time");
        assert!((samples[0].cpu_ms - 16.0).abs() < 1e-3);
        assert_eq!(samples[0].gpu.get("scene"), Some(2.0));
        assert_eq!(samples[0].gpu.get("shadow"), Some(0.5));
        assert_eq!(samples[0].gpu.get("ssao"), None);
        timeline.note_model(0.02, ShadingModel::Phong);
        timeline.note_model(0.03, ShadingModel::Flat);
        timeline.note_model(0.04, ShadingModel::Flat);
        let markers: Vec<&str> = timeline
            .history
            .markers()
            .map(|m| m.label.as_str())
            .collect();
        assert_eq!(markers, ["to Flat"]);
    }
}
