//! The shader catalogue: every module the program compiles, and the files under `shaders/` each
//! one is made of, in order. This is the one place that names a shader file; a feature asks for
//! its own [`Module`] and gets it composed ([`super::ShaderSet::compose`]), so no feature names
//! another's files, and live editing knows from here which modules a changed file touches.
//!
//! Every module starts with the generated prelude ([`super::prelude`]). A module whose parts
//! call `draw_output()` / `draw_term()` ends with a draw part ([`Module::draw_part`]): generated
//! per pipeline for the scene passes (see `render/draw_constants.rs`), the generic one elsewhere.

use crate::render::core::PassKind;
use crate::shading::ShadingModel;

// Shared by the passes that draw the scene's objects.
/// Bindings (frame and object uniforms), vertex input, transforms.
pub const COMMON: &str = "common.wgsl";
/// `encode_output`: the value written to the 8-bit target (calls `draw_output()`), by the
/// tone pass.
const OUTPUT: &str = "output.wgsl";
/// The light loop and the term views of the lit models.
const LIGHTING: &str = "lighting.wgsl";
/// The environment's maps in the lit models (group 0's bindings 1–5) and their lookups.
const ENV_LIGHT: &str = "environment_light.wgsl";
/// The environment specular's sampled method (group 0's binding 6).
const ENV_SAMPLED: &str = "environment_sampled.wgsl";
const UNLIT: &str = "unlit.wgsl";
const WIREFRAME: &str = "wireframe.wgsl";
// Shadow maps (render/shadow/): the lit passes' group 2 and the depth pass.
const SHADOW: &str = "shadow.wgsl";
const SHADOW_DEPTH: &str = "shadow_depth.wgsl";
const SHADOW_PREVIEW: &str = "shadow_preview.wgsl";
const SHADOW_BOUNDS: &str = "shadow_bounds.wgsl";
// SSAO (render/ambient_occlusion/): the lit passes' group 3 and the AO passes.
const AO_APPLY: &str = "ambient_occlusion.wgsl";
const AO_SHARED: &str = "ambient_occlusion/shared.wgsl";
const AO_PREPASS: &str = "ambient_occlusion/prepass.wgsl";
const AO_SSAO: &str = "ambient_occlusion/ssao.wgsl";
const AO_BLUR: &str = "ambient_occlusion/blur.wgsl";
// Radiosity (render/radiosity_view/, render/hemicube/).
const RADIOSITY: &str = "radiosity.wgsl";
const HEMICUBE: &str = "hemicube.wgsl";
// Tone mapping (render/tone/): the operators and the post pass.
const TONE_OPERATORS: &str = "tone/operators.wgsl";
const TONE_PASS: &str = "tone/pass.wgsl";
const TONE_FALSE_COLOUR: &str = "tone/false_colour.wgsl";
// The window's compositor (render/composite.rs).
const COMPOSITE: &str = "composite.wgsl";
// An environment's GPU preparation (render/environment/).
const ENV_SHARED: &str = "environment/shared.wgsl";
const ENV_IRRADIANCE: &str = "environment/irradiance.wgsl";
const ENV_SPECULAR: &str = "environment/specular.wgsl";
const ENV_LOBE: &str = "environment/lobe.wgsl";
const ENV_DFG: &str = "environment/dfg.wgsl";
// The environment as the background (render/environment_light/).
const SKY: &str = "sky.wgsl";

/// Every shader module, by what it is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Module {
    /// A scene pass: a lit model (the shared parts and its row's lobe, diffuse form and
    /// evaluation) or the unlit pass.
    Scene(PassKind),
    /// The wireframe overlay: triangle edges over the shaded picture.
    Wireframe,
    /// Shadow maps: the depth of the casters seen from a light.
    ShadowDepth,
    /// One shadow-map layer as a grey image, for the window's Shadow map view.
    ShadowPreview,
    /// Shadow maps: each tile's depth bounds, for the PCF early-out.
    ShadowBounds,
    /// SSAO: view-space normals and linear depth.
    AoPrepass,
    /// SSAO: the occlusion estimate.
    AoSsao,
    /// SSAO: the depth-aware blur (square, or separable in two passes).
    AoBlur,
    /// The radiosity views: the patch mesh, indirect light added, black objects.
    Radiosity,
    /// Radiosity form factors: patch ids seen from a shooter.
    Hemicube,
    /// Offscreen images into the window: one, a split, or their difference.
    Composite,
    /// The frame's last pass: the scene target's radiance exposed, tone mapped and encoded.
    Tone,
    /// An environment's maps: irradiance, the prefiltered specular chain, the DFG table.
    Environment,
    /// The environment behind the scene.
    Sky,
}

impl Module {
    /// Every module, scene passes first (models in table order).
    pub fn all() -> Vec<Module> {
        let mut all: Vec<Module> = ShadingModel::ALL
            .into_iter()
            .map(|m| Module::Scene(PassKind::Lit(m)))
            .collect();
        all.extend([
            Module::Scene(PassKind::Unlit),
            Module::Wireframe,
            Module::ShadowDepth,
            Module::ShadowPreview,
            Module::ShadowBounds,
            Module::AoPrepass,
            Module::AoSsao,
            Module::AoBlur,
            Module::Radiosity,
            Module::Hemicube,
            Module::Composite,
            Module::Tone,
            Module::Environment,
            Module::Sky,
        ]);
        all
    }

    /// How reports and labels name it: a model's name, `unlit`, `shadow-depth`, `ao-ssao` …
    pub fn name(self) -> &'static str {
        match self {
            Module::Scene(kind) => kind.name(),
            Module::Wireframe => "wireframe",
            Module::ShadowDepth => "shadow-depth",
            Module::ShadowPreview => "shadow-preview",
            Module::ShadowBounds => "shadow-bounds",
            Module::AoPrepass => "ao-prepass",
            Module::AoSsao => "ao-ssao",
            Module::AoBlur => "ao-blur",
            Module::Radiosity => "radiosity",
            Module::Hemicube => "hemicube",
            Module::Composite => "composite",
            Module::Tone => "tone",
            Module::Environment => "environment",
            Module::Sky => "sky",
        }
    }

    /// Its files after the prelude, in order (paths under `shaders/`).
    pub fn parts(self) -> Vec<&'static str> {
        match self {
            Module::Scene(PassKind::Lit(model)) => {
                let mut parts = vec![COMMON, SHADOW, ENV_LIGHT, ENV_SAMPLED, LIGHTING, AO_APPLY];
                parts.extend(model.spec().wgsl_files());
                parts
            }
            Module::Scene(PassKind::Unlit) => vec![COMMON, UNLIT],
            Module::Wireframe => vec![COMMON, WIREFRAME],
            Module::ShadowDepth => vec![COMMON, SHADOW_DEPTH],
            Module::ShadowPreview => vec![SHADOW_PREVIEW],
            Module::ShadowBounds => vec![SHADOW_BOUNDS],
            Module::AoPrepass => vec![COMMON, AO_SHARED, AO_PREPASS],
            Module::AoSsao => vec![AO_SHARED, AO_SSAO],
            Module::AoBlur => vec![AO_SHARED, AO_BLUR],
            Module::Radiosity => vec![COMMON, RADIOSITY],
            Module::Hemicube => vec![HEMICUBE],
            Module::Composite => vec![COMPOSITE],
            // pass.wgsl defines `draw_output()` from its uniform: no generated draw part.
            Module::Tone => vec![OUTPUT, TONE_OPERATORS, TONE_FALSE_COLOUR, TONE_PASS],
            Module::Environment => {
                vec![ENV_SHARED, ENV_IRRADIANCE, ENV_SPECULAR, ENV_LOBE, ENV_DFG]
            }
            Module::Sky => vec![SKY],
        }
    }

    /// The pass whose draw part ends the module, for the modules whose parts call it: the
    /// scene passes their own (generic or specialised per pipeline), the radiosity views the
    /// unlit pass's generic one.
    pub fn draw_part(self) -> Option<PassKind> {
        match self {
            Module::Scene(kind) => Some(kind),
            Module::Radiosity => Some(PassKind::Unlit),
            _ => None,
        }
    }

    /// The entry points its pipelines use; validation checks each is there.
    pub fn entry_points(self) -> &'static [&'static str] {
        match self {
            Module::Wireframe => &["vs_main", "fs_main", "vs_edges", "fs_edges"],
            Module::ShadowPreview | Module::ShadowBounds => &["cs_main"],
            Module::AoBlur => &["vs_main", "fs_main", "fs_across", "fs_down"],
            Module::Radiosity => &["vs_main", "fs_main", "fs_add", "vs_object", "fs_black"],
            Module::Tone => &[
                "vs_main",
                "fs_main",
                "fs_direct",
                "fs_main_samples",
                "fs_direct_samples",
            ],
            Module::Environment => &[
                "vs_main",
                "fs_moments",
                "fs_irradiance",
                "fs_to_cube",
                "fs_downsample",
                "fs_prefilter",
                "fs_lobe_grid",
                "fs_lobe_texels",
                "fs_lobe_blocks",
                "fs_dfg",
            ],
            _ => &["vs_main", "fs_main"],
        }
    }

    /// Whether `file` is one of its parts.
    pub fn uses(self, file: &str) -> bool {
        self.parts().contains(&file)
    }

    /// The modules `files` are parts of, each once, in [`Module::all`]'s order.
    pub fn using(files: &[String]) -> Vec<Module> {
        Module::all()
            .into_iter()
            .filter(|m| files.iter().any(|f| m.uses(f)))
            .collect()
    }

    /// The file that holds its entry points (its last part), for messages.
    pub fn entry_file(self) -> &'static str {
        self.parts().last().copied().unwrap_or(COMMON)
    }
}

/// Every file some module is made of, each once, in the order first met.
pub fn files() -> Vec<&'static str> {
    let mut files = Vec::new();
    for module in Module::all() {
        for file in module.parts() {
            if !files.contains(&file) {
                files.push(file);
            }
        }
    }
    files
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_model_is_the_shared_files_and_its_rows_parts() {
        assert_eq!(
            Module::Scene(PassKind::Lit(ShadingModel::Gouraud)).parts(),
            vec![
                COMMON,
                "shadow.wgsl",
                "environment_light.wgsl",
                "environment_sampled.wgsl",
                "lighting.wgsl",
                "ambient_occlusion.wgsl",
                "lobes/phong.wgsl",
                "diffuse/lambert.wgsl",
                "evaluation/per_vertex.wgsl"
            ]
        );
    }

    #[test]
    fn a_changed_file_names_the_modules_made_of_it() {
        let using = |file: &str| Module::using(&[file.to_owned()]);
        assert_eq!(
            using("lobes/phong.wgsl"),
            [
                ShadingModel::Phong,
                ShadingModel::Gouraud,
                ShadingModel::Flat
            ]
            .map(|m| Module::Scene(PassKind::Lit(m)))
        );
        assert_eq!(using("composite.wgsl"), vec![Module::Composite]);
        // The output encoding is the tone pass's alone.
        assert_eq!(using("output.wgsl"), vec![Module::Tone]);
        assert_eq!(using("tone/operators.wgsl"), vec![Module::Tone]);
        // Every module that draws the scene's objects is made with common.wgsl.
        let common = using(COMMON);
        for module in [
            Module::Scene(PassKind::Unlit),
            Module::Wireframe,
            Module::ShadowDepth,
            Module::AoPrepass,
            Module::Radiosity,
        ] {
            assert!(common.contains(&module), "{}", module.name());
        }
        assert!(!common.contains(&Module::Composite));
    }
}
