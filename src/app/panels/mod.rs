//! The side panel's sections and the panes and windows beside the view, each a unit (one type,
//! one [`Section`] or [`AppWindow`](crate::app::window::AppWindow) impl, in its own file).
//! Each edits what its [`AppContext`](crate::app::window::AppContext) hands it (and says what
//! went wrong through the message log) and asks the app for anything else; none touches the
//! GPU except through `app::viewport`.

pub mod ambient_occlusion;
pub mod changed_on_disk;
pub mod file_dialog;
pub mod inspector;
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

use crate::app::window::Section;

/// The side panel's sections, top to bottom: the one list the panel walks. New sections go
/// last, so that the ones above keep their places.
pub fn side_panel() -> Vec<Box<dyn Section>> {
    vec![
        Box::new(outliner::OutlinerSection),
        Box::new(shading::ShadingSection),
        Box::new(radiosity::RadiositySection),
        Box::new(split_view::SplitViewSection),
        Box::new(material::MaterialSection),
        Box::new(light::LightSection),
        Box::new(object::ObjectSection),
        Box::new(shadows::ShadowsSection),
        Box::new(ambient_occlusion::AmbientOcclusionSection),
    ]
}
