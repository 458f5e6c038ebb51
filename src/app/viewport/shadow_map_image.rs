//! The shadow-map window's image: the renderer's depth array drawn as grey by
//! [`ShadowPreview`] and registered with egui's renderer once (updated in place only when the
//! preview texture is replaced, i.e. when the map's size changes).

use std::sync::Mutex;

use egui_wgpu::wgpu;

use crate::render::shadow_preview::{DepthShading, ShadowPreview};

/// The preview pass and egui's id for its texture; made when the window first shows a map.
#[derive(Default)]
pub struct ShadowMapImages {
    state: Mutex<Option<Preview>>,
}

struct Preview {
    pass: ShadowPreview,
    /// egui's id and the texture view it was registered with.
    registered: Option<(egui::TextureId, wgpu::TextureView)>,
}

impl ShadowMapImages {
    /// Live shader editing: the preview's pipeline again, if `files` touch its module (made
    /// now if the window has not shown a map yet, so the edited version is the one it uses).
    pub fn reload(
        &self,
        device: &wgpu::Device,
        set: &crate::render::ShaderSet,
        files: &[String],
    ) -> crate::render::ShaderReload {
        let module = crate::render::shaders::Module::ShadowPreview;
        if !files.iter().any(|f| module.uses(f)) {
            return Default::default();
        }
        let Ok(mut guard) = self.state.lock() else {
            return Default::default();
        };
        let preview = guard.get_or_insert_with(|| Preview {
            pass: ShadowPreview::new(device),
            registered: None,
        });
        preview.pass.reload(device, set, files)
    }

    /// Draws layer `layer` of `depth_maps` as grey and returns egui's id for the image:
    /// `Ok(None)` when there is no depth array to draw from. The image is last frame's map
    /// (this pass is submitted before the frame that renders the new one), which a person
    /// cannot tell apart.
    pub fn image(
        &self,
        render_state: &egui_wgpu::RenderState,
        depth_maps: Option<&wgpu::TextureView>,
        layer: u32,
        shading: DepthShading,
    ) -> Result<Option<egui::TextureId>, String> {
        let Some(depth_maps) = depth_maps else {
            return Ok(None);
        };
        let (device, queue) = (&render_state.device, &render_state.queue);
        let mut guard = self
            .state
            .lock()
            .map_err(|_| "the shadow-map preview failed earlier".to_owned())?;
        let preview = guard.get_or_insert_with(|| Preview {
            pass: ShadowPreview::new(device),
            registered: None,
        });
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("shadelab::shadow_map_preview"),
        });
        preview
            .pass
            .encode(device, queue, &mut encoder, depth_maps, layer, shading)
            .map_err(|e| e.to_string())?;
        queue.submit([encoder.finish()]);
        let Some(output) = preview.pass.output().cloned() else {
            return Ok(None);
        };
        let mut renderer = render_state.renderer.write();
        let id = match &preview.registered {
            Some((id, view)) if *view == output => *id,
            Some((id, _)) => {
                renderer.update_egui_texture_from_wgpu_texture(
                    device,
                    &output,
                    wgpu::FilterMode::Nearest,
                    *id,
                );
                *id
            }
            None => renderer.register_native_texture(device, &output, wgpu::FilterMode::Nearest),
        };
        preview.registered = Some((id, output));
        Ok(Some(id))
    }
}
