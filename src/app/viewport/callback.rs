//! The paint callback: the one frame's request the UI adds, drawn in `prepare`, composited in
//! `paint`.

use egui_wgpu::wgpu;

use super::ViewportResources;
use crate::app::split_view::Second;
use crate::app::traced_reference::TracedImage;
use crate::radiosity::RadiosityFrame;
use crate::render::{CompositeMode, DrawMode, Msaa};
use crate::scene::Scene;
use crate::shading::ShadingModel;

/// One frame's request: what to draw and how big.
pub struct ViewportCallback {
    pub scene: Scene,
    pub model: ShadingModel,
    pub size: [u32; 2],
    pub msaa: Msaa,
    /// The split view's B side and how to show both (split or difference).
    pub split: Option<(Second, CompositeMode)>,
    /// The traced reference's latest image, when B shows it (it may be of an older view, or
    /// of another size: then B is cleared until the new one is traced).
    pub traced: Option<TracedImage>,
    /// The radiosity solution so far, when there is one: what the radiosity views draw.
    pub radiosity: Option<RadiosityFrame>,
}

impl ViewportCallback {
    /// Asks egui to draw this request in `rect`: `prepare` and `paint` run when egui paints.
    pub fn add_to(self, painter: &egui::Painter, rect: egui::Rect) {
        painter.add(egui_wgpu::Callback::new_paint_callback(rect, self));
    }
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
        res.upload_radiosity(self.radiosity.as_ref());
        let aspect = self.size[0] as f32 / self.size[1] as f32;
        match res.renderer.prepare(&self.scene, aspect) {
            Ok(()) => {
                if let Some(targets) = &res.target {
                    let view = self.scene.settings.radiosity.view;
                    res.renderer.encode_measured(
                        encoder,
                        DrawMode::for_view(view, self.model),
                        &targets.a,
                    );
                    match self.split {
                        Some((Second::Model(second, view), _)) => {
                            let mode = DrawMode::for_view(view, second);
                            res.renderer.encode_mode(encoder, mode, &targets.b);
                        }
                        Some((Second::TracedReference, _)) => {
                            let image = self.traced.as_ref().filter(|t| {
                                t.image.dimensions() == (targets.b.width, targets.b.height)
                            });
                            match image {
                                // Uploaded once per traced image, into the existing texture.
                                Some(t) if res.traced_uploaded != Some(t.generation) => {
                                    targets.b.write_rgba(queue, &t.image);
                                    res.traced_uploaded = Some(t.generation);
                                }
                                Some(_) => {}
                                None => {
                                    targets.b.clear(encoder, self.scene.settings.background);
                                    res.traced_uploaded = None;
                                }
                            }
                        }
                        None => {}
                    }
                }
                let mode = self.split.map_or(CompositeMode::Single, |(_, mode)| mode);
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
            let bind_group = if self.split.is_some() {
                &targets.pair
            } else {
                &targets.single
            };
            res.compositor.draw(pass, bind_group);
        }
    }
}
