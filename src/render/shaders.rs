//! WGSL sources, embedded in the binary. A model's module is `common.wgsl` followed by the
//! model's own file (see the comment at the top of common.wgsl).

use crate::shading::ShadingModel;

pub const COMMON: &str = include_str!("../../shaders/common.wgsl");
pub const UNLIT: &str = include_str!("../../shaders/unlit.wgsl");
pub const WIREFRAME: &str = include_str!("../../shaders/wireframe.wgsl");
/// Standalone: copies an offscreen image into the window.
pub const COMPOSITE: &str = include_str!("../../shaders/composite.wgsl");

/// The model's own WGSL file: its file name and text.
pub fn model_file(model: ShadingModel) -> (&'static str, &'static str) {
    match model {
        ShadingModel::Phong => ("phong.wgsl", include_str!("../../shaders/phong.wgsl")),
        ShadingModel::BlinnPhong => (
            "blinn_phong.wgsl",
            include_str!("../../shaders/blinn_phong.wgsl"),
        ),
        ShadingModel::Gouraud => ("gouraud.wgsl", include_str!("../../shaders/gouraud.wgsl")),
        ShadingModel::Flat => ("flat.wgsl", include_str!("../../shaders/flat.wgsl")),
        ShadingModel::Lambert => ("lambert.wgsl", include_str!("../../shaders/lambert.wgsl")),
        ShadingModel::GouraudBlinn => (
            "gouraud_blinn.wgsl",
            include_str!("../../shaders/gouraud_blinn.wgsl"),
        ),
        ShadingModel::CookTorrance => (
            "cook_torrance.wgsl",
            include_str!("../../shaders/cook_torrance.wgsl"),
        ),
        ShadingModel::Toon => ("toon.wgsl", include_str!("../../shaders/toon.wgsl")),
    }
}

/// The complete module for one file: the common part, then the file.
pub fn compose(file_text: &str) -> String {
    compose_with(COMMON, file_text)
}

/// A module from a common part and a file read elsewhere (a shader directory).
pub fn compose_with(common: &str, file_text: &str) -> String {
    format!("{common}\n{file_text}")
}

/// Every module the renderer compiles, as (file name, complete source): for validation.
pub fn all_modules() -> Vec<(&'static str, String)> {
    let mut modules: Vec<_> = ShadingModel::ALL
        .into_iter()
        .map(|m| {
            let (name, text) = model_file(m);
            (name, compose(text))
        })
        .collect();
    modules.push(("unlit.wgsl", compose(UNLIT)));
    modules.push(("wireframe.wgsl", compose(WIREFRAME)));
    modules.push(("composite.wgsl", COMPOSITE.to_owned()));
    modules
}
