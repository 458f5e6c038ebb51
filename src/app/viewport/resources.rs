//! The viewport's GPU state, made once at start-up and kept in egui_wgpu's callback resources.

use crate::app::frame_history::SpanTimes;
use crate::radiosity::RadiosityFrame;
use crate::render::split::ViewTargets;
use crate::render::{MEASUREMENT_RING, MeasurementId, PassMeasurement, PipelineCounts, Renderer};

/// GPU state of the viewport, living in egui_wgpu's callback resources.
pub struct ViewportResources {
    pub renderer: Renderer,
    /// A, B and their composite: the same code the split-view tests drive.
    pub(super) view: ViewTargets,
    /// The last thing that went wrong while rendering, for the status bar.
    pub last_error: Option<String>,
    /// Size of the last drawn image, in pixels.
    pub last_size: [u32; 2],
    /// The latest measured frame of the viewport (a frame or two old).
    pub measured: ViewportMeasurement,
    /// (mesh revision, steps) of the radiosity solution the renderer holds, if any.
    pub(super) radiosity_uploaded: Option<(u64, u32)>,
    /// The viewport's own measured frames whose results have not arrived, oldest first.
    pub(super) own: std::collections::VecDeque<MeasurementId>,
    /// Results the viewport's frame found that are not its own: a timing run's, which a
    /// browser delivers between frames (natively the run waits for and takes its own at once),
    /// kept for the run to claim. Oldest first, bounded.
    pub(super) others: std::collections::VecDeque<PassMeasurement>,
}

/// The most ids and results [`ViewportResources`] keeps of each kind: the ring's slots twice.
const KEPT: usize = 2 * MEASUREMENT_RING;

/// What the viewport's latest measured frame cost, where the device measures it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ViewportMeasurement {
    /// The frame's GPU spans, for the plot's stacked lines (untimed without timestamps).
    pub spans: SpanTimes,
    /// Vertex and fragment invocations, …; `None` without pipeline-statistics queries.
    pub counts: Option<PipelineCounts>,
    /// A result arrived since [`super::WindowGpu::take_span_times`] last looked.
    pub fresh: bool,
}

impl ViewportResources {
    /// Hands the renderer `frame` when it is not the solution it holds (another mesh, or more
    /// steps): a repaint of the same solution uploads nothing.
    pub(super) fn upload_radiosity(&mut self, frame: Option<&RadiosityFrame>) {
        let key = frame.map(|f| (f.mesh.revision, f.solution.steps));
        if key == self.radiosity_uploaded {
            return;
        }
        match frame {
            Some(frame) => self.renderer.set_radiosity(frame),
            None => self.renderer.clear_radiosity(),
        }
        self.radiosity_uploaded = key;
    }

    /// Offscreen target pairs (A and B) created so far: changes only when the size or MSAA
    /// does.
    pub fn targets_created(&self) -> u64 {
        self.view.targets_created()
    }

    pub fn new(render_state: &egui_wgpu::RenderState) -> Self {
        let mut renderer = Renderer::for_adapter(
            &render_state.adapter,
            &render_state.device,
            &render_state.queue,
        );
        // Shadow maps' and SSAO's pipelines drawn once now, so that opening a scene with
        // them on does not compile them in its first frame.
        if let Err(e) = renderer.warm_up_effects() {
            log::warn!("the effects' warm-up failed ({e}); their first frame will build them");
        }
        // Every model's pipeline built in the background from the start, so that the first
        // switch to one does not stall the view.
        renderer.prefetch_every_model(true);
        // An environment is prepared a slice a frame, so picking one never freezes the window.
        renderer
            .set_environment_slice_budget(Some(crate::render::environment::WINDOW_SLICE_SAMPLES));
        Self {
            last_error: renderer.startup_error().map(str::to_owned),
            renderer,
            view: ViewTargets::new(&render_state.device, render_state.target_format),
            last_size: [0, 0],
            measured: ViewportMeasurement::default(),
            radiosity_uploaded: None,
            own: Default::default(),
            others: Default::default(),
        }
    }

    /// Notes that the viewport measures its frame as `id`.
    pub(super) fn measuring(&mut self, id: MeasurementId) {
        if self.own.len() >= KEPT {
            self.own.pop_front();
        }
        self.own.push_back(id);
    }

    /// Takes the results that have arrived, without waiting: the newest of the viewport's own
    /// becomes its latest; the others are kept for a timing run to claim.
    pub(super) fn take_arrived(&mut self) {
        let arrived: Vec<PassMeasurement> = self.renderer.poll_measurements().collect();
        let mut latest = None;
        for m in arrived {
            if let Some(at) = self.own.iter().position(|&id| id == m.id) {
                // Older ids than this one will not come any more (the ring answers in order).
                self.own.drain(..=at);
                latest = Some(m);
            } else {
                if self.others.len() >= KEPT {
                    self.others.pop_front();
                }
                self.others.push_back(m);
            }
        }
        if let Some(m) = latest {
            self.record(&m);
        }
    }

    /// Keeps a measurement of one of the viewport's passes as the latest.
    pub fn record(&mut self, measurement: &PassMeasurement) {
        self.measured = ViewportMeasurement {
            spans: SpanTimes::of_measurement(measurement),
            counts: measurement.stats.counts(),
            fresh: true,
        };
    }
}
