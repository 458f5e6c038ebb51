//! What is the same for every vertex and fragment of a draw, and the WGSL that holds it: the
//! *draw part*, the last part of every scene pass's module (see `shaders/common.wgsl`).
//!
//! The generic pipeline's draw part reads these from the frame uniforms, so one pipeline draws
//! any scene, but every fragment then loops over `frame.light_count`, branches on each light's
//! kind and on the term view, output mode and energy normalisation. A specialised pipeline's
//! draw part writes them in, so the shader compiler unrolls the light loop, keeps only each
//! light's own kind of code and drops what the term view does not show. On llvmpipe, where a
//! fragment shader runs on the CPU, that halves the per-fragment cost (docs/performance.md).
//!
//! Whether shadow maps and ambient occlusion may be on is written in too: with either off, a
//! specialised pipeline compiles no shadow lookup or AO texture load at all, where the generic
//! one still reads their (neutral) bindings per fragment. On llvmpipe the AO load alone cost
//! as much per fragment as a Lambert light (docs/performance.md, issue 25).
//!
//! Two ways to write them in, compared by `shadelab bench --specialise`: generated WGSL
//! constants ([`Specialisation::Constants`], one module per combination) and pipeline-overridable
//! constants ([`Specialisation::Overrides`], one module per pass, values given at pipeline
//! creation).

use std::fmt::Write as _;

use super::core::PassKind;
use super::shaders::prelude::{light_constant, output_constant, term_constant};
use crate::scene::{
    AoTechnique, Light, LightKind, MAX_LIGHTS, OutputMode, Scene, ShadowTechnique, TermView,
};

/// How the renderer builds the pipelines it draws with.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Specialisation {
    /// Only the generic pipelines built at start-up.
    Generic,
    /// Pipelines whose draw part is generated WGSL with the draw's values as constants.
    #[default]
    Constants,
    /// Pipelines from one module per pass that declares the values as `override`s.
    Overrides,
}

impl Specialisation {
    pub const ALL: [Specialisation; 3] = [
        Specialisation::Generic,
        Specialisation::Constants,
        Specialisation::Overrides,
    ];

    /// The name `--specialise` takes and reports print.
    pub fn name(self) -> &'static str {
        match self {
            Specialisation::Generic => "generic",
            Specialisation::Constants => "constants",
            Specialisation::Overrides => "overrides",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// The values a specialised pipeline is built for. Equal constants, equal pipeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct DrawConstants {
    /// The kinds of the enabled lights, in the order the frame uniforms hold them; `None` after
    /// the last. A light that is switched off is not here, so it costs nothing.
    pub lights: [Option<LightKind>; MAX_LIGHTS],
    pub term: TermView,
    pub output: OutputMode,
    pub energy_normalised: bool,
    /// Shadow maps may be on (the scene asks for them). `false` only where the shadow feature
    /// is certainly off, so the lit models skip `shadow_visibility` (V = 1); `true` leaves the
    /// check to the shadow uniforms, which also cover a feature that failed for the frame.
    pub shadows: bool,
    /// Ambient occlusion may be on; `false` only where its texture is certainly the 1×1 white
    /// (A = 1), so the lit models skip the AO load and darkening.
    pub ambient_occlusion: bool,
    /// An environment may light the scene; `false` only where none is chosen, so the lit
    /// models read no environment map. `true` with maps that failed to load reads black ones.
    pub environment: bool,
}

impl DrawConstants {
    /// What `scene`'s frame uniforms hold (`FrameUniforms::new` packs the same lights).
    pub fn of(scene: &Scene) -> Self {
        let mut lights = [None; MAX_LIGHTS];
        for (slot, light) in lights.iter_mut().zip(Light::active(&scene.lights)) {
            *slot = Some(light.kind);
        }
        Self {
            lights,
            term: scene.settings.term,
            output: scene.settings.output,
            energy_normalised: scene.settings.energy_normalised,
            shadows: scene.settings.shadows.technique != ShadowTechnique::Off,
            ambient_occlusion: scene.settings.ambient_occlusion.technique != AoTechnique::Off,
            environment: scene.settings.environment.is_on(),
        }
    }

    /// Only what `kind`'s shader reads: the unlit pass depends on the output mode alone, so
    /// every light set shares one unlit pipeline.
    pub fn for_pass(self, kind: PassKind) -> Self {
        match kind {
            PassKind::Lit(_) => self,
            PassKind::Unlit => Self {
                lights: [None; MAX_LIGHTS],
                term: TermView::default(),
                output: self.output,
                energy_normalised: false,
                shadows: false,
                ambient_occlusion: false,
                environment: false,
            },
        }
    }

    pub fn light_count(&self) -> usize {
        self.lights.iter().flatten().count()
    }

    /// For labels and logs: "2 lights (point, spot), full, display, energy off, shadows on,
    /// AO off".
    pub fn describe(&self) -> String {
        let kinds: Vec<&str> = self.lights.iter().flatten().map(|k| k.label()).collect();
        let on = |b: bool| if b { "on" } else { "off" };
        format!(
            "{} light{} ({}), {}, {}, energy {}, shadows {}, AO {}, environment {}",
            kinds.len(),
            if kinds.len() == 1 { "" } else { "s" },
            kinds.join(", "),
            self.term.label(),
            self.output.constant_name().to_lowercase(),
            on(self.energy_normalised),
            on(self.shadows),
            on(self.ambient_occlusion),
            on(self.environment),
        )
    }
}

/// How the draw part of a module is written.
#[derive(Clone, Copy, Debug)]
pub enum DrawPart<'a> {
    /// Reads everything from the frame uniforms.
    Generic,
    /// Writes `constants` in as WGSL.
    Constants(&'a DrawConstants),
    /// Declares `override`s, set per pipeline with [`override_values`].
    Overrides,
}

/// How errors and the source pane name the draw part.
pub const DRAW_PART_NAME: &str = "draw part (generated per pipeline)";

const OVERRIDE_TERM: &str = "DRAW_TERM";
const OVERRIDE_OUTPUT: &str = "DRAW_OUTPUT";
const OVERRIDE_ENERGY: &str = "DRAW_ENERGY_NORMALISED";
const OVERRIDE_SHADOWS: &str = "DRAW_SHADOWS";
const OVERRIDE_AO: &str = "DRAW_AMBIENT_OCCLUSION";
const OVERRIDE_ENVIRONMENT: &str = "DRAW_ENVIRONMENT";
const OVERRIDE_LIGHT_COUNT: &str = "DRAW_LIGHT_COUNT";
const OVERRIDE_LIGHT_KIND: &str = "DRAW_LIGHT_KIND_";

/// The draw part of `kind`'s module. Lit passes also get `each_light`, the loop over the lights
/// that `light_terms` in lighting.wgsl calls.
pub fn draw_part(kind: PassKind, part: DrawPart<'_>) -> String {
    let lit = matches!(kind, PassKind::Lit(_));
    let mut text = String::new();
    // Shadows and AO: the generic part leaves the check to their own uniforms (`true`: they
    // may be on), so one pipeline still draws any scene.
    let (term, output, energy, shadows, ao, environment) = match part {
        DrawPart::Generic => {
            text.push_str("// Generic: read from the frame uniforms at run time.\n");
            (
                "frame.term".to_owned(),
                "frame.output_mode".to_owned(),
                "frame.energy_normalised != 0u".to_owned(),
                "true".to_owned(),
                "true".to_owned(),
                "frame.environment.on != 0u".to_owned(),
            )
        }
        DrawPart::Constants(c) => {
            let _ = writeln!(text, "// Specialised for: {}.", c.describe());
            (
                term_constant(c.term),
                output_constant(c.output),
                c.energy_normalised.to_string(),
                c.shadows.to_string(),
                c.ambient_occlusion.to_string(),
                c.environment.to_string(),
            )
        }
        DrawPart::Overrides => {
            text.push_str("// Specialised by pipeline-overridable constants.\n");
            let _ = writeln!(text, "override {OVERRIDE_TERM}: u32 = 0u;");
            let _ = writeln!(text, "override {OVERRIDE_OUTPUT}: u32 = 0u;");
            let _ = writeln!(text, "override {OVERRIDE_ENERGY}: bool = false;");
            let _ = writeln!(text, "override {OVERRIDE_SHADOWS}: bool = true;");
            let _ = writeln!(text, "override {OVERRIDE_AO}: bool = true;");
            let _ = writeln!(text, "override {OVERRIDE_ENVIRONMENT}: bool = false;");
            (
                OVERRIDE_TERM.to_owned(),
                OVERRIDE_OUTPUT.to_owned(),
                OVERRIDE_ENERGY.to_owned(),
                OVERRIDE_SHADOWS.to_owned(),
                OVERRIDE_AO.to_owned(),
                OVERRIDE_ENVIRONMENT.to_owned(),
            )
        }
    };
    let _ = writeln!(text, "fn draw_term() -> u32 {{ return {term}; }}");
    let _ = writeln!(text, "fn draw_output() -> u32 {{ return {output}; }}");
    let _ = writeln!(
        text,
        "fn draw_energy_normalised() -> bool {{ return {energy}; }}"
    );
    let _ = writeln!(text, "fn draw_shadows() -> bool {{ return {shadows}; }}");
    let _ = writeln!(
        text,
        "fn draw_ambient_occlusion() -> bool {{ return {ao}; }}"
    );
    let _ = writeln!(
        text,
        "fn draw_environment() -> bool {{ return {environment}; }}"
    );
    if lit {
        write_each_light(&mut text, part);
    }
    text
}

fn write_each_light(text: &mut String, part: DrawPart<'_>) {
    text.push_str(
        "fn each_light(p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) -> Terms {\n    \
         var terms = no_terms();\n",
    );
    match part {
        DrawPart::Generic => text.push_str(
            "    for (var i = 0u; i < frame.light_count; i += 1u) {\n        \
             terms = add_light(terms, i, frame.lights[i].kind, p, n, v);\n    }\n",
        ),
        DrawPart::Constants(c) => {
            for (i, kind) in c.lights.iter().flatten().enumerate() {
                let _ = writeln!(
                    text,
                    "    terms = add_light(terms, {i}u, {}, p, n, v);",
                    light_constant(*kind)
                );
            }
        }
        DrawPart::Overrides => {
            let _ = writeln!(
                text,
                "    for (var i = 0u; i < {OVERRIDE_LIGHT_COUNT}; i += 1u) {{\n        \
                 terms = add_light(terms, i, draw_light_kind(i), p, n, v);\n    }}"
            );
        }
    }
    text.push_str("    return terms;\n}\n");
    if let DrawPart::Overrides = part {
        let _ = writeln!(text, "override {OVERRIDE_LIGHT_COUNT}: u32 = 0u;");
        text.push_str("fn draw_light_kind(i: u32) -> u32 {\n    switch i {\n");
        for i in 0..MAX_LIGHTS {
            let _ = writeln!(
                text,
                "        case {i}u: {{ return {OVERRIDE_LIGHT_KIND}{i}; }}"
            );
        }
        text.push_str("        default: { return 0u; }\n    }\n}\n");
        for i in 0..MAX_LIGHTS {
            let _ = writeln!(text, "override {OVERRIDE_LIGHT_KIND}{i}: u32 = 0u;");
        }
    }
}

/// The values of [`DrawPart::Overrides`]' constants for `constants`, as pipeline creation takes
/// them; only those `kind`'s module declares.
pub fn override_values(kind: PassKind, constants: &DrawConstants) -> Vec<(String, f64)> {
    let mut values = vec![
        (OVERRIDE_TERM.to_owned(), f64::from(constants.term.id())),
        (OVERRIDE_OUTPUT.to_owned(), f64::from(constants.output.id())),
        (
            OVERRIDE_ENERGY.to_owned(),
            f64::from(u8::from(constants.energy_normalised)),
        ),
        (
            OVERRIDE_SHADOWS.to_owned(),
            f64::from(u8::from(constants.shadows)),
        ),
        (
            OVERRIDE_AO.to_owned(),
            f64::from(u8::from(constants.ambient_occlusion)),
        ),
        (
            OVERRIDE_ENVIRONMENT.to_owned(),
            f64::from(u8::from(constants.environment)),
        ),
    ];
    if matches!(kind, PassKind::Lit(_)) {
        values.push((
            OVERRIDE_LIGHT_COUNT.to_owned(),
            constants.light_count() as f64,
        ));
        for (i, kind) in constants.lights.iter().enumerate() {
            let id = kind.map_or(0, LightKind::id);
            values.push((format!("{OVERRIDE_LIGHT_KIND}{i}"), f64::from(id)));
        }
    }
    values
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::ShadingModel;

    fn two_lights() -> DrawConstants {
        let mut lights = [None; MAX_LIGHTS];
        lights[0] = Some(LightKind::Point);
        lights[1] = Some(LightKind::Spot);
        DrawConstants {
            lights,
            term: TermView::Diffuse,
            output: OutputMode::Linear,
            energy_normalised: true,
            shadows: false,
            ambient_occlusion: true,
            environment: false,
        }
    }

    #[test]
    fn constants_write_one_add_light_per_light_with_its_kind() {
        let text = draw_part(
            PassKind::Lit(ShadingModel::Phong),
            DrawPart::Constants(&two_lights()),
        );
        assert!(
            text.contains("add_light(terms, 0u, LIGHT_POINT, p, n, v);"),
            "{text}"
        );
        assert!(
            text.contains("add_light(terms, 1u, LIGHT_SPOT, p, n, v);"),
            "{text}"
        );
        assert_eq!(text.matches("add_light(").count(), 2, "{text}");
        assert!(text.contains("return TERM_DIFFUSE;"), "{text}");
        assert!(text.contains("return OUTPUT_LINEAR;"), "{text}");
        assert!(text.contains("return true;"), "{text}");
        assert!(!text.contains("frame."), "{text}");
    }

    #[test]
    fn shadows_and_ao_are_constants_only_where_specialised() {
        let kind = PassKind::Lit(ShadingModel::Phong);
        // two_lights(): shadows off, AO on.
        let text = draw_part(kind, DrawPart::Constants(&two_lights()));
        assert!(
            text.contains("fn draw_shadows() -> bool { return false; }"),
            "{text}"
        );
        assert!(
            text.contains("fn draw_ambient_occlusion() -> bool { return true; }"),
            "{text}"
        );
        // The generic pipeline draws any scene: the effects' own uniforms decide.
        let generic = draw_part(kind, DrawPart::Generic);
        assert!(generic.contains("fn draw_shadows() -> bool { return true; }"));
        assert!(generic.contains("fn draw_ambient_occlusion() -> bool { return true; }"));
    }

    #[test]
    fn the_scene_says_whether_shadows_and_ao_may_be_on() {
        let mut scene = Scene::default();
        let off = DrawConstants::of(&scene);
        assert!(!off.shadows && !off.ambient_occlusion);
        scene.settings.shadows.technique = ShadowTechnique::Map;
        assert!(DrawConstants::of(&scene).shadows);
        scene.settings.ambient_occlusion.technique = AoTechnique::Ssao;
        let on = DrawConstants::of(&scene);
        assert!(on.shadows && on.ambient_occlusion);
        assert_ne!(on, off, "a different pipeline");
        // The unlit pass reads neither: one pipeline for every setting.
        assert_eq!(on.for_pass(PassKind::Unlit), off.for_pass(PassKind::Unlit));
    }

    #[test]
    fn the_unlit_pass_depends_on_the_output_alone() {
        let c = two_lights();
        let unlit = c.for_pass(PassKind::Unlit);
        assert_eq!(unlit.light_count(), 0);
        assert_eq!(unlit.output, OutputMode::Linear);
        let text = draw_part(PassKind::Unlit, DrawPart::Constants(&unlit));
        assert!(!text.contains("each_light"), "{text}");
    }

    #[test]
    fn override_values_name_every_override_the_module_declares() {
        let kind = PassKind::Lit(ShadingModel::Phong);
        let text = draw_part(kind, DrawPart::Overrides);
        let values = override_values(kind, &two_lights());
        assert_eq!(text.matches("override ").count(), values.len(), "{text}");
        for (name, _) in &values {
            assert!(text.contains(&format!("override {name}:")), "{name}");
        }
        let count = values.iter().find(|(n, _)| n == OVERRIDE_LIGHT_COUNT);
        assert_eq!(count.map(|(_, v)| *v), Some(2.0));
    }

    #[test]
    fn a_switched_off_light_is_not_in_the_constants() {
        let mut scene = Scene::default();
        let mut off = scene.lights[0].clone();
        off.enabled = false;
        off.kind = LightKind::Spot;
        scene.lights.push(off);
        let c = DrawConstants::of(&scene);
        assert_eq!(c.light_count(), Light::active(&scene.lights).count());
        assert!(!c.lights.contains(&Some(LightKind::Spot)));
    }
}
