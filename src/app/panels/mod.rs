//! The side panel's sections. Each edits the app state and nothing else.

pub mod compare;
pub mod inspector;
pub mod light;
pub mod material;
pub mod measure;
pub mod object;
pub mod outliner;
pub mod shading;
pub mod source;
