//! The effects' first draws, made once at start-up. llvmpipe compiles a pipeline's code at the
//! first draw that uses it, and the shadow depth pipelines are built the first time a scene
//! casts shadows: without this, the frame that opens a scene with shadow maps and SSAO (the
//! `shadows.ron` example) paid for both (docs/performance.md, "Opening an example").

use glam::Vec3;

use super::Renderer;
use crate::render::core::target::{Msaa, RenderTarget};
use crate::render::draw_constants::Specialisation;
use crate::render::error::RenderError;
use crate::scene::{
    AoTechnique, Light, LightKind, SHADOW_RESOLUTIONS, Scene, ShadowCull, ShadowTechnique, TermView,
};
use crate::shading::ShadingModel;

/// Side of the warm-up frames' target: large enough to draw into, small enough to cost
/// nothing. Their shadow maps have the smallest resolution a scene may ask for; both are made
/// again at the size a real scene asks for.
const SIDE: u32 = 16;

impl Renderer {
    /// Draws a few tiny frames with every effect on: a light of each kind casting shadows
    /// (each [`ShadowCull`], so every depth pipeline is built and drawn once) and SSAO, with
    /// the generic pipelines, which draw a scene's first frames until its specialised ones are
    /// built. For the window, once at start-up; the bench and the tests draw what they measure.
    pub fn warm_up_effects(&mut self) -> Result<(), RenderError> {
        let specialisation = std::mem::replace(&mut self.specialisation, Specialisation::Generic);
        let prefetch = std::mem::replace(&mut self.prefetch_models, false);
        let drawn = self.draw_warm_up_frames();
        self.specialisation = specialisation;
        self.prefetch_models = prefetch;
        drawn
    }

    fn draw_warm_up_frames(&mut self) -> Result<(), RenderError> {
        let target = RenderTarget::new(&self.device, SIDE, SIDE, Msaa::Off)?;
        self.created.textures += target.texture_count();
        let mut scene = effects_scene();
        for cull in ShadowCull::ALL {
            scene.settings.shadows.cull = cull;
            self.render(&scene, ShadingModel::default(), &target)?;
        }
        // The compiles happen when the device runs the draws: wait here, not in a frame.
        let _ = self.device.poll(wgpu::PollType::Wait {
            submission_index: None,
            timeout: None,
        });
        Ok(())
    }
}

/// The thesis scene with shadow maps and SSAO on, lit by one light of each kind, all casting.
fn effects_scene() -> Scene {
    let mut scene = Scene::default();
    let lamp = Light::default();
    scene.lights = LightKind::ALL
        .into_iter()
        .map(|kind| Light {
            kind,
            direction: Vec3::ZERO - lamp.position,
            ..lamp.clone()
        })
        .collect();
    let settings = &mut scene.settings;
    settings.term = TermView::Full;
    settings.shadows.technique = ShadowTechnique::Map;
    settings.shadows.resolution = *SHADOW_RESOLUTIONS.start();
    settings.ambient_occlusion.technique = AoTechnique::Ssao;
    scene
}
