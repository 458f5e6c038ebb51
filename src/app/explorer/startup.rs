//! Start-up and recovery: what the app starts with, and the autosave session that keeps the
//! scene between runs.
//!
//! The user's choices come from eframe's storage and the scene from the autosave (see the rule
//! in `state.rs`). The scene is, in order: a scene given on the command line; else the last
//! session's, if it closed cleanly; else the default. A session that crashed has its scene
//! offered in a dialog instead of opened, since that scene may be what crashed it.

use egui::util::undoer::Undoer;

use super::dialogs::Dialogs;
use super::gpu_reports::GpuReports;
use super::screenshot::ScreenshotPlan;
use super::timeline::Timeline;
use super::view::View;
use super::{Edits, ShadelabApp};
use crate::app::autosave::{Autosave, LastSession};
use crate::app::live_shaders::LiveShaders;
use crate::app::messages::Messages;
use crate::app::options::AppOptions;
use crate::app::state::{AppState, STORAGE_KEY};
use crate::app::viewport::WindowGpu;
use crate::scene::{MaterialLibrary, Scene};

/// The autosave, and a crashed session's scene until the user restores or discards it.
pub(super) struct Session {
    autosave: Option<Autosave>,
    recovery: Option<Scene>,
}

impl Session {
    /// Call every frame: autosaves a changed scene after a pause; an error message if that
    /// failed. Nothing is saved while a recovered scene is on offer, so the autosave still
    /// holds it.
    pub fn autosave(&mut self, scene: &Scene, now: f64) -> Option<String> {
        if self.recovery.is_some() {
            return None;
        }
        self.autosave.as_mut()?.tick(scene, now)
    }

    /// A clean exit: the scene is saved and the next start opens it.
    pub fn finish(&mut self, scene: &Scene) {
        if let Some(autosave) = &mut self.autosave {
            autosave.finish(scene);
        }
    }
}

/// The first state: the saved choices (unless reset) with the scene chosen as the module says,
/// and the scene a crashed session left, when it differs from that.
fn initial_state(
    options_scene: Option<Scene>,
    reset: bool,
    saved: Option<AppState>,
    last: LastSession,
) -> (AppState, Option<Scene>) {
    let saved = saved.filter(|_| !reset);
    let had_choices = saved.is_some();
    let mut state = saved.unwrap_or_default();
    let mut crashed = None;
    match (options_scene, last) {
        (Some(scene), last) => {
            state.set_scene(scene);
            if let LastSession::Crashed(left) = last {
                crashed = Some(left);
            }
        }
        (None, LastSession::Closed(scene)) if !reset => {
            if had_choices {
                // The saved choices hold this session's home camera.
                state.scene = scene;
                state.clamp_selection();
            } else {
                state.set_scene(scene);
            }
        }
        (None, LastSession::Crashed(left)) => {
            state.set_scene(Scene::default());
            crashed = Some(left);
        }
        (None, _) => state.set_scene(Scene::default()),
    }
    // Offer a crashed session's scene only when it differs from what we start with.
    let recovery = crashed.filter(|left| *left != state.scene);
    (state, recovery)
}

impl ShadelabApp {
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Self {
        let saved = cc
            .storage
            .and_then(|s| eframe::get_value::<AppState>(s, STORAGE_KEY));
        let (autosave, last) = match options.data_dir {
            Some(dir) => {
                let (autosave, last) = Autosave::start(dir);
                (Some(autosave), last)
            }
            None => (None, LastSession::Nothing),
        };
        let (state, recovery) = initial_state(options.scene, options.reset, saved, last);
        // egui_wgpu's render state goes to the viewport, which alone uses it from here on.
        let gpu = cc.wgpu_render_state.as_ref().map(WindowGpu::install);
        Self {
            timeline: Timeline::new(state.scene.settings.model),
            view: View::new(gpu.as_ref()),
            shaders: LiveShaders::start(options.shaders, &cc.egui_ctx, gpu.as_ref()),
            state,
            measure: Default::default(),
            library: MaterialLibrary::builtin(),
            undoer: Undoer::default(),
            messages: Messages::default(),
            gpu,
            gpu_reports: GpuReports::default(),
            session: Session { autosave, recovery },
            dialogs: Dialogs::default(),
            screenshot: options
                .screenshot_after
                .map(|(after, path)| ScreenshotPlan::new(after, path)),
        }
    }

    /// "Restore your scene?" while a crashed session's scene is on offer.
    pub(super) fn recovery_dialog(&mut self, ctx: &egui::Context) {
        let Some(scene) = &self.session.recovery else {
            return;
        };
        let mut choice = None;
        egui::Window::new("Restore your scene?")
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label("shadelab did not close cleanly last time.");
                ui.label(format!(
                    "An autosaved scene with {} objects and {} lights can be restored.",
                    scene.objects.len(),
                    scene.lights.len()
                ));
                ui.horizontal(|ui| {
                    if ui.button("Restore").clicked() {
                        choice = Some(true);
                    }
                    if ui.button("Discard").clicked() {
                        choice = Some(false);
                    }
                });
            });
        match choice {
            Some(true) => {
                if let Some(scene) = self.session.recovery.take() {
                    self.undoer.add_undo(&Edits::of(&self.state.scene));
                    self.state.set_scene(scene);
                }
            }
            Some(false) => self.session.recovery = None,
            None => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::camera_control::CameraMode;

    fn scene(shininess: f32) -> Scene {
        let mut scene = Scene::default();
        scene.objects[0].material.shininess = shininess;
        scene
    }

    fn choices() -> AppState {
        AppState {
            camera_mode: CameraMode::Orbit,
            ..AppState::default()
        }
    }

    #[test]
    fn a_clean_last_session_reopens_its_scene_with_the_saved_choices() {
        let (state, recovery) = initial_state(
            None,
            false,
            Some(choices()),
            LastSession::Closed(scene(5.0)),
        );
        assert_eq!(state.scene, scene(5.0));
        assert_eq!(state.camera_mode, CameraMode::Orbit);
        assert_eq!(recovery, None);
    }

    #[test]
    fn reset_ignores_the_choices_and_the_last_scene_but_still_offers_a_crashed_one() {
        let (state, recovery) =
            initial_state(None, true, Some(choices()), LastSession::Closed(scene(5.0)));
        assert_eq!(state, AppState::default());
        assert_eq!(recovery, None);
        let (state, recovery) = initial_state(
            None,
            true,
            Some(choices()),
            LastSession::Crashed(scene(5.0)),
        );
        assert_eq!(state, AppState::default());
        assert_eq!(recovery, Some(scene(5.0)));
    }

    #[test]
    fn a_crashed_scene_is_offered_not_opened_and_only_when_it_differs() {
        let (state, recovery) = initial_state(None, false, None, LastSession::Crashed(scene(5.0)));
        assert_eq!(state.scene, Scene::default());
        assert_eq!(recovery, Some(scene(5.0)));
        let (_, recovery) =
            initial_state(None, false, None, LastSession::Crashed(Scene::default()));
        assert_eq!(recovery, None, "the same scene is not worth a dialog");
    }

    #[test]
    fn a_scene_from_the_command_line_wins_and_its_camera_is_home() {
        let mut given = scene(9.0);
        given.camera.position.x = 3.0;
        let (state, _) = initial_state(
            Some(given.clone()),
            false,
            Some(choices()),
            LastSession::Closed(scene(5.0)),
        );
        assert_eq!(state.scene, given);
        assert_eq!(state.home_camera, given.camera);
        assert_eq!(state.camera_mode, CameraMode::Orbit, "the choices stay");
    }
}
