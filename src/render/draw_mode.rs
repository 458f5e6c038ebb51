//! What a scene pass draws: a shading model, or the unlit baseline the benchmarks compare with.

use crate::shading::ShadingModel;

/// What the scene pass draws the prepared objects with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DrawMode {
    /// Lit by a shading model (light markers stay unlit).
    Lit(ShadingModel),
    /// The same geometry with depth and a constant colour per object (its ambient colour):
    /// the rasterisation floor the benchmarks compare each model's time with.
    UnlitBaseline,
}

impl DrawMode {
    /// Kebab-case name, as the bench writes it: a model's name or `unlit-baseline`.
    pub fn name(self) -> &'static str {
        match self {
            DrawMode::Lit(model) => model.name(),
            DrawMode::UnlitBaseline => "unlit-baseline",
        }
    }

    /// Name for people.
    pub fn label(self) -> &'static str {
        match self {
            DrawMode::Lit(model) => model.label(),
            DrawMode::UnlitBaseline => "Unlit baseline",
        }
    }
}

impl From<ShadingModel> for DrawMode {
    fn from(model: ShadingModel) -> Self {
        DrawMode::Lit(model)
    }
}
