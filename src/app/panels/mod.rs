//! The side panel's sections and the panes and windows beside the view. Each edits the app
//! state (and says what went wrong through the message log) and nothing else; none touches
//! the GPU except through `app::viewport`.

pub mod ambient_occlusion;
pub mod inspector;
pub mod light;
pub mod light_breakdown;
pub mod material;
pub mod measure;
pub mod object;
pub mod outliner;
pub mod radiosity;
pub mod shading;
pub mod shadow_map;
pub mod shadows;
pub mod source;
pub mod split_view;
