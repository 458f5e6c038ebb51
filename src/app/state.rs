//! Everything the app remembers between runs: the scene and the UI's choices. Plain serde
//! data with `#[serde(default)]`, so state saved by an older version still loads. No GPU state.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::camera_control::CameraMode;
use super::panels::compare::Comparison;
use crate::scene::{Camera, Light, Object, RenderSettings, Scene};

pub const STORAGE_KEY: &str = "shadelab";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct AppState {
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
    /// Most recent first, at most `documents::MAX_RECENT`.
    pub recent_files: Vec<PathBuf>,
    /// Split or difference view settings.
    pub comparison: Comparison,
    /// A problem a panel ran into (a file that would not load), for the app to show once.
    #[serde(skip)]
    pub problem: Option<String>,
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
            recent_files: Vec::new(),
            problem: None,
            comparison: Comparison::default(),
        }
    }
}

impl AppState {
    pub fn with_scene(scene: Scene) -> Self {
        Self {
            home_camera: scene.camera.clone(),
            scene,
            ..Self::default()
        }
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

    pub fn apply(&self, scene: &mut Scene) {
        scene.objects.clone_from(&self.objects);
        scene.lights.clone_from(&self.lights);
        scene.settings.clone_from(&self.settings);
    }
}
