//! Why a scene cannot be solved: one sentence each, naming what to change. Objects are named
//! and numbered from 1, as a person counts them down the outliner (`index` is 0-based).

use super::MAX_PATCHES;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RadiosityError {
    #[error(
        "the scene has no patches to solve: add an object (radiosity divides objects' meshes into patches)"
    )]
    NoPatches,
    #[error(
        "nothing in the scene emits light: give an object's material an emission above 0 (the Cornell box's lamp has emission (17, 12, 4))"
    )]
    NoEmitter,
    #[error(
        "the scene would have {count} patches, more than the {MAX_PATCHES} radiosity handles: lower objects' patch_subdivision or their meshes' detail"
    )]
    TooManyPatches { count: usize },
    #[error(
        "object {} (\"{name}\") reflects {reflectance} of the light in one colour: the solution converges only when every reflectance (its material's diffuse colour) is below 1",
        .index + 1
    )]
    ReflectanceTooHigh {
        index: usize,
        name: String,
        reflectance: f32,
    },
    #[error(
        "object {} (\"{name}\") is too large for radiosity: its patches' area or emitted power is not a finite number; scale it below 1e6",
        .index + 1
    )]
    NotFinite { index: usize, name: String },
    #[error("object {} (\"{name}\"): {message}", .index + 1)]
    Mesh {
        index: usize,
        name: String,
        message: String,
    },
    #[error("computing form factors failed: {0}")]
    FormFactors(String),
}
