//! The diffuse forms: what a model makes of N·L. Each is one [`DiffuseSpec`] here and one WGSL
//! file in `shaders/diffuse/` defining `diffuse_factor(n_dot_l)` with the same equation.

use super::ShadingContext;
use super::parameter::Parameter;

/// A diffuse form.
#[derive(Debug)]
pub struct DiffuseSpec {
    /// Its WGSL file is `shaders/diffuse/{name}.wgsl`.
    pub name: &'static str,
    pub label: &'static str,
    /// The factor with symbols only; the diffuse term is `f · factor · Kd · Ld`.
    pub formula: &'static str,
    pub parameters: &'static [Parameter],
    /// The WGSL file: its path under `shaders/` (embedded with all of them, see
    /// `render/shaders/`).
    pub wgsl: &'static str,
    /// The factor for N·L > 0.
    pub eval: fn(f32, &ShadingContext) -> f32,
    /// Forms with hard edges: how far N·L is from the nearest one (see
    /// [`super::lobes::LobeSpec::edge_margin`]).
    pub edge_margin: Option<fn(f32, &ShadingContext) -> f32>,
}

/// Lambert's cosine law: the factor is N·L itself.
pub static LAMBERT: DiffuseSpec = DiffuseSpec {
    name: "lambert",
    label: "Lambert's N·L",
    formula: "max(N·L, 0)",
    parameters: &[],
    wgsl: "diffuse/lambert.wgsl",
    eval: |n_dot_l, _| n_dot_l,
    edge_margin: None,
};

/// Toon: N·L quantised into `toon_bands` equal bands ([`banded`]).
pub static BANDED: DiffuseSpec = DiffuseSpec {
    name: "banded",
    label: "N·L in flat bands",
    formula: "min(floor(N·L·bands), bands − 1) / (bands − 1)",
    parameters: &[Parameter::ToonBands],
    wgsl: "diffuse/banded.wgsl",
    eval: |n_dot_l, ctx| banded(n_dot_l, ctx.toon_bands),
    edge_margin: Some(|n_dot_l, ctx| {
        let bands = ctx.toon_bands.max(2);
        (0..bands)
            .map(|i| (n_dot_l - i as f32 / bands as f32).abs())
            .fold(f32::INFINITY, f32::min)
    }),
};

/// N·L (> 0) quantised into `bands` equal-width bands, the darkest 0 and the brightest 1:
/// `min(floor(N·L·bands), bands − 1) / (bands − 1)`. The band edges lie at N·L = i / bands.
pub fn banded(n_dot_l: f32, bands: u32) -> f32 {
    let b = bands.max(2) as f32;
    (n_dot_l * b).floor().min(b - 1.0) / (b - 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_bands_by_hand() {
        // Edges at 0.25, 0.5, 0.75; values 0, 1/3, 2/3, 1.
        assert_eq!(banded(0.1, 4), 0.0);
        assert!((banded(0.3, 4) - 1.0 / 3.0).abs() < 1e-6);
        assert!((banded(0.6, 4) - 2.0 / 3.0).abs() < 1e-6);
        assert_eq!(banded(0.8, 4), 1.0);
        assert_eq!(banded(1.0, 4), 1.0);
        assert_eq!(banded(0.99, 2), 1.0);
        assert_eq!(banded(0.49, 2), 0.0);
    }

    #[test]
    fn the_band_margin_is_the_distance_to_the_nearest_edge() {
        let ctx = ShadingContext {
            toon_bands: 4,
            ..ShadingContext::default()
        };
        let margin = BANDED.edge_margin.expect("banded has edges");
        // Edges at 0, 0.25, 0.5, 0.75: 0.3 is 0.05 from 0.25.
        assert!((margin(0.3, &ctx) - 0.05).abs() < 1e-6);
        assert!(LAMBERT.edge_margin.is_none());
    }
}
