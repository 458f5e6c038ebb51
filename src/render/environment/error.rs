//! Why an environment's maps cannot be made. Nothing is made when one is refused.

use crate::render::memory_budget::OverBudget;

#[derive(Clone, Debug, thiserror::Error)]
pub enum EnvironmentMapError {
    #[error(
        "the environment is {width}×{height}, wider than this GPU's textures allow \
         ({max} texels, max_texture_dimension_2d): scale it down first (e.g. \
         `oiiotool in.exr --resize {max}x{half} -o out.exr`)"
    )]
    TooWide {
        width: u32,
        height: u32,
        max: u32,
        half: u32,
    },
    /// The maps would take more GPU memory than the budget allows.
    #[error("the environment's maps: {0}")]
    OverBudget(#[from] OverBudget),
    /// The device refused to create or record them (its validation error).
    #[error("the environment's maps: {0}")]
    Create(String),
    #[error("reading the environment's maps back: {0}")]
    Readback(String),
}
