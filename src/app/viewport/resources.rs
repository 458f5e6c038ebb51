//! The viewport's GPU state, made once at start-up and kept in egui_wgpu's callback resources.

use egui_wgpu::wgpu;

use crate::app::frame_history::SpanTimes;
use crate::radiosity::RadiosityFrame;
use crate::render::{Compositor, Msaa, PassMeasurement, PipelineCounts, RenderTarget, Renderer};

/// GPU state of the viewport, living in egui_wgpu's callback resources.
pub struct ViewportResources {
    pub renderer: Renderer,
    pub(super) compositor: Compositor,
    pub(super) target: Option<Targets>,
    /// Offscreen targets created so far: changes only when the size or MSAA does.
    pub targets_created: u64,
    /// The last thing that went wrong while rendering, for the status bar.
    pub last_error: Option<String>,
    /// Size of the last drawn image, in pixels.
    pub last_size: [u32; 2],
    /// The latest measured frame of the viewport (a frame or two old).
    pub measured: ViewportMeasurement,
    /// The generation of the traced image in target B, if B holds one.
    pub(super) traced_uploaded: Option<u64>,
    /// (mesh revision, steps) of the radiosity solution the renderer holds, if any.
    pub(super) radiosity_uploaded: Option<(u64, u32)>,
}

/// The viewport's images: A (the scene's model) and B (the split view's second model), with
/// a bind group that shows A alone and one that shows both.
pub(super) struct Targets {
    pub a: RenderTarget,
    pub b: RenderTarget,
    pub single: wgpu::BindGroup,
    pub pair: wgpu::BindGroup,
}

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

    pub fn new(render_state: &egui_wgpu::RenderState) -> Self {
        let renderer = Renderer::new(&render_state.device, &render_state.queue);
        Self {
            last_error: renderer.startup_error().map(str::to_owned),
            renderer,
            compositor: Compositor::new(&render_state.device, render_state.target_format),
            target: None,
            targets_created: 0,
            last_size: [0, 0],
            measured: ViewportMeasurement::default(),
            traced_uploaded: None,
            radiosity_uploaded: None,
        }
    }

    /// Keeps a measurement of one of the viewport's passes as the latest.
    pub fn record(&mut self, measurement: &PassMeasurement) {
        self.measured = ViewportMeasurement {
            spans: SpanTimes::of(&measurement.spans),
            counts: measurement.stats.counts(),
            fresh: true,
        };
    }

    /// Makes the targets for `size` and `msaa` unless they exist; `false` (with the reason in
    /// `last_error`) when the device refused them.
    pub(super) fn ensure_target(
        &mut self,
        device: &wgpu::Device,
        size: [u32; 2],
        msaa: Msaa,
    ) -> bool {
        let fits = self
            .target
            .as_ref()
            .is_some_and(|t| t.a.width == size[0] && t.a.height == size[1] && t.a.msaa == msaa);
        if fits {
            return true;
        }
        let created =
            crate::render::gpu_errors::catch(device, "the viewport's render targets", || {
                let a =
                    RenderTarget::new(device, size[0], size[1], msaa).map_err(|e| e.to_string())?;
                let b =
                    RenderTarget::new(device, size[0], size[1], msaa).map_err(|e| e.to_string())?;
                Ok::<_, String>((a, b))
            })
            .and_then(|r| r);
        match created {
            Ok((a, b)) => {
                let single = self.compositor.bind(device, &a);
                let pair = self.compositor.bind_pair(device, &a, &b);
                self.target = Some(Targets { a, b, single, pair });
                // A new B holds no traced image.
                self.traced_uploaded = None;
                self.targets_created += 1;
                true
            }
            Err(message) => {
                self.last_error = Some(message);
                self.target = None;
                false
            }
        }
    }
}
