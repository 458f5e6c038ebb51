//! The side panel's sections and the panes and windows beside the view, each a unit (one type,
//! one [`Section`] or [`AppWindow`](crate::app::window::AppWindow) impl, in its own file).
//! Each edits what its [`AppContext`](crate::app::window::AppContext) hands it (and says what
//! went wrong through the message log) and asks the app for anything else; none touches the
//! GPU except through `app::viewport`.

pub mod ambient_occlusion;
pub mod changed_on_disk;
pub mod environment;
pub mod file_dialog;
pub mod inspector;
pub mod inspector_environment;
pub mod light;
pub mod light_breakdown;
pub mod material;
pub mod measure;
pub mod object;
pub mod outliner;
pub mod radiosity;
pub mod save_image;
pub mod shading;
pub mod shadow_map;
pub mod shadows;
pub mod source;
pub mod split_view;
pub mod tone;

use crate::app::side_tab::SideTab;
use crate::app::window::Section;

/// A side-panel section and the tab it is in.
pub type TabbedSection = (SideTab, Box<dyn Section>);

/// The side panel's sections, each with its tab, top to bottom within the tab: the one list
/// the panel walks. A tab holds few enough that every header shows without scrolling; a new
/// section goes last in its tab, so that the ones above keep their places.
pub fn side_panel() -> Vec<TabbedSection> {
    vec![
        (SideTab::Scene, Box::new(outliner::OutlinerSection)),
        (SideTab::Scene, Box::new(shading::ShadingSection)),
        (SideTab::Selection, Box::new(material::MaterialSection)),
        (SideTab::Selection, Box::new(object::ObjectSection)),
        // The selected light first: its section is open, the two below start shut.
        (SideTab::Lighting, Box::new(light::LightSection)),
        (SideTab::Lighting, Box::new(shadows::ShadowsSection)),
        (
            SideTab::Lighting,
            Box::new(ambient_occlusion::AmbientOcclusionSection),
        ),
        (SideTab::Lighting, Box::new(tone::ToneSection)),
        (SideTab::Lighting, Box::new(environment::EnvironmentSection)),
        (SideTab::Compare, Box::new(split_view::SplitViewSection)),
        (SideTab::Compare, Box::new(radiosity::RadiositySection)),
    ]
}
