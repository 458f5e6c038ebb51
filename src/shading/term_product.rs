//! A light's three terms at one site as products of named factors with their numbers, for the
//! pixel inspector: every factor that scales a term is listed, shadow visibility V and the AO
//! factor included, so the numbers shown multiply to the result shown.

use glam::Vec3;

use super::model::ModelSpec;
use super::{LightContribution, ShadingContext};
use crate::scene::{AoTarget, Light, Material};

/// One factor of a term: its symbol and its value, a number or a colour.
#[derive(Clone, Debug, PartialEq)]
pub struct Factor {
    pub symbol: String,
    pub value: FactorValue,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FactorValue {
    Number(f32),
    Colour(Vec3),
}

impl FactorValue {
    fn as_vec3(self) -> Vec3 {
        match self {
            FactorValue::Number(x) => Vec3::splat(x),
            FactorValue::Colour(c) => c,
        }
    }
}

/// A term as `factor · factor · …`, and its value as the lighting code computed it.
#[derive(Clone, Debug, PartialEq)]
pub struct Product {
    pub factors: Vec<Factor>,
    pub result: Vec3,
}

impl Product {
    /// "f · V · max(N·L, 0) · Kd · Ld".
    pub fn symbols(&self) -> String {
        let symbols: Vec<&str> = self.factors.iter().map(|f| f.symbol.as_str()).collect();
        symbols.join(" · ")
    }

    /// "0.3681 · 0.0000 · 0.2975 · (0.550, 0.550, 0.550) · (0.800, 0.650, 0.500)".
    pub fn numbers(&self) -> String {
        let numbers: Vec<String> = self
            .factors
            .iter()
            .map(|f| match f.value {
                FactorValue::Number(x) => number(x),
                FactorValue::Colour(c) => rgb(c),
            })
            .collect();
        numbers.join(" · ")
    }

    /// "= numbers", broken before a " · " wherever a line would pass `columns` characters;
    /// the lines after the first start "  · ", so no colour is cut in two.
    pub fn numbers_within(&self, columns: usize) -> String {
        let mut text = String::from("=");
        let mut line = 1;
        for (k, f) in self.factors.iter().enumerate() {
            let shown = match f.value {
                FactorValue::Number(x) => number(x),
                FactorValue::Colour(c) => rgb(c),
            };
            let joint = if k == 0 { " " } else { " · " };
            if k > 0 && line + joint.len() + shown.chars().count() > columns {
                text += "\n  · ";
                line = 4;
            } else {
                text += joint;
                line += joint.chars().count();
            }
            text += &shown;
            line += shown.chars().count();
        }
        text
    }

    /// The factors multiplied: the result up to float rounding.
    pub fn multiplied(&self) -> Vec3 {
        self.factors.iter().map(|f| f.value.as_vec3()).product()
    }
}

/// How a scalar factor is shown.
pub fn number(x: f32) -> String {
    format!("{x:.4}")
}

/// How a colour factor or result is shown.
pub fn rgb(v: Vec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z)
}

/// Where shadows and AO were traced for the inspection: what adds V and the AO factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Occluded {
    /// The scene's shadows are on (V is traced for the lights that cast shadows).
    pub shadows: bool,
    /// The AO factor `1 − intensity · (1 − A)` at the site, when AO is on, and the terms it
    /// scales.
    pub ao: Option<(f32, AoTarget)>,
}

impl Occluded {
    /// For a site with AO value `a` (1 without AO), in the context the evaluation used.
    pub fn at(ctx: &ShadingContext, a: f32) -> Self {
        Occluded {
            shadows: ctx.occlusion.is_some_and(|o| o.shadows_on()),
            ao: ctx
                .occlusion
                .is_some_and(|o| o.ambient_occlusion_on())
                .then_some((1.0 - ctx.ao_intensity * (1.0 - a), ctx.ao_applies_to)),
        }
    }
}

/// A light's ambient, diffuse and specular at one site, each as a product.
#[derive(Clone, Debug, PartialEq)]
pub struct TermProducts {
    pub ambient: Product,
    pub diffuse: Product,
    pub specular: Product,
}

/// Light `c`'s terms at a site, AO applied as the site applies it: `f · Ka · La [· AO]`,
/// `f · V · diffuse(N·L) · Kd · Ld [· AO]`, `f · V · lobe · Ls [· AO]`.
pub fn term_products(
    c: &LightContribution,
    light: &Light,
    material: &Material,
    spec: &ModelSpec,
    occluded: Occluded,
) -> TermProducts {
    let factor = |symbol: &str, value: FactorValue| Factor {
        symbol: symbol.to_owned(),
        value,
    };
    let f = factor("f", FactorValue::Number(c.factor));
    let v = factor("V", FactorValue::Number(c.visibility));
    let ao = |all: bool| {
        occluded
            .ao
            .filter(|(_, target)| all || *target == AoTarget::All)
            .map(|(d, _)| d)
    };
    let product = |mut factors: Vec<Factor>, result: Vec3, ao: Option<f32>| {
        if let Some(d) = ao {
            factors.push(factor("AO", FactorValue::Number(d)));
        }
        Product {
            factors,
            result: result * ao.unwrap_or(1.0),
        }
    };
    TermProducts {
        ambient: product(
            vec![
                f.clone(),
                factor("Ka", FactorValue::Colour(material.ambient)),
                factor("La", FactorValue::Colour(light.ambient)),
            ],
            c.terms.ambient,
            ao(true),
        ),
        diffuse: product(
            vec![
                f.clone(),
                v.clone(),
                factor(spec.diffuse.formula, FactorValue::Number(c.diffuse_factor)),
                factor("Kd", FactorValue::Colour(material.diffuse)),
                factor("Ld", FactorValue::Colour(light.diffuse)),
            ],
            c.terms.diffuse,
            ao(false),
        ),
        specular: product(
            vec![
                f,
                v,
                factor("lobe", FactorValue::Colour(c.lobe)),
                factor("Ls", FactorValue::Colour(light.specular)),
            ],
            c.terms.specular,
            ao(false),
        ),
    }
}

/// "in shadow", "partly in shadow, V = 0.40", or nothing where the light reaches the point
/// unblocked (or casts no shadow).
pub fn shadow_note(visibility: f32) -> Option<String> {
    if visibility <= 0.0 {
        Some("in shadow".to_owned())
    } else if visibility < 1.0 {
        Some(format!("partly in shadow, V = {visibility:.2}"))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shadowed_lights_note_says_so_and_a_lit_one_says_nothing() {
        assert_eq!(shadow_note(0.0).as_deref(), Some("in shadow"));
        assert_eq!(
            shadow_note(0.4).as_deref(),
            Some("partly in shadow, V = 0.40")
        );
        assert_eq!(shadow_note(1.0), None);
    }

    #[test]
    fn numbers_are_listed_in_the_order_of_the_symbols() {
        let product = Product {
            factors: vec![
                Factor {
                    symbol: "f".into(),
                    value: FactorValue::Number(0.5),
                },
                Factor {
                    symbol: "Kd".into(),
                    value: FactorValue::Colour(Vec3::new(0.25, 1.0, 0.0)),
                },
            ],
            result: Vec3::new(0.125, 0.5, 0.0),
        };
        assert_eq!(product.symbols(), "f · Kd");
        assert_eq!(product.numbers(), "0.5000 · (0.250, 1.000, 0.000)");
        assert_eq!(product.multiplied(), product.result);
        assert_eq!(
            product.numbers_within(80),
            "= 0.5000 · (0.250, 1.000, 0.000)"
        );
        assert_eq!(
            product.numbers_within(20),
            "= 0.5000\n  · (0.250, 1.000, 0.000)"
        );
    }
}
