//! The 3D viewport: an egui_wgpu paint callback that renders with the core renderer.
//!
//! Three stages, as in egui's custom 3D demo, but rendering offscreen like rerun's viewer:
//! 1. At start-up, [`ViewportResources`] (renderer, compositor) are made once and stored in
//!    egui_wgpu's `callback_resources`.
//! 2. Each frame the UI adds a small [`ViewportCallback`] with that frame's scene and size.
//!    Its `prepare` draws the scene into the resources' own colour + depth target (recreated
//!    only when the size or MSAA changes) with egui's command encoder.
//! 3. Its `paint` only composites that finished image into egui's render pass. egui's pass has
//!    no depth buffer (nor does egui_kittest's), and needs none.

use egui_wgpu::wgpu;

use crate::render::{
    CompositeMode, Compositor, Msaa, PassMeasurement, PipelineCounts, RenderTarget, Renderer,
};
use crate::scene::Scene;
use crate::shading::ShadingModel;

/// GPU state of the viewport, living in egui_wgpu's callback resources.
pub struct ViewportResources {
    pub renderer: Renderer,
    compositor: Compositor,
    target: Option<Targets>,
    /// Offscreen targets created so far: changes only when the size or MSAA does.
    pub targets_created: u64,
    /// The last thing that went wrong while rendering, for the status bar.
    pub last_error: Option<String>,
    /// Size of the last drawn image, in pixels.
    pub last_size: [u32; 2],
    /// The latest measured scene pass of the viewport (a frame or two old).
    pub measured: ViewportMeasurement,
}

/// The viewport's images: A (the scene's model) and B (the compared model, for split and
/// difference views), with a bind group that shows A alone and one that shows both.
struct Targets {
    a: RenderTarget,
    b: RenderTarget,
    single: wgpu::BindGroup,
    pair: wgpu::BindGroup,
}

/// What the viewport's latest measured scene pass cost, where the device measures it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ViewportMeasurement {
    /// GPU time of the pass, ms; `None` without timestamp queries.
    pub gpu_ms: Option<f64>,
    /// Vertex and fragment invocations, …; `None` without pipeline-statistics queries.
    pub counts: Option<PipelineCounts>,
    /// A result arrived since [`take_gpu_ms`] last looked.
    pub fresh: bool,
}

impl ViewportResources {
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
        }
    }

    /// Keeps a measurement of one of the viewport's passes as the latest.
    pub fn record(&mut self, measurement: &PassMeasurement) {
        self.measured = ViewportMeasurement {
            gpu_ms: measurement.gpu_time.ms(),
            counts: measurement.stats.counts(),
            fresh: true,
        };
    }

    /// Puts the resources where the paint callback finds them.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let resources = Self::new(render_state);
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(resources);
    }

    fn ensure_target(&mut self, device: &wgpu::Device, size: [u32; 2], msaa: Msaa) -> bool {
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

/// One frame's request: what to draw and how big.
pub struct ViewportCallback {
    pub scene: Scene,
    pub model: ShadingModel,
    pub size: [u32; 2],
    pub msaa: Msaa,
    /// A second model and how to show both (split or difference view).
    pub compare: Option<(ShadingModel, CompositeMode)>,
}

impl egui_wgpu::CallbackTrait for ViewportCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = resources.get_mut::<ViewportResources>() else {
            return Vec::new();
        };
        // egui submitted last frame's encoder after its `prepare`: its measured pass can be read
        // back now. Results arrive a frame or two late; none is waited for.
        res.renderer.mark_submitted();
        // The newest result; dropping the drain discards the older ones.
        let latest = res.renderer.poll_measurements().next_back();
        if let Some(measurement) = latest {
            res.record(&measurement);
        }
        if !res.ensure_target(device, self.size, self.msaa) {
            return Vec::new();
        }
        let aspect = self.size[0] as f32 / self.size[1] as f32;
        match res.renderer.prepare(&self.scene, aspect) {
            Ok(()) => {
                if let Some(targets) = &res.target {
                    res.renderer
                        .encode_measured(encoder, self.model, &targets.a);
                    if let Some((second, _)) = self.compare {
                        res.renderer.encode(encoder, second, &targets.b);
                    }
                }
                let mode = self.compare.map_or(CompositeMode::Single, |(_, mode)| mode);
                res.compositor.set_mode(queue, mode);
                res.last_error = None;
                res.last_size = self.size;
            }
            Err(e) => res.last_error = Some(e.to_string()),
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(res) = resources.get::<ViewportResources>()
            && let Some(targets) = &res.target
        {
            let bind_group = if self.compare.is_some() {
                &targets.pair
            } else {
                &targets.single
            };
            res.compositor.draw(pass, bind_group);
        }
    }
}

/// The GPU time of the viewport's scene pass measured since the last call, ms: `None` when no
/// new result has arrived (or the device has no timestamp queries).
pub fn take_gpu_ms(render_state: &egui_wgpu::RenderState) -> Option<f64> {
    let mut egui_renderer = render_state.renderer.write();
    let res = egui_renderer
        .callback_resources
        .get_mut::<ViewportResources>()?;
    let fresh = std::mem::take(&mut res.measured.fresh);
    fresh.then_some(res.measured.gpu_ms).flatten()
}

/// The viewport's size in pixels for a rect in points, clamped to what a texture can be; `None`
/// when there is nothing to draw (a minimised window).
pub fn pixel_size(rect: egui::Rect, pixels_per_point: f32, max_side: u32) -> Option<[u32; 2]> {
    let w = (rect.width() * pixels_per_point).round();
    let h = (rect.height() * pixels_per_point).round();
    if !(w >= 1.0 && h >= 1.0) {
        return None;
    }
    Some([(w as u32).min(max_side), (h as u32).min(max_side)])
}

/// Renders `scene` offscreen at `width`×`height` with the viewport's renderer, for "Save image".
/// The target is made for this one image and dropped afterwards.
pub fn render_image(
    render_state: &egui_wgpu::RenderState,
    scene: &Scene,
    msaa: Msaa,
    width: u32,
    height: u32,
) -> Result<image::RgbaImage, String> {
    let mut egui_renderer = render_state.renderer.write();
    let res = egui_renderer
        .callback_resources
        .get_mut::<ViewportResources>()
        .ok_or("the viewport's renderer is not set up")?;
    let device = &render_state.device;
    let target = RenderTarget::new(device, width, height, msaa).map_err(|e| e.to_string())?;
    res.renderer
        .render(scene, scene.settings.model, &target)
        .map_err(|e| e.to_string())?;
    target
        .read_rgba(device, &render_state.queue)
        .map_err(|e| e.to_string())
}

/// The value the viewport's last image holds at pixel (x, y), for the inspector.
pub fn read_viewport_texel(
    render_state: &egui_wgpu::RenderState,
    x: u32,
    y: u32,
) -> Option<[u8; 4]> {
    let egui_renderer = render_state.renderer.read();
    let res = egui_renderer
        .callback_resources
        .get::<ViewportResources>()?;
    let target = &res.target.as_ref()?.a;
    if x >= target.width || y >= target.height {
        return None;
    }
    crate::render::read_texel(
        &render_state.device,
        &render_state.queue,
        &target.color,
        x,
        y,
    )
    .ok()
}

/// Mean and largest per-pixel difference between the viewport's two images (0..255), for the
/// difference view's readout. Reads both back, so call it now and then, not every frame.
pub fn viewport_difference(render_state: &egui_wgpu::RenderState) -> Option<(f32, u8)> {
    let egui_renderer = render_state.renderer.read();
    let res = egui_renderer
        .callback_resources
        .get::<ViewportResources>()?;
    let targets = res.target.as_ref()?;
    let (device, queue) = (&render_state.device, &render_state.queue);
    let a = targets.a.read_rgba(device, queue).ok()?;
    let b = targets.b.read_rgba(device, queue).ok()?;
    let stats = crate::render::compare::difference_stats(&a, &b);
    Some((stats.mean, stats.max))
}
