//! Which windows are open: every window's open flag, in one set keyed by [`WindowId`].
//!
//! The set follows the rule in `state.rs`. A window that is a way of looking at the scene (the
//! pixel inspector, the shader source pane, the shadow-map window) is a choice the user made:
//! it is saved open and opens again at the next start. A dialog (help, Measure, Save image,
//! the file dialog, "Scene changed on disk") is the middle of an action: it is never saved.
//! [`WindowId::persists`] says which is which, and only those are written.

use std::collections::BTreeSet;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A floating window or pane, in the order the app shows them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum WindowId {
    /// The shader source pane, right of the view.
    ShaderSource,
    /// The pixel inspector; while it is open, a click in the view inspects a pixel.
    Inspector,
    Help,
    ShadowMap,
    Measure,
    /// "Scene changed on disk": Save found the current file changed by another program.
    ChangedOnDisk,
    SaveImage,
    /// shadelab's own file dialog, where the desktop's cannot open.
    FileDialog,
}

impl WindowId {
    pub const ALL: [WindowId; 8] = [
        WindowId::ShaderSource,
        WindowId::Inspector,
        WindowId::Help,
        WindowId::ShadowMap,
        WindowId::Measure,
        WindowId::ChangedOnDisk,
        WindowId::SaveImage,
        WindowId::FileDialog,
    ];

    /// Its title (the file dialog's names what the file is for instead).
    pub fn name(self) -> &'static str {
        match self {
            WindowId::ShaderSource => "Shader source",
            WindowId::Inspector => "Pixel inspector",
            WindowId::Help => "Help: keys and mouse",
            WindowId::ShadowMap => "Shadow map",
            WindowId::Measure => "Measure",
            WindowId::ChangedOnDisk => "Scene changed on disk",
            WindowId::SaveImage => "Save image",
            WindowId::FileDialog => "File dialog",
        }
    }

    /// Whether it is saved open (a way of looking at the scene), or a dialog that never is.
    pub fn persists(self) -> bool {
        match self {
            WindowId::ShaderSource | WindowId::Inspector | WindowId::ShadowMap => true,
            WindowId::Help
            | WindowId::Measure
            | WindowId::ChangedOnDisk
            | WindowId::SaveImage
            | WindowId::FileDialog => false,
        }
    }

    /// Its name in the saved state: stable, whatever the title says.
    fn key(self) -> &'static str {
        match self {
            WindowId::ShaderSource => "shader_source",
            WindowId::Inspector => "inspector",
            WindowId::Help => "help",
            WindowId::ShadowMap => "shadow_map",
            WindowId::Measure => "measure",
            WindowId::ChangedOnDisk => "changed_on_disk",
            WindowId::SaveImage => "save_image",
            WindowId::FileDialog => "file_dialog",
        }
    }

    fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|id| id.key() == key)
    }
}

/// The open windows. Saved as the keys of those that persist; a key this version does not
/// know (a window since removed) is skipped, so it never makes the saved choices unreadable.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct OpenWindows(BTreeSet<WindowId>);

impl OpenWindows {
    pub fn is_open(&self, id: WindowId) -> bool {
        self.0.contains(&id)
    }

    pub fn set(&mut self, id: WindowId, open: bool) {
        if open {
            self.0.insert(id);
        } else {
            self.0.remove(&id);
        }
    }

    pub fn open(&mut self, id: WindowId) {
        self.set(id, true);
    }

    pub fn close(&mut self, id: WindowId) {
        self.set(id, false);
    }

    pub fn toggle(&mut self, id: WindowId) {
        self.set(id, !self.is_open(id));
    }
}

impl Serialize for OpenWindows {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.0.iter().filter(|id| id.persists()).map(|id| id.key()))
    }
}

impl<'de> Deserialize<'de> for OpenWindows {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let keys = Vec::<String>::deserialize(deserializer)?;
        Ok(Self(
            keys.iter()
                .filter_map(|key| WindowId::from_key(key))
                .filter(|id| id.persists())
                .collect(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_ways_of_looking_at_the_scene_are_saved_open() {
        let mut open = OpenWindows::default();
        for id in WindowId::ALL {
            open.open(id);
        }
        let text = ron::ser::to_string(&open).expect("serialise");
        assert_eq!(text, r#"["shader_source","inspector","shadow_map"]"#);
        let loaded: OpenWindows = ron::from_str(&text).expect("load");
        let reopened: Vec<WindowId> = WindowId::ALL
            .into_iter()
            .filter(|id| loaded.is_open(*id))
            .collect();
        assert_eq!(
            reopened,
            [
                WindowId::ShaderSource,
                WindowId::Inspector,
                WindowId::ShadowMap
            ]
        );
    }

    #[test]
    fn an_unknown_or_dialog_key_is_skipped_not_an_error() {
        let loaded: OpenWindows =
            ron::from_str(r#"["inspector","a_window_since_removed","help"]"#).expect("load");
        assert!(loaded.is_open(WindowId::Inspector));
        assert!(!loaded.is_open(WindowId::Help), "a dialog never reopens");
        assert_eq!(loaded.0.len(), 1);
    }

    #[test]
    fn keys_and_titles_are_unique() {
        for (i, a) in WindowId::ALL.iter().enumerate() {
            for b in &WindowId::ALL[i + 1..] {
                assert_ne!(a.key(), b.key());
                assert_ne!(a.name(), b.name());
            }
            assert_eq!(WindowId::from_key(a.key()), Some(*a));
        }
    }
}
