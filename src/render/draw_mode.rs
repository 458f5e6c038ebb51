//! What a scene pass draws: a shading model, the unlit baseline the benchmarks compare with, or
//! one of the radiosity views of the solution [`super::Renderer::set_radiosity`] was given.

use crate::scene::RadiosityView;
use crate::shading::ShadingModel;

/// What the scene pass draws the prepared objects with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DrawMode {
    /// Lit by a shading model (light markers stay unlit).
    Lit(ShadingModel),
    /// The same geometry with depth and a constant colour per object (its ambient colour):
    /// the rasterisation floor the benchmarks compare each model's time with.
    UnlitBaseline,
    /// The radiosity B per vertex (area-weighted mean of the patches around it),
    /// Gouraud-interpolated. Black objects until a solution is set.
    RadiositySolution,
    /// Each patch flat in its own B: the mesh the solver works on. Black until a solution is set.
    RadiosityPatches,
    /// The model's lit pass, then the solution's emission + indirect light per vertex added on
    /// top. Just the lit pass until a solution is set.
    LitPlusIndirect(ShadingModel),
}

impl DrawMode {
    /// What the viewport draws for a radiosity view of the scene's model.
    pub fn for_view(view: RadiosityView, model: ShadingModel) -> DrawMode {
        match view {
            RadiosityView::Direct => DrawMode::Lit(model),
            RadiosityView::Radiosity => DrawMode::RadiositySolution,
            RadiosityView::DirectPlusIndirect => DrawMode::LitPlusIndirect(model),
            RadiosityView::Patches => DrawMode::RadiosityPatches,
        }
    }

    /// Kebab-case name, as the bench writes it: a model's name, `unlit-baseline`,
    /// `radiosity`, `radiosity-patches` or `MODEL-plus-indirect`.
    pub fn name(self) -> &'static str {
        match self {
            DrawMode::Lit(model) => model.name(),
            DrawMode::UnlitBaseline => "unlit-baseline",
            DrawMode::RadiositySolution => "radiosity",
            DrawMode::RadiosityPatches => "radiosity-patches",
            DrawMode::LitPlusIndirect(model) => plus_indirect(model).0,
        }
    }

    /// Name for people.
    pub fn label(self) -> &'static str {
        match self {
            DrawMode::Lit(model) => model.label(),
            DrawMode::UnlitBaseline => "Unlit baseline",
            DrawMode::RadiositySolution => "Radiosity (per vertex)",
            DrawMode::RadiosityPatches => "Radiosity patches (flat)",
            DrawMode::LitPlusIndirect(model) => plus_indirect(model).1,
        }
    }

    /// The model whose lit pass this mode draws, if any.
    pub fn lit_model(self) -> Option<ShadingModel> {
        match self {
            DrawMode::Lit(model) | DrawMode::LitPlusIndirect(model) => Some(model),
            _ => None,
        }
    }
}

/// `(name, label)` of `model` + indirect: written once per model, so both can be `'static`.
fn plus_indirect(model: ShadingModel) -> (&'static str, &'static str) {
    static NAMES: std::sync::OnceLock<Vec<(ShadingModel, &'static str, &'static str)>> =
        std::sync::OnceLock::new();
    let names = NAMES.get_or_init(|| {
        ShadingModel::ALL
            .into_iter()
            .map(|m| {
                let name: &'static str = Box::leak(format!("{}-plus-indirect", m.name()).into());
                let label: &'static str = Box::leak(format!("{} + indirect", m.label()).into());
                (m, name, label)
            })
            .collect()
    });
    names
        .iter()
        .find(|(m, _, _)| *m == model)
        .map_or(("lit-plus-indirect", "Lit + indirect"), |(_, n, l)| {
            (*n, *l)
        })
}

impl From<ShadingModel> for DrawMode {
    fn from(model: ShadingModel) -> Self {
        DrawMode::Lit(model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_view_has_its_mode_and_every_mode_a_distinct_name() {
        let model = ShadingModel::Phong;
        let modes = RadiosityView::ALL.map(|v| DrawMode::for_view(v, model));
        assert_eq!(
            modes,
            [
                DrawMode::Lit(model),
                DrawMode::RadiositySolution,
                DrawMode::LitPlusIndirect(model),
                DrawMode::RadiosityPatches,
            ]
        );
        let mut names: Vec<&str> = ShadingModel::ALL
            .into_iter()
            .flat_map(|m| [DrawMode::Lit(m), DrawMode::LitPlusIndirect(m)])
            .chain([
                DrawMode::UnlitBaseline,
                DrawMode::RadiositySolution,
                DrawMode::RadiosityPatches,
            ])
            .map(DrawMode::name)
            .collect();
        let count = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), count, "{names:?}");
        assert_eq!(
            DrawMode::LitPlusIndirect(model).name(),
            "phong-plus-indirect"
        );
    }
}
