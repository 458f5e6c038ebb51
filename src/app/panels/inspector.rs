//! The pixel inspector and the specular-lobe plot: why a pixel has its colour.

use egui::Ui;
use egui_plot::{Legend, Line, Plot};
use glam::Vec3;

use super::light_breakdown::{self, rgb, value_row, vec3};
use crate::scene::{RenderSettings, Scene};
use crate::shading::inspect::Inspection;
use crate::shading::lobe_plot;
use crate::shading::lobes::{BLINN, LobeSpec, PHONG};
use crate::shading::{LightingTerms, ShadingContext};

/// What the inspector shows: the CPU reference at a pixel, and what the GPU drew there.
pub struct PixelReport {
    pub inspection: Inspection,
    /// The scene as it was inspected: its lights and material fill the equations in.
    pub scene: Scene,
    pub gpu: Option<[u8; 4]>,
    /// The scene changed since: the numbers are of the earlier frame.
    pub stale: bool,
}

pub fn ui(ui: &mut Ui, report: Option<&PixelReport>) {
    let Some(report) = report else {
        ui.label("Click a pixel of the 3D view to see why it has its colour.");
        return;
    };
    let i = &report.inspection;
    if report.stale {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            "The scene changed: click again to refresh.",
        );
    }
    egui::Grid::new("inspector_vectors")
        .striped(true)
        .show(ui, |ui| {
            let mut row = |name: &str, value: String, tip: &str| {
                ui.label(name).on_hover_text(tip);
                ui.monospace(value);
                ui.end_row();
            };
            row(
                "pixel",
                format!("{} , {}", i.pixel[0], i.pixel[1]),
                "The pixel you clicked (x right, y down).",
            );
            row(
                "point",
                vec3(i.point),
                "Where the equation is evaluated, in world units.",
            );
            row(
                "N",
                vec3(i.n),
                "Unit surface normal (through the normal matrix).",
            );
            row("V", vec3(i.v), "Unit vector from the point to the eye.");
        });
    ui.label(format!(
        "{} evaluates {}. Each light adds f · (ambient + diffuse + specular); \
         L is the unit vector to it, R = reflect(−L, N), H = normalize(L + V).",
        i.model.label(),
        i.model.spec().evaluation.place()
    ));
    let shares = light_breakdown::shares(report);
    if shares.is_empty() {
        ui.label("No light is on: every term is 0.");
    }
    for share in &shares {
        light_breakdown::light_ui(ui, report, share);
    }
    ui.separator();
    egui::Grid::new("inspector_terms")
        .striped(true)
        .show(ui, |ui| {
            let mut row = |name: &str, value: String| value_row(ui, name, value);
            let sum = |term: fn(&LightingTerms) -> Vec3| {
                let parts: Vec<String> = shares.iter().map(|s| rgb(term(&s.terms))).collect();
                if parts.len() > 1 {
                    format!("{}\n= {}", parts.join(" + "), rgb(term(&i.terms)))
                } else {
                    rgb(term(&i.terms))
                }
            };
            row("ambient, all lights", sum(|t| t.ambient));
            row("diffuse, all lights", sum(|t| t.diffuse));
            row("specular, all lights", sum(|t| t.specular));
            row("total (CPU)", rgb(i.terms.total()));
        });
    light_breakdown::pixel_ui(ui, report);
    ui.separator();
    egui::CollapsingHeader::new("the whole equation, site by site")
        .default_open(false)
        .show(ui, |ui| {
            // Unwrapped, so each equation keeps its alignment; it scrolls sideways if narrow.
            egui::ScrollArea::horizontal()
                .id_salt("inspector_equation")
                .show(ui, |ui| {
                    ui.add(
                        egui::Label::new(egui::RichText::new(&i.equation).monospace())
                            .wrap_mode(egui::TextWrapMode::Extend),
                    );
                });
        });
}

/// Phong's and Blinn's lobes at the current exponent, and the active model's when it has
/// another one (the microfacet lobe, the toon spot).
pub fn lobe_plot(ui: &mut Ui, settings: &RenderSettings, shininess: f32) {
    ui.label(format!(
        "Specular term vs. the eye's angle from the mirror direction (light {}° off the normal)",
        lobe_plot::INCIDENCE_DEGREES
    ))
    .on_hover_text("A larger exponent n gives a narrower lobe: a smaller, sharper highlight.");
    let ctx = ShadingContext::new(&[], glam::Vec3::ZERO, settings);
    let active: &LobeSpec = settings.model.spec().lobe;
    let mut lobes: Vec<(&LobeSpec, String)> = vec![
        (&PHONG, format!("Phong n={shininess:.1}")),
        (
            &BLINN,
            format!("Blinn n·k={:.1}", shininess * ctx.blinn_factor),
        ),
    ];
    if lobes.iter().all(|(l, _)| l.name != active.name) && active.name != "none" {
        lobes.push((
            active,
            format!("{} ({})", active.label, settings.model.label()),
        ));
    }
    let curves: Vec<(String, Vec<[f64; 2]>)> = lobes
        .into_iter()
        .map(|(lobe, name)| (name, lobe_plot::curve(lobe, &ctx, shininess, 90.0, 181)))
        .collect();
    Plot::new("specular_lobe")
        .height(160.0)
        .legend(Legend::default())
        .include_y(0.0)
        .include_y(1.0)
        .x_axis_label("angle from R (°)")
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            for (name, points) in curves {
                plot.line(Line::new(name, points));
            }
        });
}
