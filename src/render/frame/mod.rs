//! One frame: the scene's objects as the GPU draws them ([`geometry`]) and the features that
//! add passes to it ([`feature`]), walked stage by stage by the renderer.

pub(crate) mod feature;
pub(crate) mod geometry;

pub use feature::FramePlan;
pub(crate) use feature::{Feature, FeaturePass, Prepare, View, runs_in};
pub(crate) use geometry::{Objects, SceneGeometry, draw_mesh, draw_per_face};
