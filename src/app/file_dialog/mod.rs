//! Asking the user for a file: the desktop's own dialog where one can open, else shadelab's
//! in-app one (a path field with completion, the folder's listing and the recent files), so
//! Open, Save As and Save image never silently do nothing. `native` tries the desktop's
//! dialog and tells a cancel from a failure; `in_app` is the fallback window; `listing`
//! reads folders and completes paths for it.

pub mod in_app;
pub mod listing;
pub mod native;

use std::path::{Path, PathBuf};

/// What the file is for, which decides the title, the extension and what happens with it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FilePurpose {
    OpenScene,
    /// A Wavefront OBJ mesh, added to the scene as a new object.
    OpenObj,
    /// An equirectangular `.hdr` or `.exr` image, the scene's environment once it loads.
    OpenEnvironment,
    SaveScene,
    /// The "Save image" window's size, rendered once the file is chosen.
    SaveImage {
        size: [u32; 2],
    },
    /// The Measure window's result, as JSON (`true`) or CSV.
    SaveMeasurements {
        json: bool,
    },
}

impl FilePurpose {
    pub fn title(self) -> &'static str {
        match self {
            FilePurpose::OpenScene => "Open scene",
            FilePurpose::OpenObj => "Add an OBJ mesh",
            FilePurpose::OpenEnvironment => "Open an environment",
            FilePurpose::SaveScene => "Save scene as",
            FilePurpose::SaveImage { .. } => "Save image",
            FilePurpose::SaveMeasurements { .. } => "Save measurements",
        }
    }

    /// The button that takes the file.
    pub fn verb(self) -> &'static str {
        match self {
            FilePurpose::OpenScene => "Open",
            FilePurpose::OpenObj => "Add",
            FilePurpose::OpenEnvironment => "Use",
            _ => "Save",
        }
    }

    /// The one extension a saved file gets, and the first of [`Self::extensions`].
    pub fn extension(self) -> &'static str {
        self.extensions()[0]
    }

    /// The extensions the dialogs list and filter by.
    pub fn extensions(self) -> &'static [&'static str] {
        match self {
            FilePurpose::OpenScene | FilePurpose::SaveScene => &["ron"],
            FilePurpose::OpenObj => &["obj"],
            FilePurpose::OpenEnvironment => &["hdr", "exr"],
            FilePurpose::SaveImage { .. } => &["png"],
            FilePurpose::SaveMeasurements { json: true } => &["json"],
            FilePurpose::SaveMeasurements { json: false } => &["csv"],
        }
    }

    pub fn suggested_name(self) -> &'static str {
        match self {
            FilePurpose::OpenScene | FilePurpose::OpenObj | FilePurpose::OpenEnvironment => "",
            FilePurpose::SaveScene => "scene.ron",
            FilePurpose::SaveImage { .. } => "shadelab.png",
            FilePurpose::SaveMeasurements { json: true } => "shadelab-models.json",
            FilePurpose::SaveMeasurements { json: false } => "shadelab-models.csv",
        }
    }

    pub fn saves(self) -> bool {
        !matches!(
            self,
            FilePurpose::OpenScene | FilePurpose::OpenObj | FilePurpose::OpenEnvironment
        )
    }

    /// Whether the recent files (scenes) are of use.
    pub fn takes_scenes(self) -> bool {
        matches!(self, FilePurpose::OpenScene | FilePurpose::SaveScene)
    }
}

/// Which dialog the app uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DialogKind {
    /// The desktop's, falling back to the in-app one where it cannot open.
    #[default]
    Native,
    /// Always the in-app one (tests, and `SHADELAB_FILE_DIALOG=in-app`).
    InApp,
}

impl DialogKind {
    /// `SHADELAB_FILE_DIALOG=in-app` picks the in-app dialog; anything else the desktop's.
    pub fn from_env() -> Self {
        match std::env::var("SHADELAB_FILE_DIALOG") {
            Ok(v) if v == "in-app" => DialogKind::InApp,
            _ => DialogKind::Native,
        }
    }
}

/// A saved file's path with the purpose's extension when the user typed none.
pub fn with_extension(path: PathBuf, purpose: FilePurpose) -> PathBuf {
    if purpose.saves() && path.extension().is_none() {
        path.with_extension(purpose.extension())
    } else {
        path
    }
}

/// Where a dialog starts: the current file's folder, else the working directory.
pub fn start_folder(current: Option<&Path>) -> PathBuf {
    current
        .and_then(Path::parent)
        .filter(|p| p.is_dir())
        .map(Path::to_path_buf)
        .or_else(|| std::env::current_dir().ok())
        .unwrap_or_else(|| PathBuf::from("."))
}
