//! The pixel inspector's environment section (issue 24 §6): the numbers
//! `shading::ibl::inspect_environment` computed at the pixel's evaluation sites, laid out as
//! name–value rows: SH9's irradiance beside the exact one, the split sum's parts for the model's
//! lobe, the Monte Carlo value, and the split sum minus it. Formatting only.

use egui::Ui;
use glam::Vec3;

use super::light_breakdown::{rgb, value_grid, value_row, vec3};
use crate::app::pixel_report::PixelReport;
use crate::scene::environment::IrradianceMethod;
use crate::shading::ibl::EnvironmentLobe;
use crate::shading::ibl::inspect_environment::{EnvironmentInspection, SiteNumbers, SpecularParts};
use crate::shading::ibl::sampled_lobe::SampledLobe;

/// A group of rows under an optional heading (a vertex of a per-vertex model).
pub struct Block {
    pub heading: Option<String>,
    pub rows: Vec<(String, String)>,
}

/// The section, where the scene has an environment.
pub fn environment_ui(ui: &mut Ui, report: &PixelReport) {
    let Some(environment) = &report.environment else {
        return;
    };
    ui.separator();
    egui::CollapsingHeader::new("environment light at this pixel")
        .default_open(true)
        .show(ui, |ui| match environment {
            Err(message) => {
                ui.colored_label(ui.visuals().warn_fg_color, message);
            }
            Ok(numbers) => {
                ui.label(intro(numbers));
                for (k, block) in blocks(numbers).into_iter().enumerate() {
                    if let Some(heading) = &block.heading {
                        ui.strong(heading);
                    }
                    value_grid(ui, ("inspector_environment", k)).show(ui, |ui| {
                        for (name, value) in block.rows {
                            value_row(ui, &name, value);
                        }
                    });
                }
            }
        });
}

/// What the numbers are and where they come from.
pub fn intro(numbers: &EnvironmentInspection) -> String {
    let how = if sampled(numbers) {
        "as the GPU approximates it (the irradiance cube or SH9, and the lobe sampled over the \
         source cube)"
    } else {
        "as the GPU's maps approximate it (split sum)"
    };
    format!(
        "Computed on the CPU from the environment image (intensity {}), at the model's \
         evaluation site(s), {how}, beside the Monte Carlo integral of the same BRDF ({} \
         samples a site, no visibility). R = reflect(−V, N); E is the irradiance (π under a \
         radiance of 1).",
        numbers.intensity, numbers.samples
    )
}

/// The specular's method in the rows: "sampled lobe" where the lobe was sampled, else "split
/// sum" (the toon spot reads its lobe cube whichever the setting).
fn method_name(numbers: &EnvironmentInspection) -> &'static str {
    if sampled(numbers) {
        "sampled lobe"
    } else {
        "split sum"
    }
}

fn sampled(numbers: &EnvironmentInspection) -> bool {
    numbers
        .sites
        .iter()
        .any(|site| matches!(site.specular_parts, SpecularParts::Sampled { .. }))
}

/// Every row: per site, then the pixel's sums.
pub fn blocks(numbers: &EnvironmentInspection) -> Vec<Block> {
    let several = numbers.sites.len() > 1;
    let mut blocks: Vec<Block> = numbers
        .sites
        .iter()
        .enumerate()
        .map(|(k, site)| Block {
            heading: several.then(|| format!("vertex {} (weight {:.3})", k + 1, site.weight)),
            rows: site_rows(numbers, site),
        })
        .collect();
    let (d, s) = numbers.split_sum();
    let (md, ms, sigma) = numbers.monte_carlo();
    let blend = if several { " (vertices blended)" } else { "" };
    let method = method_name(numbers);
    blocks.push(Block {
        heading: Some(format!("at the pixel{blend}")),
        rows: vec![
            row(&format!("{method}, env diffuse + specular"), rgb(d + s)),
            row(
                "Monte Carlo, diffuse + specular",
                plus_minus(md + ms, sigma),
            ),
            row(
                &format!("{method} − Monte Carlo"),
                format!(
                    "{} ({} σ)",
                    signed(numbers.difference()),
                    sigmas(numbers.difference(), sigma)
                ),
            ),
        ],
    });
    blocks
}

fn site_rows(numbers: &EnvironmentInspection, site: &SiteNumbers) -> Vec<(String, String)> {
    let used = match numbers.irradiance_method {
        IrradianceMethod::Sh9 => "SH9",
        IrradianceMethod::Convolved => "the convolved cube (≈ exact, within 1 %)",
    };
    let mut rows = vec![
        row("N", vec3(site.n)),
        row("V", vec3(site.v)),
        row("R", vec3(site.r)),
        row("N·V", format!("{:+.4}", site.n_dot_v)),
        row("E(N), SH9", rgb(site.sh9_irradiance)),
        row("E(N), exact", rgb(site.exact_irradiance)),
        row("SH9 vs exact", percent(site.sh9_error)),
        row("the scene uses", used.to_owned()),
        row("env diffuse Kd·E/π", rgb(site.diffuse)),
    ];
    rows.extend(specular_rows(numbers.lobe, &site.specular_parts, site.r));
    rows.push(row(
        &format!("env specular ({})", method_name(numbers)),
        rgb(site.specular),
    ));
    let mc = &site.monte_carlo;
    rows.push(row(
        "Monte Carlo diffuse",
        plus_minus(mc.diffuse, mc.diffuse_sigma),
    ));
    rows.push(row(
        "Monte Carlo specular",
        plus_minus(mc.specular, mc.specular_sigma),
    ));
    rows
}

/// The specular term's parts; `r` is the site's R, which the dominant direction is measured from.
fn specular_rows(lobe: EnvironmentLobe, parts: &SpecularParts, r: Vec3) -> Vec<(String, String)> {
    match *parts {
        SpecularParts::None => vec![row("env specular", "none (Lambert has no lobe)".to_owned())],
        SpecularParts::Microfacet {
            alpha,
            direction,
            mip,
            prefiltered,
            a,
            b,
            scale,
            back_facing,
        } => {
            let mut rows = vec![
                row("α", format!("{alpha:.4}")),
                row("prefiltered mip", format!("{mip:.3} (√α · (mips − 1))")),
                row(
                    "dominant direction D",
                    format!(
                        "{} ({:.1}° from R towards N)",
                        vec3(direction),
                        direction.angle_between(r).to_degrees()
                    ),
                ),
                row("prefiltered(D, α)", rgb(prefiltered)),
                row("DFG A, B at (N·V, α)", format!("{a:.4}, {b:.4}")),
                row("F0·A + B", rgb(scale)),
            ];
            if back_facing {
                rows.push(row("", "N·V ≤ 0: no specular".to_owned()));
            }
            rows
        }
        SpecularParts::Lobe {
            exponent,
            looked_up,
            level,
            average,
            factor,
            fresnel,
        } => {
            let (name, formula) = match lobe {
                EnvironmentLobe::Blinn | EnvironmentLobe::BlinnFresnel => (
                    "exponent e = n·k",
                    "Blinn's lobe about R as Phong's of e/(4·N·V), the same solid angle; factor 8π·N·V/(e+2) (N·V·(e+8)/(e+2) normalised): Blinn's energy falls towards grazing",
                ),
                EnvironmentLobe::ToonSpot => {
                    ("exponent n", "the toon spot's cone: factor 2π(1 − ½^(1/n))")
                }
                _ => ("exponent n", "factor 2π/(n+1) ((n+2)/(n+1) normalised)"),
            };
            let mut rows = vec![
                row(name, format!("{exponent:.2}")),
                row(
                    "lobe cube level",
                    format!("{level:.3} (the cos^{looked_up:.2} average)"),
                ),
                row("lobe average M(R)", rgb(average)),
                row("lobe factor", format!("{factor:.4}: {formula}")),
            ];
            if let Some(f) = fresnel {
                rows.push(row("Schlick F(N·V)", rgb(f)));
            }
            rows
        }
        SpecularParts::Sampled {
            lobe: sampled,
            samples,
            above,
            estimate,
            scale,
            a,
            b,
        } => {
            let (parameter, estimate_name) = match sampled {
                SampledLobe::Ggx { alpha } => (
                    format!("α {alpha:.4}: H ∝ D(H)·(N·H)"),
                    "lobe mean radiance Σ L·w / Σ w",
                ),
                SampledLobe::Blinn { exponent, .. } => (
                    format!("e = n·k = {exponent:.2}: H ∝ (N·H)^e"),
                    "lobe integral Σ L·w / K",
                ),
                SampledLobe::Phong { exponent, .. } => (
                    format!("n = {exponent:.2}: L ∝ (R·L)^n"),
                    "lobe integral Σ L·w / K",
                ),
            };
            let mut rows = vec![
                row(
                    "sampled lobe",
                    format!(
                        "{samples} directions, {above} above the surface; {parameter}; \
                         each read at the source mip of its share of the lobe"
                    ),
                ),
                row(estimate_name, rgb(estimate)),
            ];
            match (sampled, lobe) {
                (SampledLobe::Ggx { .. }, _) => {
                    rows.push(row("DFG A, B at (N·V, α)", format!("{a:.4}, {b:.4}")));
                    rows.push(row("F0·A + B", rgb(scale)));
                }
                (_, EnvironmentLobe::BlinnFresnel) => rows.push(row("Schlick F(N·V)", rgb(scale))),
                _ => rows.push(row("Ks", rgb(scale))),
            }
            rows
        }
    }
}

fn row(name: &str, value: String) -> (String, String) {
    (name.to_owned(), value)
}

fn signed(v: Vec3) -> String {
    format!("({:+.4}, {:+.4}, {:+.4})", v.x, v.y, v.z)
}

fn percent(v: Vec3) -> String {
    let v = v * 100.0;
    format!("({:+.1} %, {:+.1} %, {:+.1} %)", v.x, v.y, v.z)
}

fn plus_minus(v: Vec3, sigma: Vec3) -> String {
    format!("{} ± {}", rgb(v), rgb(sigma))
}

/// The difference in units of σ, per channel ("–" where σ is 0).
fn sigmas(difference: Vec3, sigma: Vec3) -> String {
    let parts: Vec<String> = difference
        .to_array()
        .into_iter()
        .zip(sigma.to_array())
        .map(|(d, s)| {
            if s > 0.0 {
                format!("{:+.1}", d / s)
            } else {
                "–".to_owned()
            }
        })
        .collect();
    parts.join(", ")
}
