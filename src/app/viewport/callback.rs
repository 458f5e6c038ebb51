//! The paint callback: the one frame's request the UI adds, drawn in `prepare`, composited in
//! `paint`.

use egui_wgpu::wgpu;

use super::ViewportResources;
use crate::app::split_view::Second;
use crate::app::traced_reference::TracedImage;
use crate::radiosity::RadiosityFrame;
use crate::render::split::{CpuImage, SideB};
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
    /// The traced reference's latest image of this scene, when B shows it (it may be of an
    /// older camera, or of another size: then B is cleared until the new one is traced); `None`
    /// while this scene has none, and B is cleared to the background.
    pub traced: Option<TracedImage>,
    /// The radiosity solution so far, when there is one: what the radiosity views draw.
    pub radiosity: Option<RadiosityFrame>,
}

impl ViewportCallback {
    /// Asks egui to draw this request in `rect`: `prepare` and `paint` run when egui paints.
    pub fn add_to(self, painter: &egui::Painter, rect: egui::Rect) {
        painter.add(egui_wgpu::Callback::new_paint_callback(rect, self));
    }

    /// The app's choice of B as the render side draws it.
    fn side_b(&self) -> SideB<'_> {
        match self.split {
            None => SideB::Nothing,
            Some((Second::Model(model, view), _)) => SideB::Mode(DrawMode::for_view(view, model)),
            Some((Second::TracedReference, _)) => SideB::Image {
                image: self.traced.as_ref().map(|t| CpuImage {
                    image: &t.image,
                    generation: t.generation,
                }),
                background: self.scene.settings.background,
            },
        }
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
        // The newest of the viewport's results; the older ones are dropped.
        res.take_arrived();
        if let Err(e) = res.view.ensure(device, self.size, self.msaa) {
            res.last_error = Some(e.to_string());
            return Vec::new();
        }
        res.upload_radiosity(self.radiosity.as_ref());
        let a = DrawMode::for_view(self.scene.settings.radiosity.view, self.model);
        let b = self.side_b();
        let prepared = res.view.prepare(&mut res.renderer, &self.scene, a, &b);
        // An environment that cannot be read leaves the scene drawable without it: it is drawn,
        // and the error is still reported.
        let drawable = prepared
            .as_ref()
            .err()
            .is_none_or(|e| e.leaves_frame_drawable());
        if drawable {
            if let Some(id) = res.view.record(&mut res.renderer, encoder, a, b) {
                res.measuring(id);
            }
            let mode = self.split.map_or(CompositeMode::Single, |(_, mode)| mode);
            res.view.set_mode(queue, mode);
            res.last_size = self.size;
        }
        res.last_error = prepared.err().map(|e| e.to_string());
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(res) = resources.get::<ViewportResources>() {
            res.view.draw(pass);
        }
    }
}
