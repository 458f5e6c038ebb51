//! The window's GPU as the rest of the app sees it: every request that needs the device or the
//! viewport's renderer is a method here, so the rest of the app never reaches into egui_wgpu's
//! callback resources (and a change to the renderer's API is met in this one file).

use egui_wgpu::wgpu;

use super::ViewportResources;
use crate::app::frame_history::SpanTimes;
use crate::measure::{FrameTimes, TimingReport, TimingRow, timed_frame};
use crate::render::gpu_errors::{GpuErrorLog, LoggedError};
use crate::render::shaders::{Module, ShaderSource, embedded_source};
use crate::render::split::PendingDifference;
use crate::render::{
    DrawMode, GpuMemoryBudget, GpuMemoryEstimate, MeasurementId, MeasurementSupport, Msaa,
    PassMeasurement, PendingImage, PendingTexel, RenderTarget, ShaderReload, ShaderSet,
    Specialisation, ViewPlan,
};
use crate::scene::Scene;

const NOT_SET_UP: &str = "the viewport's renderer is not set up";

/// The window's device and the viewport's renderer (in egui_wgpu's callback resources).
pub struct WindowGpu {
    /// egui_wgpu's, shared: the same device, queue and callback resources the window paints
    /// with (the handles inside are reference-counted).
    pub(super) render_state: egui_wgpu::RenderState,
    /// Uncaptured GPU errors, counted instead of panicking.
    errors: GpuErrorLog,
    /// What the frame-time plot says before (or instead of) a GPU time.
    timing_note: String,
    /// The shadow-map window's image (`shadow_map_image.rs`).
    pub(super) shadow_map_images: super::shadow_map_image::ShadowMapImages,
    /// The hemicube module the next radiosity solve builds from (live editing replaces it).
    hemicube: std::sync::Mutex<ShaderSource>,
    /// The GPU memory a frame may take (the viewport's renderer checks the same).
    budget: GpuMemoryBudget,
    /// The graphics API drawing ("WebGPU", "WebGL2", "Vulkan").
    backend: &'static str,
}

impl WindowGpu {
    /// Makes the viewport's resources once and puts them where the paint callback finds them;
    /// catches the device's uncaptured errors from now on. `gpu_memory` is the budget in
    /// bytes, `None` for the adapter's default.
    pub fn install(render_state: &egui_wgpu::RenderState, gpu_memory: Option<u64>) -> Self {
        let budget = gpu_memory.map_or_else(
            || GpuMemoryBudget::for_adapter(&render_state.adapter.get_info()),
            GpuMemoryBudget::chosen,
        );
        // Before the resources: an error making them (a pipeline a browser's WebGL2 rejects) is
        // then reported, not wgpu's default panic.
        let errors = GpuErrorLog::install(&render_state.device);
        let mut resources = ViewportResources::new(render_state);
        resources.renderer.set_memory_budget(budget);
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(resources);
        let adapter = crate::render::describe_adapter(&render_state.adapter.get_info());
        let timestamps = render_state
            .device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY);
        Self {
            errors,
            render_state: render_state.clone(),
            shadow_map_images: Default::default(),
            hemicube: std::sync::Mutex::new(embedded_source(Module::Hemicube)),
            budget,
            backend: crate::render::backend_label(&render_state.adapter.get_info()),
            timing_note: if timestamps {
                format!("not measured yet on {adapter}")
            } else {
                crate::platform::host::no_gpu_timing(&adapter)
            },
        }
    }

    pub fn device(&self) -> &wgpu::Device {
        &self.render_state.device
    }

    /// Drops the viewport's resources at exit, so the renderer's pipeline builder is done
    /// before the process ends (a thread still in the driver then can crash it).
    pub fn release(&self) {
        self.render_state
            .renderer
            .write()
            .callback_resources
            .remove::<ViewportResources>();
    }

    /// Whether the viewport can draw `scene` at `size` with `msaa` within the GPU memory
    /// budget: both of the split view's targets, the shadow maps, SSAO and the meshes. Nothing
    /// is made; the sentence says what costs most and which setting lowers it.
    pub fn check_memory(&self, scene: &Scene, size: [u32; 2], msaa: Msaa) -> Result<(), String> {
        let view = ViewPlan {
            size,
            msaa,
            targets: 2,
        };
        GpuMemoryEstimate::check(scene, view, &self.budget).map_err(|e| e.to_string())
    }

    /// The device and queue for work off the window's thread (the radiosity hemicube).
    pub fn handles(&self) -> crate::app::radiosity::GpuHandles {
        crate::app::radiosity::GpuHandles {
            device: self.render_state.device.clone(),
            queue: self.render_state.queue.clone(),
            hemicube: self
                .hemicube
                .lock()
                .map_or_else(|_| embedded_source(Module::Hemicube), |s| s.clone()),
        }
    }

    /// The largest texture side the device allows: the viewport's and "Save image"'s limit.
    pub fn max_texture_side(&self) -> u32 {
        self.render_state.device.limits().max_texture_dimension_2d
    }

    /// The graphics API drawing, as [`crate::render::backend_label`] names it.
    pub fn backend(&self) -> &'static str {
        self.backend
    }

    pub fn timing_note(&self) -> &str {
        &self.timing_note
    }

    /// What the user should know about the window's driver ([`crate::render::driver`]).
    pub fn driver_warning(&self) -> Option<String> {
        crate::render::driver::driver_warning(&self.render_state.adapter.get_info())
    }

    fn with<R>(&self, f: impl FnOnce(&mut ViewportResources) -> R) -> Option<R> {
        let mut egui_renderer = self.render_state.renderer.write();
        let res = egui_renderer
            .callback_resources
            .get_mut::<ViewportResources>()?;
        Some(f(res))
    }

    pub(super) fn with_ref<R>(&self, f: impl FnOnce(&ViewportResources) -> R) -> Option<R> {
        let egui_renderer = self.render_state.renderer.read();
        let res = egui_renderer
            .callback_resources
            .get::<ViewportResources>()?;
        Some(f(res))
    }

    /// The GPU spans of the viewport's frame measured since the last call: `None` when no
    /// new result has arrived (without timestamp queries its spans are untimed).
    pub fn take_span_times(&self) -> Option<SpanTimes> {
        self.with(|res| {
            let fresh = std::mem::take(&mut res.measured.fresh);
            fresh.then_some(res.measured.spans)
        })
        .flatten()
    }

    /// How far the viewport's environment is prepared, while it is (a slice a frame).
    pub fn environment_progress(&self) -> Option<crate::render::environment::PreparationProgress> {
        self.with_ref(|res| res.renderer.environment_progress())
            .flatten()
    }

    /// What went wrong in the viewport's last frame, if anything.
    pub fn render_error(&self) -> Option<String> {
        self.with_ref(|res| res.last_error.clone()).flatten()
    }

    /// The latest uncaptured GPU error, with how often it happened.
    pub fn latest_error(&self) -> Option<LoggedError> {
        self.errors.latest()
    }

    /// Renders `scene` offscreen at `width`×`height` with the viewport's renderer, for "Save
    /// image", and starts reading it back (poll it with [`WindowGpu::poll_image`]). The
    /// target is made for this one image and dropped once the copy is submitted.
    pub fn render_image(
        &self,
        scene: &Scene,
        msaa: Msaa,
        width: u32,
        height: u32,
    ) -> Result<PendingImage, String> {
        let (device, queue) = (&self.render_state.device, &self.render_state.queue);
        let view = ViewPlan {
            size: [width, height],
            msaa,
            targets: 1,
        };
        GpuMemoryEstimate::check(scene, view, &self.budget).map_err(|e| e.to_string())?;
        self.with(|res| {
            let target =
                RenderTarget::new(device, width, height, msaa).map_err(|e| e.to_string())?;
            // The image is the whole environment's: a preparation under way is finished in it.
            res.renderer.set_environment_slice_budget(None);
            let rendered = res.renderer.render(scene, scene.settings.model, &target);
            res.renderer.set_environment_slice_budget(Some(
                crate::render::environment::WINDOW_SLICE_SAMPLES,
            ));
            rendered.map_err(|e| e.to_string())?;
            Ok(PendingImage::of_target(device, queue, &target))
        })
        .unwrap_or_else(|| Err(NOT_SET_UP.into()))
    }

    /// The image once its read-back has arrived; `None` while it is on its way.
    pub fn poll_image(&self, read: &mut PendingImage) -> Option<Result<image::RgbaImage, String>> {
        read.poll(&self.render_state.device)
            .map(|r| r.map_err(|e| e.to_string()))
    }

    /// Starts reading back the value the viewport's last image holds at pixel (x, y), for the
    /// inspector; `None` outside the image or before there is one.
    pub fn start_texel_read(&self, x: u32, y: u32) -> Option<PendingTexel> {
        let (device, queue) = (&self.render_state.device, &self.render_state.queue);
        self.with_ref(|res| {
            let target = res.view.a()?;
            if x >= target.width || y >= target.height {
                return None;
            }
            Some(PendingTexel::start(device, queue, &target.color, x, y))
        })
        .flatten()
    }

    /// The texel once its read-back has arrived; `None` while it is on its way.
    pub fn poll_texel(&self, read: &mut PendingTexel) -> Option<Result<[u8; 4], String>> {
        read.poll(&self.render_state.device)
            .map(|r| r.map_err(|e| e.to_string()))
    }

    /// Starts reading back the viewport's two images for the difference view's readout (mean
    /// and largest per-pixel difference, 0..255): now and then, not every frame.
    pub fn start_difference(&self) -> Option<PendingDifference> {
        let (device, queue) = (&self.render_state.device, &self.render_state.queue);
        self.with_ref(|res| res.view.start_difference(device, queue).ok())
            .flatten()
    }

    /// The difference's mean and max once both images have arrived (`Some(None)`: it failed);
    /// `None` while on their way.
    pub fn poll_difference(&self, read: &mut PendingDifference) -> Option<Option<(f32, u8)>> {
        let stats = read.poll(&self.render_state.device)?;
        Some(stats.ok().map(|s| (s.mean, s.max)))
    }

    /// The renderer's shadow maps: a `D2Array` view of its depth array and the first layer of
    /// light `light` (a point light's six faces follow it in `scene::CUBE_FACES` order).
    /// `None` while the renderer has no maps (shadows off, or not yet drawn), or the light
    /// cast no shadow in the last frame.
    pub fn shadow_maps(&self, light: usize) -> Option<(wgpu::TextureView, u32)> {
        self.with_ref(|res| {
            let maps = res.renderer.shadow_map()?;
            let layers = maps.layers_of(light)?;
            Some((maps.array_view.clone(), layers.first_layer))
        })
        .flatten()
    }

    /// Layer `layer` of `depth_maps` drawn as grey, and egui's id for the image
    /// (`shadow_map_image.rs`); `Ok(None)` when there is no depth array to draw from.
    pub fn shadow_map_image(
        &self,
        depth_maps: Option<&wgpu::TextureView>,
        layer: u32,
        shading: crate::render::shadow_preview::DepthShading,
    ) -> Result<Option<egui::TextureId>, String> {
        self.shadow_map_images
            .image(&self.render_state, depth_maps, layer, shading)
    }

    /// Rebuilds every pipeline of the window's that uses `files`, from `set` (live shader
    /// editing): the viewport's renderer, its compositor and the shadow-map preview; and takes
    /// a changed hemicube for the next radiosity solve. One report for all of them.
    pub fn reload_shader_files(&self, set: &ShaderSet, files: &[String]) -> Option<ShaderReload> {
        let device = &self.render_state.device;
        let mut report = self.with(|res| {
            let mut report = res.renderer.reload_shader_files(set, files);
            report.merge(res.view.reload_shaders(device, set, files));
            report
        })?;
        report.merge(self.shadow_map_images.reload(device, set, files));
        // The hemicube is built by each solve: the next one takes the new source.
        let hemicube = report.module(device, (set, files), Module::Hemicube, |source| {
            Ok(source.clone())
        });
        if let (Some(source), Ok(mut current)) = (hemicube, self.hemicube.lock()) {
            *current = source;
        }
        Some(report)
    }

    /// What the device can measure, for a timing run.
    pub fn measurement_support(&self) -> Option<MeasurementSupport> {
        self.with_ref(|res| res.renderer.measurement_support().clone())
    }

    /// How the viewport's renderer builds its pipelines.
    pub fn specialisation(&self) -> Specialisation {
        self.with_ref(|res| res.renderer.specialisation())
            .unwrap_or_default()
    }

    /// Specialised pipelines asked for and still being built (the generic ones draw meanwhile).
    pub fn pipelines_building(&self) -> usize {
        self.with_ref(|res| res.renderer.specialised_stats().building)
            .unwrap_or(0)
    }

    /// GPU objects the viewport's renderer has created so far.
    pub fn objects_created(&self) -> Option<u64> {
        self.with_ref(|res| res.renderer.resources_created().total())
    }

    /// A target of its own for a timing run, so the viewport's image is left alone.
    pub fn new_target(&self, size: [u32; 2], msaa: Msaa) -> Result<RenderTarget, String> {
        let device = &self.render_state.device;
        crate::render::gpu_errors::catch(device, "the timing run's target", || {
            RenderTarget::new(device, size[0], size[1], msaa).map_err(|e| e.to_string())
        })
        .and_then(|r| r)
    }

    /// One timed frame of `scene` with `mode` into `target` with the viewport's renderer,
    /// waited for; returns its times and the measurements that are the caller's: this frame's,
    /// and earlier ones `ours` claims. Measurements of the viewport's own passes that arrive
    /// meanwhile are handed back to the viewport.
    pub fn timed_frame(
        &self,
        scene: &Scene,
        mode: DrawMode,
        target: &RenderTarget,
        ours: impl Fn(MeasurementId) -> bool,
    ) -> Result<(FrameTimes, Vec<PassMeasurement>), String> {
        self.with(|res| {
            let times =
                timed_frame(&mut res.renderer, scene, mode, target).map_err(|e| e.to_string())?;
            let claimed = claim_measurements(res, |id| Some(id) == times.id || ours(id))?;
            Ok((times, claimed))
        })
        .unwrap_or_else(|| Err(NOT_SET_UP.into()))
    }

    /// The measurements `ours` claims that have arrived since the last call (a browser's come
    /// a frame or more after their frame); the viewport's own go back to it.
    pub fn arrived_measurements(
        &self,
        ours: impl Fn(MeasurementId) -> bool,
    ) -> Result<Vec<PassMeasurement>, String> {
        self.with(|res| claim_measurements(res, ours))
            .unwrap_or_else(|| Err(NOT_SET_UP.into()))
    }

    /// The report of a timing run on this device.
    pub fn timing_report(
        &self,
        msaa: Msaa,
        warmup_frames: u32,
        measured_frames: u32,
        rows: Vec<TimingRow>,
    ) -> Option<TimingReport> {
        self.with_ref(|res| {
            TimingReport::new(&res.renderer, msaa, warmup_frames, measured_frames, rows)
        })
    }
}

/// Every measurement that has arrived (natively waited for, as a timing frame needs; in a
/// browser those still on their way come later), split into `ours` and the viewport's, which
/// it records.
fn claim_measurements(
    res: &mut ViewportResources,
    ours: impl Fn(MeasurementId) -> bool,
) -> Result<Vec<PassMeasurement>, String> {
    let (mut claimed, viewport): (Vec<_>, Vec<_>) = res
        .renderer
        .settle_measurements()
        .map_err(|e| e.to_string())?
        .partition(|m| ours(m.id));
    for m in &viewport {
        res.record(m);
    }
    // Those the viewport's frame found first (a browser's arrive between frames).
    let kept = std::mem::take(&mut res.others);
    let (found, others): (Vec<_>, Vec<_>) = kept.into_iter().partition(|m| ours(m.id));
    res.others = others.into();
    claimed.extend(found);
    Ok(claimed)
}
