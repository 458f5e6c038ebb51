//! WGSL sources and how a module is put together. Every module starts with a prelude written
//! here from the Rust constants the shaders share (so no literal is typed twice), then
//! `common.wgsl`, then the pass's own parts: for a lit model `lighting.wgsl` and the three
//! files its row names (lobe, diffuse form, evaluation), see [`pass_parts`]. That much is the
//! module's *body*; the draw part ([`super::draw_constants`]), generic or specialised, follows it.

use std::fmt::Write;

use super::draw_constants::{DRAW_PART_NAME, DrawPart, draw_part};
use super::pipelines::PassKind;
use super::shadow::{DEPTH_FILE, DEPTH_SOURCE, MAX_SHADOW_LAYERS};
use crate::scene::{
    LightKind, MAX_LIGHTS, OutputMode, PcfKernel, Projection, ROUGHNESS_RANGE, TermView,
};
use crate::shading::ShadingModel;
use crate::shading::lobes::TOON_SPOT_THRESHOLD;

pub const COMMON_FILE: &str = "common.wgsl";
pub const LIGHTING_FILE: &str = "lighting.wgsl";
/// Group 2 of the lit passes: the shadow maps and `shadow_visibility`.
pub const SHADOW_FILE: &str = "shadow.wgsl";
pub const UNLIT_FILE: &str = "unlit.wgsl";
pub const WIREFRAME_FILE: &str = "wireframe.wgsl";
/// The radiosity views' own pass: see src/render/radiosity_view/.
pub const RADIOSITY_FILE: &str = "radiosity.wgsl";
pub const COMPOSITE_FILE: &str = "composite.wgsl";
/// The lit models' ambient-occlusion part (group 3): see src/render/ambient_occlusion/.
pub const AO_FILE: &str = "ambient_occlusion.wgsl";
/// How errors and the source pane name the generated prelude.
pub const PRELUDE_NAME: &str = "prelude (generated from Rust constants)";

const COMMON: &str = include_str!("../../shaders/common.wgsl");
const LIGHTING: &str = include_str!("../../shaders/lighting.wgsl");
const SHADOW: &str = include_str!("../../shaders/shadow.wgsl");
const UNLIT: &str = include_str!("../../shaders/unlit.wgsl");
const WIREFRAME: &str = include_str!("../../shaders/wireframe.wgsl");
const RADIOSITY: &str = include_str!("../../shaders/radiosity.wgsl");
const AO: &str = include_str!("../../shaders/ambient_occlusion.wgsl");
/// Standalone: copies an offscreen image into the window.
pub const COMPOSITE: &str = include_str!("../../shaders/composite.wgsl");

/// The constants Rust and WGSL share, as WGSL: light count, the ids of the term views, light
/// kinds and output modes, and the models' clamps and thresholds. Written once per process.
pub fn prelude() -> &'static str {
    static PRELUDE: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    PRELUDE.get_or_init(write_prelude)
}

fn write_prelude() -> String {
    let mut text = String::from(
        "// Written by src/render/shaders.rs from the Rust constants named beside each line.\n",
    );
    let mut line = |decl: String, from: &str| {
        let _ = writeln!(text, "{decl} // {from}");
    };
    line(
        format!("const MAX_LIGHTS: u32 = {MAX_LIGHTS}u;"),
        "scene::MAX_LIGHTS",
    );
    line(
        format!("const PI: f32 = {:?};", std::f32::consts::PI),
        "std::f32::consts::PI",
    );
    for mode in OutputMode::ALL {
        line(
            format!("const {}: u32 = {}u;", output_constant(mode), mode.id()),
            "scene::OutputMode",
        );
    }
    for term in TermView::ALL {
        line(
            format!("const {}: u32 = {}u;", term_constant(term), term.id()),
            "scene::TermView",
        );
    }
    for kind in LightKind::ALL {
        line(
            format!("const {}: u32 = {}u;", light_constant(kind), kind.id()),
            "scene::LightKind",
        );
    }
    line(
        format!("const ROUGHNESS_MIN: f32 = {:?};", ROUGHNESS_RANGE.start()),
        "scene::ROUGHNESS_RANGE",
    );
    line(
        format!("const ROUGHNESS_MAX: f32 = {:?};", ROUGHNESS_RANGE.end()),
        "scene::ROUGHNESS_RANGE",
    );
    line(
        format!("const TOON_SPOT_THRESHOLD: f32 = {TOON_SPOT_THRESHOLD:?};"),
        "shading::lobes::TOON_SPOT_THRESHOLD",
    );
    line(
        format!("const MAX_SHADOW_LAYERS: u32 = {MAX_SHADOW_LAYERS}u;"),
        "render::shadow::MAX_SHADOW_LAYERS",
    );
    for kernel in PcfKernel::ALL {
        line(
            format!(
                "const PCF_{}: u32 = {}u;",
                kernel.constant_name(),
                kernel.id()
            ),
            "scene::PcfKernel",
        );
    }
    for (name, projection) in [
        ("ORTHOGRAPHIC", Projection::Orthographic),
        ("PERSPECTIVE", Projection::Perspective),
    ] {
        line(
            format!(
                "const SHADOW_{name}: u32 = {}u;",
                super::shadow::projection_id(projection)
            ),
            "render::shadow::projection_id",
        );
    }
    text
}

/// The prelude's name for an output mode's id: `OUTPUT_LINEAR`.
pub fn output_constant(mode: OutputMode) -> String {
    format!("OUTPUT_{}", mode.constant_name())
}

/// The prelude's name for a term view's id: `TERM_SPECULAR`.
pub fn term_constant(term: TermView) -> String {
    format!("TERM_{}", term.label().to_uppercase())
}

/// The prelude's name for a light kind's id: `LIGHT_SPOT`.
pub fn light_constant(kind: LightKind) -> String {
    format!("LIGHT_{}", kind.constant_name())
}

/// The files of `kind`'s module after the prelude, in order (paths under `shaders/`).
pub fn pass_parts(kind: PassKind) -> Vec<&'static str> {
    match kind {
        PassKind::Lit(model) => {
            let mut parts = vec![COMMON_FILE, SHADOW_FILE, LIGHTING_FILE, AO_FILE];
            parts.extend(model.spec().wgsl_parts().map(|(file, _)| file));
            parts
        }
        PassKind::Unlit => vec![COMMON_FILE, UNLIT_FILE],
        PassKind::Wireframe => vec![COMMON_FILE, WIREFRAME_FILE],
    }
}

/// The embedded text of a shader file, if the renderer has one by that name.
pub fn embedded(file: &str) -> Option<&'static str> {
    match file {
        COMMON_FILE => Some(COMMON),
        LIGHTING_FILE => Some(LIGHTING),
        SHADOW_FILE => Some(SHADOW),
        DEPTH_FILE => Some(DEPTH_SOURCE),
        UNLIT_FILE => Some(UNLIT),
        WIREFRAME_FILE => Some(WIREFRAME),
        RADIOSITY_FILE => Some(RADIOSITY),
        COMPOSITE_FILE => Some(COMPOSITE),
        AO_FILE => Some(AO),
        super::hemicube::FILE => Some(super::hemicube::SOURCE),
        _ => ShadingModel::ALL
            .into_iter()
            .flat_map(|m| m.spec().wgsl_parts())
            .chain(super::ambient_occlusion::PASS_FILES)
            .find(|(name, _)| *name == file)
            .map(|(_, text)| text),
    }
}

/// Every shader file the renderer embeds, each once: for validation and for comparing a
/// shader directory with the binary's copies.
pub fn embedded_files() -> Vec<&'static str> {
    let mut files = vec![
        COMMON_FILE,
        SHADOW_FILE,
        LIGHTING_FILE,
        UNLIT_FILE,
        WIREFRAME_FILE,
        RADIOSITY_FILE,
        COMPOSITE_FILE,
        DEPTH_FILE,
        AO_FILE,
        super::hemicube::FILE,
    ];
    files.extend(super::ambient_occlusion::PASS_FILES.map(|(file, _)| file));
    for model in ShadingModel::ALL {
        for (file, _) in model.spec().wgsl_parts() {
            if !files.contains(&file) {
                files.push(file);
            }
        }
    }
    files
}

/// A module put together from named parts; it can say which part a byte of it is in.
#[derive(Clone, Debug)]
pub struct ComposedModule {
    pub source: String,
    /// Each part's display name and the byte offset where it starts in `source`.
    starts: Vec<(String, usize)>,
}

impl ComposedModule {
    /// The generated prelude, then `parts`: a module as the renderer compiles it.
    pub fn with_prelude<'a>(parts: impl IntoIterator<Item = (String, &'a str)>) -> Self {
        Self::new(std::iter::once((PRELUDE_NAME.to_owned(), prelude())).chain(parts))
    }

    /// The parts joined, each followed by a newline.
    pub fn new<'a>(parts: impl IntoIterator<Item = (String, &'a str)>) -> Self {
        let mut source = String::new();
        let mut starts = Vec::new();
        for (name, text) in parts {
            starts.push((name, source.len()));
            source.push_str(text);
            source.push('\n');
        }
        Self { source, starts }
    }

    /// `(part name, 1-based line, 1-based column)` of byte `offset`.
    pub fn locate(&self, offset: usize) -> (&str, u32, usize) {
        let offset = offset.min(self.source.len());
        let (name, start) = self
            .starts
            .iter()
            .rev()
            .find(|(_, start)| *start <= offset)
            .map_or(("", 0), |(name, start)| (name.as_str(), *start));
        let before = self.source.get(start..offset).unwrap_or("");
        let line = before.matches('\n').count() as u32 + 1;
        let line_start = before.rfind('\n').map_or(0, |p| p + 1);
        let column = before[line_start..].chars().count() + 1;
        (name, line, column)
    }

    /// This module with `kind`'s draw part appended: what the renderer compiles.
    pub fn with_draw_part(mut self, kind: PassKind, part: DrawPart<'_>) -> Self {
        let text = draw_part(kind, part);
        self.starts
            .push((DRAW_PART_NAME.to_owned(), self.source.len()));
        self.source.push_str(&text);
        self.source.push('\n');
        self
    }
}

/// `kind`'s module body (prelude and files, no draw part) from the embedded sources.
pub fn embedded_body(kind: PassKind) -> String {
    ComposedModule::with_prelude(
        pass_parts(kind)
            .into_iter()
            .map(|f| (f.to_owned(), embedded(f).unwrap_or_default())),
    )
    .source
}

/// A body with `kind`'s draw part appended.
pub fn with_draw_part(body: &str, kind: PassKind, part: DrawPart<'_>) -> String {
    let mut source = String::with_capacity(body.len() + 1024);
    source.push_str(body);
    source.push_str(&draw_part(kind, part));
    source.push('\n');
    source
}

/// `kind`'s complete generic module from the embedded sources.
pub fn embedded_module(kind: PassKind) -> String {
    with_draw_part(&embedded_body(kind), kind, DrawPart::Generic)
}

/// The radiosity views' module: the shared parts, radiosity.wgsl and the generic draw part
/// (which reads the output mode from the frame uniforms).
pub fn radiosity_module() -> String {
    ComposedModule::with_prelude([
        (COMMON_FILE.to_owned(), COMMON),
        (RADIOSITY_FILE.to_owned(), RADIOSITY),
    ])
    .with_draw_part(PassKind::Unlit, DrawPart::Generic)
    .source
}

/// Every module the renderer compiles, as (name, complete source): for validation.
pub fn all_modules() -> Vec<(&'static str, String)> {
    let mut modules: Vec<_> = super::shader_source::all_passes()
        .into_iter()
        .chain([PassKind::Wireframe])
        .map(|kind| (super::shader_source::pass_name(kind), embedded_module(kind)))
        .collect();
    modules.push(("composite", COMPOSITE.to_owned()));
    modules.push(("radiosity", radiosity_module()));
    modules.push(("shadow-depth", super::shadow::depth_module_source()));
    modules.extend(super::ambient_occlusion::modules());
    modules.push(("hemicube", super::hemicube::SOURCE.to_owned()));
    modules
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_prelude_holds_the_rust_values() {
        let p = prelude();
        assert!(p.contains("const MAX_LIGHTS: u32 = 8u;"), "{p}");
        assert!(p.contains("const TERM_NORMALS: u32 = 4u;"), "{p}");
        assert!(p.contains("const LIGHT_SPOT: u32 = 2u;"), "{p}");
        assert!(p.contains("const OUTPUT_LINEAR: u32 = 1u;"), "{p}");
        assert!(p.contains("const ROUGHNESS_MIN: f32 = 0.02;"), "{p}");
        assert!(p.contains("const TOON_SPOT_THRESHOLD: f32 = 0.5;"), "{p}");
    }

    #[test]
    fn no_shader_file_repeats_a_shared_constant() {
        // The prelude is the only place these are defined.
        for file in embedded_files() {
            let text = embedded(file).unwrap_or_default();
            for name in [
                "MAX_LIGHTS",
                "PI",
                "TERM_",
                "LIGHT_",
                "OUTPUT_",
                "ROUGHNESS_M",
                "PCF_",
                "SHADOW_",
                "MAX_SHADOW_LAYERS",
            ] {
                assert!(
                    !text.contains(&format!("const {name}")),
                    "{file} defines {name} itself"
                );
            }
        }
    }

    #[test]
    fn a_model_is_the_shared_files_and_its_rows_parts() {
        assert_eq!(
            pass_parts(PassKind::Lit(ShadingModel::Gouraud)),
            vec![
                COMMON_FILE,
                SHADOW_FILE,
                LIGHTING_FILE,
                AO_FILE,
                "lobes/phong.wgsl",
                "diffuse/lambert.wgsl",
                "evaluation/per_vertex.wgsl"
            ]
        );
        for file in embedded_files() {
            assert!(embedded(file).is_some(), "{file}");
        }
    }

    #[test]
    fn offsets_map_back_to_their_part() {
        let m = ComposedModule::new([("a".to_owned(), "x\ny"), ("b".to_owned(), "z\nw")]);
        // "x\ny\nz\nw\n": z is at byte 4, w at byte 6.
        assert_eq!(m.locate(0), ("a", 1, 1));
        assert_eq!(m.locate(2), ("a", 2, 1));
        assert_eq!(m.locate(4), ("b", 1, 1));
        assert_eq!(m.locate(6), ("b", 2, 1));
    }
}
