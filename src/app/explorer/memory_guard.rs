//! The memory budgets in the window: the scene's CPU budget for its meshes (which a file is
//! checked against when it loads) and the GPU memory budget. The viewport's renderer refuses a frame over the budget
//! before it makes anything (the view keeps its last image); this keeps such a scene from
//! staying: an edit that takes the scene over the budget is undone with the sentence that says
//! why, a file over it is refused like any bad file (`file_actions`), and a scene that starts
//! over it (an autosave made under a larger budget) opens with its costliest effects off. So the
//! window keeps drawing and the autosave, which runs after this, never holds such a scene.

use super::ShadelabApp;
use crate::app::viewport::WindowGpu;
use crate::render::Msaa;
use crate::scene::{AoTechnique, RadiosityView, Scene, ShadowTechnique};

/// The last scene the viewport could draw within the budget, with the view it was checked for.
#[derive(Default)]
pub(super) struct MemoryGuard {
    drawable: Option<(Scene, [u32; 2], Msaa)>,
}

/// Whether `scene`'s meshes fit the scene's CPU memory budget (as a file's must) and the
/// window's viewport can draw it within the GPU memory budget (always, without a GPU).
pub(super) fn fits(
    gpu: Option<&WindowGpu>,
    scene: &Scene,
    size: [u32; 2],
    msaa: Msaa,
) -> Result<(), String> {
    scene.check_mesh_budget()?;
    match gpu {
        Some(gpu) => gpu.check_memory(scene, size, msaa),
        None => Ok(()),
    }
}

impl ShadelabApp {
    /// Call once per frame, after every edit and before the autosave.
    pub(super) fn guard_memory(&mut self) {
        let size = self.view.pixels.map(|side| side.max(1));
        let msaa = self.state.msaa();
        let unchanged =
            self.memory.drawable.as_ref().is_some_and(|(scene, s, m)| {
                *s == size && *m == msaa && *scene == self.state.scene
            });
        if unchanged {
            return;
        }
        let Err(why) = fits(self.gpu.as_ref(), &self.state.scene, size, msaa) else {
            self.memory.drawable = Some((self.state.scene.clone(), size, msaa));
            return;
        };
        match self.memory.drawable.clone() {
            Some((last, _, last_msaa)) => {
                // The camera cannot take the scene over the budget: it stays where the user
                // moved it.
                let camera = self.state.scene.camera.clone();
                self.state.scene = last;
                self.state.scene.camera = camera;
                self.state.msaa = last_msaa == Msaa::X4;
                self.state.clamp_selection();
                self.messages
                    .error(format!("That change was undone: {why}."));
            }
            None => {
                let off = relieve(&mut self.state.scene);
                let still = fits(self.gpu.as_ref(), &self.state.scene, size, msaa).err();
                let mut message = format!("The scene does not fit the GPU memory budget: {why}.");
                if !off.is_empty() {
                    message.push_str(&format!(" It is open with {} off.", off.join(" and ")));
                }
                if let Some(still) = still {
                    message.push_str(&format!(" It still does not fit: {still}."));
                } else {
                    self.memory.drawable = Some((self.state.scene.clone(), size, msaa));
                }
                // A warning, not the error dialog, which would say the scene was not changed.
                self.messages.warn(message);
            }
        }
    }
}

/// Switches off the effects that take GPU memory beyond the targets and meshes; returns their
/// names.
fn relieve(scene: &mut Scene) -> Vec<&'static str> {
    let settings = &mut scene.settings;
    let mut off = Vec::new();
    if settings.shadows.technique != ShadowTechnique::Off {
        settings.shadows.technique = ShadowTechnique::Off;
        off.push("shadow maps");
    }
    if settings.ambient_occlusion.technique != AoTechnique::Off {
        settings.ambient_occlusion.technique = AoTechnique::Off;
        off.push("SSAO");
    }
    if settings.radiosity.view != RadiosityView::Direct {
        settings.radiosity.view = RadiosityView::Direct;
        off.push("the radiosity view");
    }
    off
}
