//! The settings a lobe or a diffuse form reads, besides the material. The panel shows the
//! widgets of the active model's parameters; each value lives in
//! [`crate::scene::RenderSettings`] and reaches both renderers through
//! [`super::ShadingContext`] and the frame uniforms.

/// A setting that changes a model's equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Parameter {
    /// Blinn's exponent multiplier k: the exponent is shininess × k.
    BlinnFactor,
    /// Scale the lobe so that a highlight keeps its energy as the exponent changes.
    EnergyNormalised,
    /// The GGX α of every material, or each material's own from its shininess.
    Roughness,
    /// How many bands N·L is quantised into.
    ToonBands,
}

impl Parameter {
    pub fn label(self) -> &'static str {
        match self {
            Parameter::BlinnFactor => "k",
            Parameter::EnergyNormalised => "energy-normalised",
            Parameter::Roughness => "roughness α",
            Parameter::ToonBands => "bands",
        }
    }

    /// What it does, for a tooltip.
    pub fn tip(self) -> &'static str {
        match self {
            Parameter::BlinnFactor => {
                "Blinn's exponent is shininess × k. k = 4 matches Phong's highlight size (N·H's \
                 angle is about half of R·V's); k = 2 is what the thesis used; k = 1 is OpenGL's \
                 fixed function, with wider highlights."
            }
            Parameter::EnergyNormalised => {
                "Multiply the specular lobe by its normalisation, so a highlight keeps its total \
                 energy as the exponent changes (smaller exponent: wider and dimmer): Phong's lobe \
                 × (n + 2)/(2π); Blinn's × (e + 8)/(8π) with e = n·k."
            }
            Parameter::Roughness => {
                "The GGX α in D = α² / (π((N·H)²(α² − 1) + 1)²) and in Smith's G (k = α/2): \
                 small α, a small sharp highlight; α = 1, a broad dim one. Logarithmic scale."
            }
            Parameter::ToonBands => {
                "N·L is quantised into this many equal bands, min(floor(N·L·bands), bands − 1) / \
                 (bands − 1), so the diffuse term takes only that many values."
            }
        }
    }
}
