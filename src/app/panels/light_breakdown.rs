//! The pixel inspector's per-light breakdown: for each light that is on, which light it is,
//! its L and dot products, and the ambient, diffuse and specular it adds, each equation with
//! its numbers filled in; then the sum over the lights and how the GPU's pixel compares.

use egui::Ui;
use glam::Vec3;

use crate::app::pixel_report::{LightShare, PixelReport};
use crate::shading::term_product::{FactorValue, Product, TermProducts, number, shadow_note};

pub use crate::shading::term_product::rgb;

pub fn vec3(v: Vec3) -> String {
    format!("({:+.3}, {:+.3}, {:+.3})", v.x, v.y, v.z)
}

/// A light's section: its vectors, visibility and AO, then its three terms as filled-in
/// products whose shown numbers multiply to the shown result.
pub fn light_ui(ui: &mut Ui, report: &PixelReport, share: &LightShare) {
    let scene = &report.scene;
    if scene.lights.get(share.index).is_none() {
        return;
    }
    let spec = report.inspection.model.spec();
    let f = share.factor;
    let t = &share.terms;
    let shadow = share
        .shadow_traced
        .then(|| shadow_note(share.visibility))
        .flatten()
        .map(|note| format!(", {note}"))
        .unwrap_or_default();
    let header = format!(
        "light {} · {}: N·L {:+.3}{shadow}, adds {}",
        share.index + 1,
        share.kind,
        share.n_dot_l,
        rgb(t.total())
    );
    egui::CollapsingHeader::new(header)
        .id_salt(("inspector_light", share.index))
        .default_open(true)
        .show(ui, |ui| {
            let columns = value_columns(ui);
            value_grid(ui, ("inspector_light_grid", share.index)).show(ui, |ui| {
                let mut row = |name: &str, value: String| value_row(ui, name, value);
                row(&format!("L{}", share.index + 1), vec3(share.l));
                row(
                    "N·L  R·V  N·H",
                    format!(
                        "{:+.4}  {:+.4}  {:+.4}",
                        share.n_dot_l, share.r_dot_v, share.n_dot_h
                    ),
                );
                row("f", format!("{f:.4} (intensity × attenuation × spot cone)"));
                row("V", visibility_text(report, share));
                if let Some(ao) = ao_text(share) {
                    row("AO", ao);
                }
                let product = |term: fn(&TermProducts) -> &Product, result: Vec3| {
                    product_text(share, term, result, columns)
                };
                row("ambient", product(|p| &p.ambient, t.ambient));
                if share.n_dot_l <= 0.0 && share.lobe == Vec3::ZERO {
                    row(
                        "diffuse, specular",
                        "0: the light is behind the surface (N·L ≤ 0)".into(),
                    );
                    return;
                }
                row("diffuse", product(|p| &p.diffuse, t.diffuse));
                let lobe = match &share.lobe_explained {
                    Some(explained) => format!("{explained}\n= {}", rgb(share.lobe)),
                    None => format!(
                        "{} (the vertices' lobes, blended)\n= {}",
                        spec.lobe.formula,
                        rgb(share.lobe)
                    ),
                };
                row("lobe", lobe);
                row("specular", product(|p| &p.specular, t.specular));
                row("light's sum", rgb(t.total()));
            });
        });
}

/// V's number and where it comes from.
fn visibility_text(report: &PixelReport, share: &LightShare) -> String {
    let v = number(share.visibility);
    if share.shadow_traced {
        let why = shadow_note(share.visibility).unwrap_or_else(|| "lit".to_owned());
        format!("{v} (shadow visibility, traced to the light: {why})")
    } else if report.inspection.shadows_traced {
        format!("{v} (this light casts no shadow)")
    } else {
        format!("{v} (shadows are off)")
    }
}

/// The AO factor where AO is on: its number (blended over the vertices) and what it scales.
fn ao_text(share: &LightShare) -> Option<String> {
    let ao_of = |p: &Product| {
        p.factors
            .iter()
            .find(|f| f.symbol == "AO")
            .map(|f| match f.value {
                FactorValue::Number(x) => x,
                FactorValue::Colour(c) => c.x,
            })
    };
    let mut weighted = 0.0;
    for (w, p) in &share.products {
        weighted += w * ao_of(&p.ambient)?;
    }
    let every = share
        .products
        .iter()
        .any(|(_, p)| ao_of(&p.diffuse).is_some());
    let scaled = if every {
        "every term"
    } else {
        "the ambient term"
    };
    Some(format!(
        "{} (ambient occlusion 1 − intensity·(1 − A); scales {scaled})",
        number(weighted)
    ))
}

/// A term's product: symbols, numbers, result; at the vertices, each vertex's numbers and the
/// blend of their results.
fn product_text(
    share: &LightShare,
    term: fn(&TermProducts) -> &Product,
    result: Vec3,
    columns: usize,
) -> String {
    let Some((_, first)) = share.products.first() else {
        return rgb(result);
    };
    let symbols = term(first).symbols();
    if let [(_, only)] = share.products.as_slice() {
        let p = term(only);
        return format!(
            "{symbols}\n{}\n= {}",
            p.numbers_within(columns),
            rgb(p.result)
        );
    }
    let mut text = format!("{symbols}, at each vertex:");
    for (k, (w, p)) in share.products.iter().enumerate() {
        let p = term(p);
        text += &format!(
            "\nvertex {} (weight {w:.3}): {} = {}",
            k + 1,
            p.numbers(),
            rgb(p.result)
        );
    }
    text + &format!("\n= Σ weight · vertex's = {}", rgb(result))
}

/// The pixel as stored: the CPU's exact value and the GPU's 8-bit one, and whether they differ
/// by more than the rounding to 8 bits.
pub fn pixel_ui(ui: &mut Ui, report: &PixelReport) {
    let cpu = report.inspection.expected * 255.0;
    value_grid(ui, "inspector_pixel")
        .show(ui, |ui| {
            let mut row = |name: &str, value: String| value_row(ui, name, value);
            row("pixel (CPU)", rgb(cpu));
            let Some(p) = report.gpu else {
                let why = if report.gpu_waiting {
                    "waiting for the GPU…"
                } else {
                    "not read"
                };
                row("pixel (GPU)", why.into());
                return;
            };
            let gpu = Vec3::new(f32::from(p[0]), f32::from(p[1]), f32::from(p[2]));
            row("pixel (GPU)", format!("({}, {}, {})", p[0], p[1], p[2]));
            let difference = gpu - cpu;
            row("GPU − CPU", vec3(difference));
            row("", quantisation_note(difference));
        })
        .response
        .on_hover_text(
            "Pixel values are 0..255. The GPU stores 8 bits per channel, so its value is the \
             exact one rounded to the nearest step: a difference within ±0.5 is that rounding.",
        );
}

/// "within the 8-bit rounding step (±0.5)", or which channels are further off and by how many
/// steps.
pub fn quantisation_note(difference: Vec3) -> String {
    // A little slack over half a step: the GPU's float arithmetic is not the CPU's.
    const HALF_STEP: f32 = 0.5 + 1e-3;
    let off: Vec<String> = ["R", "G", "B"]
        .iter()
        .zip(difference.to_array())
        .filter(|(_, d)| d.abs() > HALF_STEP)
        .map(|(c, d)| format!("{c} by {:.0} step(s)", d.abs().round()))
        .collect();
    if off.is_empty() {
        "within the 8-bit rounding step (±0.5 of 1/255)".to_owned()
    } else {
        format!("beyond the 8-bit rounding step: {}", off.join(", "))
    }
}

/// The width of the inspector grids' name column, in points.
const NAME_WIDTH: f32 = 96.0;

/// How many monospace characters fit in a value column of `ui`'s grids.
fn value_columns(ui: &Ui) -> usize {
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    let glyph = ui.ctx().fonts_mut(|f| f.glyph_width(&font, '0')).max(1.0);
    ((ui.available_width() - NAME_WIDTH) / glyph).max(24.0) as usize
}

/// A grid of names and values: striped, its values wrapping at the width left of `ui`.
pub fn value_grid(ui: &Ui, id: impl egui::AsIdSalt) -> egui::Grid {
    let values = ui.available_width() - NAME_WIDTH - ui.spacing().item_spacing.x;
    egui::Grid::new(id)
        .striped(true)
        .max_col_width(values.max(NAME_WIDTH))
}

/// One row of the inspector's grids: a name, and its value in monospace, wrapped where it is
/// wider than the grid's column.
pub fn value_row(ui: &mut Ui, name: &str, value: String) {
    ui.label(name);
    ui.add(egui::Label::new(egui::RichText::new(value).monospace()).wrap());
    ui.end_row();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_difference_within_half_a_step_is_rounding_and_one_beyond_is_named() {
        assert!(quantisation_note(Vec3::new(-0.457, 0.2, 0.0)).starts_with("within"));
        let note = quantisation_note(Vec3::new(-0.457, 2.1, 0.0));
        assert_eq!(note, "beyond the 8-bit rounding step: G by 2 step(s)");
    }
}
