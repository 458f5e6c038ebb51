//! The prelude every module starts with: the constants Rust and WGSL share (light count, the ids
//! of the term views, light kinds, output modes, PCF kernels and shadow projections, the models'
//! clamps and thresholds), written from the Rust values, so no literal is typed twice.

use std::fmt::Write;

use crate::scene::{
    LightKind, MAX_LIGHTS, MAX_SHADOW_LAYERS, OutputMode, PcfKernel, Projection, ROUGHNESS_RANGE,
    TermView, ToneOperator,
};
use crate::shading::ibl::sampled_lobe::SAMPLED_SPECULAR_SAMPLES;
use crate::shading::lobes::TOON_SPOT_THRESHOLD;
use crate::shading::shadow_filter::{BOUNDS_TILE, KERNEL_REACH};
use crate::shading::tone::false_colour::FALSE_COLOUR_OPERATOR;

/// How errors and the source pane name the generated prelude.
pub const PRELUDE_NAME: &str = "prelude (generated from Rust constants)";

/// The constants Rust and WGSL share, as WGSL: light count, the ids of the term views, light
/// kinds and output modes, and the models' clamps and thresholds (a few dozen lines, written
/// whenever a module is composed).
pub fn prelude() -> String {
    let mut text = String::from(
        "// Written by src/render/shaders/prelude.rs from the Rust constants named beside each line.\n",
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
    for operator in ToneOperator::ALL {
        line(
            format!(
                "const TONE_{}: u32 = {}u;",
                operator.constant_name(),
                operator.id()
            ),
            "scene::ToneOperator",
        );
    }
    line(
        format!("const TONE_FALSE_COLOUR: u32 = {FALSE_COLOUR_OPERATOR}u;"),
        "shading::tone::false_colour::FALSE_COLOUR_OPERATOR",
    );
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
        format!("const SAMPLED_SPECULAR_SAMPLES: u32 = {SAMPLED_SPECULAR_SAMPLES}u;"),
        "shading::ibl::sampled_lobe::SAMPLED_SPECULAR_SAMPLES",
    );
    line(
        format!("const MAX_SHADOW_LAYERS: u32 = {MAX_SHADOW_LAYERS}u;"),
        "scene::MAX_SHADOW_LAYERS",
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
    line(
        format!("const SHADOW_REACH: u32 = {KERNEL_REACH}u;"),
        "shading::shadow_filter::KERNEL_REACH",
    );
    line(
        format!("const SHADOW_TILE: u32 = {BOUNDS_TILE}u;"),
        "shading::shadow_filter::BOUNDS_TILE",
    );
    for projection in Projection::ALL {
        line(
            format!(
                "const SHADOW_{}: u32 = {}u;",
                projection.constant_name(),
                projection.id()
            ),
            "scene::Projection",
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
    format!("TERM_{}", term.label().to_uppercase().replace('-', "_"))
}

/// The prelude's name for a light kind's id: `LIGHT_SPOT`.
pub fn light_constant(kind: LightKind) -> String {
    format!("LIGHT_{}", kind.constant_name())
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
        assert!(p.contains("const TONE_CLIP: u32 = 0u;"), "{p}");
        assert!(p.contains("const ROUGHNESS_MIN: f32 = 0.02;"), "{p}");
        assert!(p.contains("const TOON_SPOT_THRESHOLD: f32 = 0.5;"), "{p}");
        assert!(
            p.contains("const SAMPLED_SPECULAR_SAMPLES: u32 = 64u;"),
            "{p}"
        );
        assert!(p.contains("const SHADOW_PERSPECTIVE: u32 = 1u;"), "{p}");
        assert!(p.contains("const MAX_SHADOW_LAYERS: u32 = 48u;"), "{p}");
    }
}
