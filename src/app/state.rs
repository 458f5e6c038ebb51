//! What the UI edits, and which of it outlives the app.
//!
//! **The rule.** A choice the user made persists; a value that is the middle of an action, a
//! result, or anything on the GPU does not, and is not in this struct at all.
//!
//! - **The scene** persists once, in the autosave file (`autosave.rs`: written a few seconds
//!   after each change and on exit, and what crash recovery offers). So it is `#[serde(skip)]`
//!   here: eframe's storage holding a second, older copy is what made two versions of one
//!   scene possible.
//! - **Persisted here**, in eframe's storage: how the user looks at the scene (camera mode, fly
//!   speed, the camera `R` returns to, MSAA, the split view, the frame-time plot, the gizmo
//!   mode, the light's orbit, and the windows that are views of the scene: the pixel
//!   inspector, the shader-source pane and the shadow-map window with its face and shading),
//!   what they work on (the selection and focus, clamped to the scene on load) and their files
//!   (current, recent, and what the current file held when last read or written, so that an
//!   edit by another program is noticed even across a restart), the side panel's tab, and
//!   whether the first-run hint was dismissed.
//!   `#[serde(default)]`: state saved by an older version loads, a field it lacks starts at its
//!   default, and a field it has that is gone (`scene`, `problem`) is ignored; the open flags
//!   it kept as three fields are read into `windows` ([`AppState::from_ron`]).
//! - **Every window's open flag** is in one set, `windows` ([`OpenWindows`]), which writes only
//!   the views of the scene named above: a dialog (help, Measure, Save image, the file dialog,
//!   "Scene changed on disk") is the middle of an action and never reopens at start.
//! - **Not persisted, so kept elsewhere**: messages to the user (`messages.rs`), the notices
//!   shown while there is something to say (an unseen error, the Restore offer), a clicked
//!   pixel's report, a running timing, undo history, frame times, and every GPU object. They
//!   live in the windows' and the explorer's own parts.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::camera_control::CameraMode;
use super::disk_version::DiskVersion;
use super::gizmo::GizmoMode;
use super::open_windows::{OpenWindows, WindowId};
use super::side_tab::SideTab;
use super::split_view::SplitView;
use crate::render::Msaa;
use crate::scene::{Camera, Light, Object, RenderSettings, Scene};

pub const STORAGE_KEY: &str = "shadelab";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct AppState {
    /// Persisted by the autosave, not with the rest (see the rule above).
    #[serde(skip)]
    pub scene: Scene,
    /// The camera `R` returns to.
    pub home_camera: Camera,
    pub camera_mode: CameraMode,
    /// Fly speed, scene units per second.
    pub fly_speed: f32,
    pub msaa: bool,
    pub show_plot: bool,
    pub orbit_light: bool,
    /// Degrees per second the light turns about the vertical axis through the selected object.
    pub orbit_speed: f32,
    pub selected_object: usize,
    pub selected_light: usize,
    /// What the gizmo and the inspector act on.
    pub focus: Focus,
    /// The scene file last opened or saved.
    pub current_file: Option<PathBuf>,
    /// What `current_file` held when it was last opened or saved, to tell at Save whether
    /// another program changed it since.
    pub current_file_version: Option<DiskVersion>,
    /// Most recent first, at most `documents::MAX_RECENT`.
    pub recent_files: Vec<PathBuf>,
    /// Split or difference view settings (saved as `comparison` before it was renamed).
    #[serde(alias = "comparison")]
    pub split_view: SplitView,
    /// What dragging a gizmo handle does.
    pub gizmo_mode: GizmoMode,
    /// Which windows are open (only the views of the scene are saved). While the inspector
    /// is, clicks in the view inspect pixels instead of selecting objects.
    pub windows: OpenWindows,
    /// The shadow-map window's choices: which of a point light's six faces it shows, and
    /// whether near is light (inverted) instead of dark.
    pub shadow_map_face: usize,
    pub shadow_map_inverted: bool,
    /// The side panel's tab.
    pub side_tab: SideTab,
    /// Whether the first-run hint over the view is shown: until the user dismisses it.
    pub show_first_steps: bool,
    /// Scenes made current since start (opened, reloaded, new, an example): the side panel
    /// starts at its top for each. Not a choice, so not persisted.
    #[serde(skip)]
    pub scenes_opened: SceneOpenings,
}

/// A count of scenes made current, for views that start afresh with each. It is a marker, not
/// part of what the state is: any two are equal, so two states that hold the same are equal
/// however they came to hold it.
#[derive(Clone, Copy, Debug, Default)]
pub struct SceneOpenings(pub u64);

impl PartialEq for SceneOpenings {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Whether the selected object or the selected light is being edited in the viewport.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Focus {
    #[default]
    Object,
    Light,
}

impl Default for AppState {
    fn default() -> Self {
        let scene = Scene::default();
        Self {
            home_camera: scene.camera.clone(),
            scene,
            camera_mode: CameraMode::Fly,
            fly_speed: 2.5,
            msaa: false,
            show_plot: true,
            orbit_light: false,
            orbit_speed: 45.0,
            selected_object: 0,
            selected_light: 0,
            focus: Focus::Object,
            current_file: None,
            current_file_version: None,
            recent_files: Vec::new(),
            split_view: SplitView::default(),
            gizmo_mode: GizmoMode::Translate,
            windows: OpenWindows::default(),
            shadow_map_face: 0,
            shadow_map_inverted: false,
            side_tab: SideTab::Scene,
            show_first_steps: true,
            scenes_opened: SceneOpenings(0),
        }
    }
}

impl AppState {
    /// The state as eframe stored it, by this version or an older one: the open flags that
    /// older versions kept as three fields of their own open those windows.
    pub fn from_ron(text: &str) -> Result<Self, ron::error::SpannedError> {
        #[derive(Default, Deserialize)]
        #[serde(default)]
        struct OlderFlags {
            inspect_mode: bool,
            show_source: bool,
            show_shadow_map: bool,
        }
        let mut state: Self = ron::from_str(text)?;
        let older: OlderFlags = ron::from_str(text)?;
        for (was_open, id) in [
            (older.inspect_mode, WindowId::Inspector),
            (older.show_source, WindowId::ShaderSource),
            (older.show_shadow_map, WindowId::ShadowMap),
        ] {
            if was_open {
                state.windows.open(id);
            }
        }
        Ok(state)
    }

    pub fn with_scene(scene: Scene) -> Self {
        let mut state = Self::default();
        state.set_scene(scene);
        state
    }

    /// Makes `scene` the one being edited, with its camera as the home camera; the user's
    /// choices stay.
    pub fn set_scene(&mut self, scene: Scene) {
        self.home_camera = scene.camera.clone();
        self.scene = scene;
        self.clamp_selection();
        self.scenes_opened.0 += 1;
    }

    /// Back to the default scene, not a file's; the user's choices (view, panes, recent files)
    /// stay, since "reset scene" is about the scene.
    pub fn reset_scene(&mut self) {
        self.set_scene(Scene::default());
        self.selected_object = 0;
        self.selected_light = 0;
        self.focus = Focus::Object;
        self.current_file = None;
        self.current_file_version = None;
        self.orbit_light = false;
    }

    /// The multisampling the user chose, for every render of the scene.
    pub fn msaa(&self) -> Msaa {
        if self.msaa { Msaa::X4 } else { Msaa::Off }
    }

    pub fn object_mut(&mut self) -> Option<&mut Object> {
        self.scene.objects.get_mut(self.selected_object)
    }

    pub fn light_mut(&mut self) -> Option<&mut Light> {
        self.scene.lights.get_mut(self.selected_light)
    }

    /// Keeps the selection inside the scene after a load or an undo.
    pub fn clamp_selection(&mut self) {
        self.selected_object = self
            .selected_object
            .min(self.scene.objects.len().saturating_sub(1));
        self.selected_light = self
            .selected_light
            .min(self.scene.lights.len().saturating_sub(1));
    }
}

/// The part of the scene that undo covers: parameter edits, not camera motion.
#[derive(Clone, Debug, PartialEq)]
pub struct Edits {
    pub objects: Vec<Object>,
    pub lights: Vec<Light>,
    pub settings: RenderSettings,
}

impl Edits {
    pub fn of(scene: &Scene) -> Self {
        Self {
            objects: scene.objects.clone(),
            lights: scene.lights.clone(),
            settings: scene.settings.clone(),
        }
    }

    /// Whether `scene` holds these edits (compared in place, without a copy).
    pub fn matches(&self, scene: &Scene) -> bool {
        self.objects == scene.objects
            && self.lights == scene.lights
            && self.settings == scene.settings
    }

    pub fn apply(&self, scene: &mut Scene) {
        scene.objects.clone_from(&self.objects);
        scene.lights.clone_from(&self.lights);
        scene.settings.clone_from(&self.settings);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::split_view::ViewMode;
    use crate::shading::ShadingModel;

    /// The persisted state as the version before this one wrote it: the scene inside, the
    /// split view under its old name, no gizmo or pane choices.
    #[derive(Serialize)]
    struct OlderAppState {
        scene: Scene,
        home_camera: Camera,
        camera_mode: CameraMode,
        fly_speed: f32,
        msaa: bool,
        show_plot: bool,
        orbit_light: bool,
        orbit_speed: f32,
        selected_object: usize,
        selected_light: usize,
        focus: Focus,
        current_file: Option<PathBuf>,
        recent_files: Vec<PathBuf>,
        comparison: SplitView,
    }

    #[test]
    fn state_saved_by_the_older_version_loads() {
        let mut scene = Scene::default();
        scene.objects[0].material.shininess = 99.0;
        let older = OlderAppState {
            home_camera: scene.camera.clone(),
            scene,
            camera_mode: CameraMode::Orbit,
            fly_speed: 7.0,
            msaa: true,
            show_plot: false,
            orbit_light: false,
            orbit_speed: 10.0,
            selected_object: 0,
            selected_light: 0,
            focus: Focus::Light,
            current_file: Some("/s/a.ron".into()),
            recent_files: vec!["/s/a.ron".into()],
            comparison: SplitView {
                mode: ViewMode::Split,
                second_model: ShadingModel::Flat,
                divider: 0.3,
                gain: 2.0,
                ..SplitView::default()
            },
        };
        // What eframe's storage does with it: RON out, RON in.
        let text = ron::ser::to_string(&older).expect("serialise");
        let loaded: AppState = ron::from_str(&text).expect("the older state loads");
        assert_eq!(loaded.camera_mode, CameraMode::Orbit);
        assert_eq!(loaded.fly_speed, 7.0);
        assert!(loaded.msaa && !loaded.show_plot);
        assert_eq!(loaded.focus, Focus::Light);
        assert_eq!(loaded.recent_files, older.recent_files);
        assert_eq!(loaded.split_view, older.comparison, "renamed field");
        // The scene in it is ignored: the autosave holds the scene.
        assert_eq!(loaded.scene, Scene::default());
        // Fields it did not have start at their defaults.
        assert_eq!(loaded.gizmo_mode, GizmoMode::Translate);
        assert!(!loaded.windows.is_open(WindowId::Inspector));
        assert!(!loaded.windows.is_open(WindowId::ShaderSource));
    }

    #[test]
    fn the_open_flags_an_older_version_saved_open_their_windows() {
        // The version before `windows` saved each pane's flag as a field of its own.
        let text =
            "(fly_speed: 3.0, inspect_mode: true, show_source: false, show_shadow_map: true)";
        let loaded = AppState::from_ron(text).expect("the older state loads");
        assert_eq!(loaded.fly_speed, 3.0);
        assert!(loaded.windows.is_open(WindowId::Inspector));
        assert!(!loaded.windows.is_open(WindowId::ShaderSource));
        assert!(loaded.windows.is_open(WindowId::ShadowMap));
        // This version's own state reads the same through either way in.
        let mut state = AppState::default();
        state.windows.open(WindowId::ShaderSource);
        let text = ron::ser::to_string(&state).expect("serialise");
        assert_eq!(AppState::from_ron(&text).expect("load"), state);
    }

    #[test]
    fn the_persisted_state_holds_no_scene_and_round_trips() {
        let mut state = AppState::default();
        state.scene.objects[0].material.shininess = 99.0;
        state.windows.open(WindowId::Inspector);
        state.windows.open(WindowId::Help);
        state.gizmo_mode = GizmoMode::Scale;
        state.side_tab = SideTab::Lighting;
        let text = ron::ser::to_string(&state).expect("serialise");
        assert!(text.contains("Lighting"), "the side panel's tab: {text}");
        assert!(!text.contains("objects"), "the scene was persisted: {text}");
        let loaded: AppState = ron::from_str(&text).expect("load");
        // Help is a dialog: the only part that does not come back.
        state.windows.close(WindowId::Help);
        assert_eq!(
            loaded,
            AppState {
                scene: Scene::default(),
                ..state
            }
        );
    }

    #[test]
    fn opening_a_scene_is_counted_and_leaves_the_state_equal() {
        let mut state = AppState::default();
        state.set_scene(Scene::default());
        state.reset_scene();
        assert_eq!(state.scenes_opened.0, 2);
        assert_eq!(
            state,
            AppState::default(),
            "the count is no part of the state"
        );
    }

    #[test]
    fn reset_scene_keeps_the_users_choices() {
        let mut state = AppState {
            show_plot: false,
            msaa: true,
            camera_mode: CameraMode::Orbit,
            recent_files: vec!["/s/a.ron".into()],
            current_file: Some("/s/a.ron".into()),
            selected_object: 3,
            ..AppState::default()
        };
        state.scene.objects[0].material.shininess = 99.0;
        state.reset_scene();
        assert_eq!(state.scene, Scene::default());
        assert_eq!(state.selected_object, 0);
        assert_eq!(state.current_file, None);
        assert!(state.msaa && !state.show_plot);
        assert_eq!(state.camera_mode, CameraMode::Orbit);
        assert_eq!(state.recent_files.len(), 1);
    }
}
