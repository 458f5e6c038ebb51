//! `SHADELAB_FRAME_REPORT=SECONDS`: the window times its own frames for SECONDS after a warm-up,
//! prints one line with the frame count and the median and p95 frame interval to stdout, and
//! closes. The app and the bare-window floor (`examples/window_floor.rs`) report through this
//! same type, so `examples/window_floor.sh` compares like with like.

use std::time::Duration;

use crate::platform::time::Instant;

/// The environment variable that turns the report on.
pub const ENV: &str = "SHADELAB_FRAME_REPORT";
/// Frames before this are not timed: start-up, the first layout and llvmpipe's shader
/// compilation would otherwise be counted as the window's frame rate.
pub const WARM_UP: Duration = Duration::from_secs(2);

/// The frame intervals of one window, measured on the wall clock at each `ui` call.
pub struct FrameReport {
    measure_for: Duration,
    started: Option<Instant>,
    last: Option<Instant>,
    intervals_ms: Vec<f64>,
    /// When each interval ended, seconds after the first frame.
    ends_s: Vec<f64>,
    /// Frames drawn in the measured span, including ones that follow an idle pause.
    frames: u64,
    printed: bool,
}

impl FrameReport {
    /// The report asked for in [`ENV`], if any; an unreadable value is said once on stderr
    /// and ignored, so a typo never stops the window from opening.
    pub fn from_env() -> Option<Self> {
        let value = std::env::var(ENV).ok()?;
        match value.trim().parse::<f64>() {
            Ok(seconds) if seconds > 0.0 && seconds.is_finite() => {
                Some(Self::new(Duration::from_secs_f64(seconds)))
            }
            _ => {
                eprintln!("{ENV}={value}: expected a number of seconds; no frame report");
                None
            }
        }
    }

    pub fn new(measure_for: Duration) -> Self {
        Self {
            measure_for,
            started: None,
            last: None,
            intervals_ms: Vec::new(),
            ends_s: Vec::new(),
            frames: 0,
            printed: false,
        }
    }

    /// Call once per frame, first thing in `ui`. Once the span is over, prints the report and
    /// closes the window. An idle window is woken at the span's end (one repaint, not a
    /// stream of them), so it reports too: with few frames, which is what idle should show.
    pub fn frame(&mut self, ctx: &egui::Context) {
        let now = Instant::now();
        let started = *self.started.get_or_insert(now);
        let measuring_from = started + WARM_UP;
        let until = measuring_from + self.measure_for;
        if now >= measuring_from && now < until {
            if let Some(last) = self.last.filter(|&l| l >= measuring_from) {
                self.intervals_ms.push((now - last).as_secs_f64() * 1000.0);
                self.ends_s.push((now - started).as_secs_f64());
            }
            self.frames += 1;
        }
        self.last = Some(now);
        if now >= until {
            if !self.printed {
                self.printed = true;
                println!("{}", self.summary());
                println!("{}", self.slowest_frames());
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        } else {
            let wake_at = if now < measuring_from {
                measuring_from
            } else {
                until
            };
            ctx.request_repaint_after(wake_at - now);
        }
    }

    /// `frame report: N frames in S s, interval median X ms, p95 Y ms, slowest Z ms`
    /// (intervals only between frames inside the span; the slowest shows a stall, such as a
    /// pipeline compiled at a model's first draw).
    pub fn summary(&self) -> String {
        let mut sorted = self.intervals_ms.clone();
        sorted.sort_by(f64::total_cmp);
        let median = percentile(&sorted, 0.5);
        let p95 = percentile(&sorted, 0.95);
        let slowest = percentile(&sorted, 1.0);
        format!(
            "frame report: {} frames in {:.1} s, interval median {median:.2} ms, p95 {p95:.2} \
             ms, slowest {slowest:.2} ms",
            self.frames,
            self.measure_for.as_secs_f64()
        )
    }
}

impl FrameReport {
    /// `slowest frames: 160 ms at 5.1 s, 140 ms at 9.6 s, …`: the five longest intervals and
    /// when they ended (seconds after the first frame), to tell a stall at a known moment
    /// (a model switch) from the machine's noise.
    pub fn slowest_frames(&self) -> String {
        let mut order: Vec<usize> = (0..self.intervals_ms.len()).collect();
        order.sort_by(|&a, &b| self.intervals_ms[b].total_cmp(&self.intervals_ms[a]));
        let listed: Vec<String> = order
            .iter()
            .take(5)
            .map(|&i| format!("{:.0} ms at {:.1} s", self.intervals_ms[i], self.ends_s[i]))
            .collect();
        format!("slowest frames: {}", listed.join(", "))
    }
}

/// Nearest rank, as the bench's percentiles; NaN when there is nothing to rank.
fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let rank = (p * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_percentiles() {
        let values: Vec<f64> = (1..=20).map(f64::from).collect();
        assert_eq!(percentile(&values, 0.5), 10.0);
        assert_eq!(percentile(&values, 0.95), 19.0);
        assert_eq!(percentile(&[7.0], 0.95), 7.0);
        assert!(percentile(&[], 0.5).is_nan());
    }

    #[test]
    fn the_summary_names_frames_median_and_p95() {
        let mut report = FrameReport::new(Duration::from_secs(3));
        report.intervals_ms = vec![30.0, 20.0, 25.0, 40.0];
        report.frames = 5;
        report.ends_s = vec![2.1, 2.2, 2.3, 2.4];
        assert_eq!(
            report.summary(),
            "frame report: 5 frames in 3.0 s, interval median 25.00 ms, p95 40.00 ms, \
             slowest 40.00 ms"
        );
        assert_eq!(
            report.slowest_frames(),
            "slowest frames: 40 ms at 2.4 s, 30 ms at 2.1 s, 25 ms at 2.3 s, 20 ms at 2.2 s"
        );
    }
}
