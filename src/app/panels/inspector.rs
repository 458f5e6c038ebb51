//! The pixel inspector and the specular-lobe plot: why a pixel has its colour.

use egui::Ui;
use egui_plot::{Legend, Line, Plot};
use glam::Vec3;

use crate::scene::RenderSettings;
use crate::shading::ShadingContext;
use crate::shading::inspect::Inspection;
use crate::shading::lobe_plot;
use crate::shading::lobes::{BLINN, LobeSpec, PHONG};

/// What the inspector shows: the CPU reference at a pixel, and what the GPU drew there.
pub struct PixelReport {
    pub inspection: Inspection,
    pub gpu: Option<[u8; 4]>,
    /// The scene changed since: the numbers are of the earlier frame.
    pub stale: bool,
}

fn vec3(v: Vec3) -> String {
    format!("({:+.3}, {:+.3}, {:+.3})", v.x, v.y, v.z)
}

fn rgb(v: Vec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z)
}

pub fn ui(ui: &mut Ui, report: Option<&PixelReport>) {
    let Some(report) = report else {
        ui.label("Turn on \"inspect\" in the top bar, then click a pixel of the 3D view.");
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
            row(
                "L",
                vec3(i.l),
                "Unit vector from the point to the selected light.",
            );
            row("V", vec3(i.v), "Unit vector from the point to the eye.");
            row(
                "R",
                vec3(i.r),
                "L mirrored about N: reflect(−L, N). Phong's highlight is where V meets R.",
            );
            row(
                "H",
                vec3(i.h),
                "Half vector normalize(L + V). Blinn-Phong's highlight is where H meets N.",
            );
            row(
                "N·L",
                format!("{:+.4}", i.n_dot_l),
                "Cosine of the light's incidence; the diffuse factor. No light where ≤ 0.",
            );
            row(
                "R·V",
                format!("{:+.4}", i.r_dot_v),
                "Phong's specular cosine.",
            );
            row(
                "N·H",
                format!("{:+.4}", i.n_dot_h),
                "Blinn-Phong's specular cosine.",
            );
        });
    ui.separator();
    egui::Grid::new("inspector_terms")
        .striped(true)
        .show(ui, |ui| {
            let mut row = |name: &str, value: String| {
                ui.label(name);
                ui.monospace(value);
                ui.end_row();
            };
            row("ambient", rgb(i.terms.ambient));
            row("diffuse", rgb(i.terms.diffuse));
            row("specular", rgb(i.terms.specular));
            row("total (CPU)", rgb(i.terms.total()));
            row("pixel (CPU)", rgb(i.expected * 255.0));
            match report.gpu {
                Some(p) => {
                    let gpu = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
                    row("pixel (GPU)", rgb(gpu));
                    row("GPU − CPU", rgb(gpu - (i.expected * 255.0).round()));
                }
                None => row("pixel (GPU)", "not read".into()),
            }
        })
        .response
        .on_hover_text(
            "Terms are summed over all lights; pixel values are 0..255 as stored in the image.",
        );
    ui.separator();
    // Unwrapped, so each equation keeps its alignment; the pane scrolls sideways if narrow.
    egui::ScrollArea::horizontal()
        .id_salt("inspector_equation")
        .show(ui, |ui| {
            ui.add(
                egui::Label::new(egui::RichText::new(&i.equation).monospace())
                    .wrap_mode(egui::TextWrapMode::Extend),
            );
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
