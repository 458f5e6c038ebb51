//! What a scene pipeline draws.

use crate::shading::ShadingModel;

/// What a pipeline of the scene pass draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PassKind {
    Lit(ShadingModel),
    /// Constant colour: light markers (and the unlit baseline of the benchmarks).
    Unlit,
}

impl PassKind {
    /// How reports name a pass: the model's name, or `unlit`.
    pub fn name(self) -> &'static str {
        match self {
            PassKind::Lit(model) => model.name(),
            PassKind::Unlit => "unlit",
        }
    }

    /// Every pass the generic pipelines are built for: each model, then the unlit pass.
    pub fn all() -> Vec<PassKind> {
        let mut kinds: Vec<PassKind> = ShadingModel::ALL.into_iter().map(PassKind::Lit).collect();
        kinds.push(PassKind::Unlit);
        kinds
    }
}
