//! Start-up: what the app starts with, and the autosave session that keeps the scene between
//! runs.
//!
//! The user's choices come from eframe's storage and the scene from the autosave (see the rule
//! in `state.rs`). The scene is, in order: a scene given on the command line; else the last
//! session's, if it closed cleanly and its newest autosave reads; else the default. Any other
//! autosave found (a crashed session's, which may be what crashed it; an older version when
//! the newest could not be read) is offered in a dialog instead of opened (`recovery.rs`).
//! Whatever could not be read (an autosave, the stored window state) is kept aside and
//! reported, never silently replaced.

use egui::util::undoer::Undoer;

use super::ShadelabApp;
use super::file_actions::Document;
use super::file_requests::FileRequests;
use super::gpu_reports::GpuReports;
use super::screenshot::ScreenshotPlan;
use super::timeline::Timeline;
use super::view::View;
use super::windows::Windows;
use crate::app::autosave::{Autosave, Autosaved, Ending, LastSession};
use crate::app::documents;
use crate::app::live_shaders::LiveShaders;
use crate::app::messages::Messages;
use crate::app::options::AppOptions;
use crate::app::panels;
use crate::app::radiosity::RadiosityJob;
use crate::app::state::AppState;
use crate::app::ui_state;
use crate::app::viewport::WindowGpu;
use crate::scene::{MaterialLibrary, Scene};

/// The autosave, and what start-up has to tell the user until they answer.
pub(super) struct Session {
    autosave: Option<Autosave>,
    /// The autosave on offer, until the user restores or discards it.
    pub recovery: Option<Recovery>,
    /// What start-up found unreadable, until the user has read it.
    pub notes: Vec<String>,
}

/// An autosave on offer, and why it is offered.
pub(super) struct Recovery {
    pub autosaved: Autosaved,
    pub ending: Ending,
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

    /// Seconds until a changed scene is autosaved, if one waits (see [`Autosave::due_in`]).
    pub fn autosave_due_in(&self, now: f64) -> Option<f64> {
        if self.recovery.is_some() {
            return None;
        }
        self.autosave.as_ref()?.due_in(now)
    }

    /// The offered autosave was declined: it is kept aside until the next clean exit.
    /// Returns where, or why it could not be.
    pub fn decline(&mut self, recovery: &Recovery) -> Result<std::path::PathBuf, String> {
        match &self.autosave {
            Some(autosave) => autosave.decline(&recovery.autosaved.path),
            None => Err("autosave is off".into()),
        }
    }

    /// Autosaves `scene` now if it differs from the last autosave; why that failed, if it
    /// did. `None` also when autosave is off or a recovered scene is on offer (then nothing is
    /// written, and nothing of the user's is at stake in it).
    pub fn save_now(&mut self, scene: &Scene) -> Option<String> {
        if self.recovery.is_some() {
            return None;
        }
        let autosave = self.autosave.as_mut()?;
        if autosave.holds(scene) {
            return None;
        }
        autosave.save(scene)
    }

    /// A clean exit: the scene is saved and the next start opens it; with the restore question
    /// still open, nothing is written over the offered autosave and the next start asks again.
    pub fn finish(&mut self, scene: &Scene) {
        let Some(autosave) = &mut self.autosave else {
            return;
        };
        if self.recovery.is_some() {
            autosave.leave_unanswered();
        } else {
            autosave.finish(scene);
        }
    }
}

/// The first state: the saved choices (unless reset) with the scene chosen as the module says,
/// and the autosave to offer, when it differs from that scene.
fn initial_state(
    options_scene: Option<Scene>,
    reset: bool,
    saved: Option<AppState>,
    last: LastSession,
) -> (AppState, Option<Autosaved>) {
    let saved = saved.filter(|_| !reset);
    let had_choices = saved.is_some();
    let mut state = saved.unwrap_or_default();
    let reopened = last.reopens().cloned();
    match (options_scene, reopened) {
        (Some(scene), _) => {
            state.set_scene(scene);
            // Not the last session's file: the caller names the scene's own, if it has one.
            state.current_file = None;
            state.current_file_version = None;
        }
        (None, Some(scene)) if !reset => {
            if had_choices {
                // The saved choices hold this session's home camera.
                state.scene = scene;
                state.clamp_selection();
            } else {
                state.set_scene(scene);
            }
        }
        (None, _) => state.set_scene(Scene::default()),
    }
    // Offer an autosave only when it differs from what we start with.
    let offer = last.offer().filter(|found| found.scene != state.scene);
    (state, offer)
}

impl ShadelabApp {
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Self {
        let mut notes = Vec::new();
        let saved = ui_state::restore(cc.storage).unwrap_or_else(|problem| {
            notes.push(problem);
            None
        });
        if let Some(dir) = &options.data_dir {
            notes.extend(ui_state::check_file(dir));
        }
        let (autosave, last) = match options.data_dir {
            Some(dir) => {
                let (autosave, last) = Autosave::start(dir);
                (Some(autosave), last)
            }
            None => (None, LastSession::nothing()),
        };
        notes.extend(last.unreadable.iter().map(|u| u.describe()));
        let ending = last.ending;
        let (mut state, offer) = initial_state(options.scene, options.reset, saved, last);
        if let Some(found) = &offer {
            // For the log (a browser's console, where the web test reads it).
            log::info!(
                "shadelab: offering the last session's autosave ({} objects, {})",
                found.scene.objects.len(),
                found.scene.settings.model.label()
            );
        }
        if let Some((path, version)) = &options.scene_file {
            documents::make_current(&mut state, path, *version);
        }
        let mut messages = Messages::default();
        for note in &notes {
            // Also to the log (info: a browser's console shows it, the desktop's stderr not).
            log::info!("shadelab: {note}");
            messages.warn(note.clone());
        }
        let document = Document::at_start(&state);
        // egui_wgpu's render state goes to the viewport, which alone uses it from here on.
        let gpu = cc
            .wgpu_render_state
            .as_ref()
            .map(|render_state| WindowGpu::install(render_state, options.gpu_memory));
        let radiosity = RadiosityJob::new(
            crate::app::radiosity::form_factors,
            gpu.as_ref().map(WindowGpu::handles),
            Some(cc.egui_ctx.clone()),
        );
        Self {
            radiosity,
            timeline: Timeline::new(state.scene.settings.model),
            view: View::new(gpu.as_ref()),
            shaders: LiveShaders::start(options.shaders, &cc.egui_ctx, gpu.as_ref()),
            state,
            windows: Windows::default(),
            sections: panels::side_panel(),
            library: MaterialLibrary::builtin(),
            undoer: Undoer::default(),
            messages,
            gpu,
            gpu_reports: GpuReports::default(),
            reads: Default::default(),
            session: Session {
                autosave,
                recovery: offer.map(|autosaved| Recovery { autosaved, ending }),
                notes,
            },
            document,
            files: FileRequests {
                kind: options.file_dialogs,
                ..FileRequests::default()
            },
            screenshot: options
                .screenshot_after
                .map(|(after, path)| ScreenshotPlan::new(after, path)),
            frame_report: None,
            memory: Default::default(),
            close: Default::default(),
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    use super::*;
    use crate::app::camera_control::CameraMode;

    fn scene(shininess: f32) -> Scene {
        let mut scene = Scene::default();
        scene.objects[0].material.shininess = shininess;
        scene
    }

    /// A last session that ended so, with `scene` as its newest (or an older) autosave.
    fn last(ending: Ending, scene: Scene, newest: bool) -> LastSession {
        LastSession {
            ending,
            found: Some(Autosaved {
                scene,
                path: PathBuf::from("/data/autosave.ron"),
                written: None,
                newest,
            }),
            unreadable: Vec::new(),
        }
    }

    fn closed(scene: Scene) -> LastSession {
        last(Ending::Clean, scene, true)
    }

    fn crashed(scene: Scene) -> LastSession {
        last(Ending::Crashed, scene, true)
    }

    fn choices() -> AppState {
        AppState {
            camera_mode: CameraMode::Orbit,
            ..AppState::default()
        }
    }

    #[test]
    fn a_clean_last_session_reopens_its_scene_with_the_saved_choices() {
        let (state, recovery) = initial_state(None, false, Some(choices()), closed(scene(5.0)));
        assert_eq!(state.scene, scene(5.0));
        assert_eq!(state.camera_mode, CameraMode::Orbit);
        assert_eq!(recovery, None);
    }

    #[test]
    fn reset_ignores_the_choices_and_the_last_scene_but_still_offers_a_crashed_one() {
        let (state, recovery) = initial_state(None, true, Some(choices()), closed(scene(5.0)));
        assert_eq!(state, AppState::default());
        assert_eq!(recovery, None);
        let (state, recovery) = initial_state(None, true, Some(choices()), crashed(scene(5.0)));
        assert_eq!(state, AppState::default());
        assert_eq!(recovery.map(|r| r.scene), Some(scene(5.0)));
    }

    #[test]
    fn a_crashed_scene_is_offered_not_opened_and_only_when_it_differs() {
        let (state, recovery) = initial_state(None, false, None, crashed(scene(5.0)));
        assert_eq!(state.scene, Scene::default());
        assert_eq!(recovery.map(|r| r.scene), Some(scene(5.0)));
        let (_, recovery) = initial_state(None, false, None, crashed(Scene::default()));
        assert_eq!(recovery, None, "the same scene is not worth a dialog");
    }

    #[test]
    fn a_scene_from_the_command_line_wins_and_its_camera_is_home() {
        let mut given = scene(9.0);
        given.camera.position.x = 3.0;
        let last_file = AppState {
            current_file: Some(PathBuf::from("/s/last.ron")),
            ..choices()
        };
        let (state, _) = initial_state(
            Some(given.clone()),
            false,
            Some(last_file),
            closed(scene(5.0)),
        );
        assert_eq!(state.scene, given);
        assert_eq!(state.home_camera, given.camera);
        assert_eq!(state.camera_mode, CameraMode::Orbit, "the choices stay");
        assert_eq!(
            state.current_file, None,
            "the last session's file is not this scene's"
        );
    }

    #[test]
    fn an_older_version_is_offered_even_after_a_clean_exit() {
        // The newest autosave could not be read: the one before it is not what the user last
        // had, so it is offered, not opened.
        let (state, recovery) =
            initial_state(None, false, None, last(Ending::Clean, scene(5.0), false));
        assert_eq!(state.scene, Scene::default());
        assert_eq!(recovery.map(|r| r.scene), Some(scene(5.0)));
        let (state, recovery) = initial_state(
            None,
            false,
            None,
            last(Ending::Unanswered, scene(6.0), true),
        );
        assert_eq!(state.scene, Scene::default());
        assert_eq!(recovery.map(|r| r.scene), Some(scene(6.0)), "asked again");
    }
}
