//! Windows and side-panel sections as units. Each is a type with its own state that implements
//! one small trait, [`AppWindow`] or [`Section`], and is one entry of one list (the windows in
//! `explorer/windows.rs`, the sections in `panels/mod.rs`); the app walks the lists.
//!
//! A unit never sees the app. It is handed an [`AppContext`]: the state it edits, the message
//! log, the GPU bridge and a few facts about the view. What only the app can do (ask for a
//! file, save, reload, command the radiosity solution) it asks for by returning an
//! [`AppRequest`], which the app carries out at once. A window's open flag is not its own: it
//! lives with every other in [`OpenWindows`](super::open_windows::OpenWindows), where the
//! persistence rule decides which are saved.

use std::path::PathBuf;

use super::file_dialog::FilePurpose;
use super::live_shaders::LiveShaders;
use super::messages::Messages;
use super::open_windows::WindowId;
use super::radiosity::{RadiosityJob, UserCommand};
use super::state::AppState;
use super::traced_reference::{TraceNote, TraceStatus};
use super::viewport::WindowGpu;
use crate::scene::MaterialLibrary;

/// A floating window or a pane beside the view.
pub trait AppWindow {
    /// Which window it is: the key of its open flag, and its name ([`WindowId::name`]).
    fn id(&self) -> WindowId;

    /// Where it goes; a pane takes its room before the side panel and the view do.
    fn place(&self) -> Place {
        Place::Floating
    }

    /// Draws it; called only while it is open. Clearing `open` closes it (its close button,
    /// or an answer that ends a dialog). `ui` is the window's whole area: a floating window
    /// uses its context, a pane takes its side.
    fn show(
        &mut self,
        ui: &mut egui::Ui,
        open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest>;
}

/// Where a window goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    /// A panel beside the view, laid out before it.
    Pane,
    /// A window over everything, shown after the view.
    Floating,
}

/// A collapsible section of the side panel.
pub trait Section {
    /// Its header's id: the same whatever the title says, so it stays open or shut. For a
    /// section whose title never changes this is the title.
    fn key(&self) -> &'static str;

    /// The header's text.
    fn title(&self, _state: &AppState) -> String {
        self.key().to_owned()
    }

    /// Whether it is open before the user first opens or shuts it.
    fn open_at_first(&self) -> bool;

    /// Whether it is in the panel now.
    fn presence(&self, _state: &AppState) -> Presence {
        Presence::Shown
    }

    /// Its body, while open.
    fn ui(&mut self, ui: &mut egui::Ui, cx: &mut AppContext<'_>) -> Option<AppRequest>;
}

/// Whether a section is in the side panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Presence {
    Shown,
    /// Left out.
    Hidden,
    /// Left out, with this line in its place.
    Note(&'static str),
}

/// What a window or section sees while it is drawn.
pub struct AppContext<'a> {
    pub state: &'a mut AppState,
    pub messages: &'a mut Messages,
    /// `None` without a wgpu renderer.
    pub gpu: Option<&'a WindowGpu>,
    /// Live shader editing and the source pane's texts.
    pub shaders: &'a mut LiveShaders,
    pub library: &'a MaterialLibrary,
    /// The radiosity solution's job, to read (commands are requests).
    pub radiosity: &'a RadiosityJob,
    pub view: ViewFacts,
}

/// What the windows and sections know of the 3D view, as of the last time it was laid out.
#[derive(Clone, Copy, Debug)]
pub struct ViewFacts {
    /// Where the view is, in points (not positive before it was first laid out).
    pub rect: egui::Rect,
    /// Its size in pixels.
    pub pixels: [u32; 2],
    /// Where windows may go: below the top bar, so none covers the menus.
    pub area: egui::Rect,
    /// The largest texture side the device allows; 0 without a GPU.
    pub max_texture_side: u32,
    /// The difference view's latest mean and max, 0..255.
    pub difference: Option<(f32, u8)>,
    /// Where the split view's traced side stands.
    pub traced: TraceStatus,
    /// What its finished image says of the environment, while it is of the view.
    pub traced_note: Option<TraceNote>,
    /// The selected object's extent across the view, as fractions of its width (from its
    /// bounding box), while the split view shows a divider: whether the divider crosses it.
    pub selection_span: Option<(f32, f32)>,
}

/// What a window or section asks the app to do.
#[derive(Clone, Debug, PartialEq)]
pub enum AppRequest {
    /// Ask the user for a file (the desktop's dialog, else the in-app one), then use it.
    AskFile(FilePurpose),
    /// The user chose `path` for this purpose.
    TakeFile(FilePurpose, PathBuf),
    /// Save the scene to this file now, whatever is there.
    SaveTo(PathBuf),
    /// Save the scene, asking where.
    SaveAs,
    /// Replace the scene with this file's version on disk.
    Reload(PathBuf),
    /// Start, pause, step or reset the radiosity solution.
    Radiosity(UserCommand),
}
