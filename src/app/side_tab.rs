//! The side panel's tabs: its sections in a few groups, so that each is one click away
//! instead of many wheel turns down one long column. Which tab is showing is the user's
//! choice and persists with the rest of [`AppState`](super::state::AppState); which section
//! goes in which tab is `panels::side_panel`.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SideTab {
    /// What is in the scene and how it is shaded.
    #[default]
    Scene,
    /// The selected object's material and shape.
    Selection,
    /// The selected light, shadows, ambient occlusion, exposure with tone mapping, and the
    /// environment.
    Lighting,
    /// Two views side by side, and the radiosity solution to compare with.
    Compare,
}

impl SideTab {
    pub const ALL: [SideTab; 4] = [
        SideTab::Scene,
        SideTab::Selection,
        SideTab::Lighting,
        SideTab::Compare,
    ];

    /// The tab's text. None is a section's title, so that a label names one thing.
    pub fn label(self) -> &'static str {
        match self {
            SideTab::Scene => "Scene & model",
            SideTab::Selection => "Selection",
            SideTab::Lighting => "Lighting",
            SideTab::Compare => "Compare",
        }
    }

    /// What the tab holds, for its tooltip.
    pub fn hint(self) -> &'static str {
        match self {
            SideTab::Scene => "The scene's objects and lights, and the shading model.",
            SideTab::Selection => "The selected object's material and shape.",
            SideTab::Lighting => {
                "The selected light, shadows, ambient occlusion, exposure and tone mapping, and \
                 the environment."
            }
            SideTab::Compare => "Split or difference view, and the radiosity solution.",
        }
    }
}
