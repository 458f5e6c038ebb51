//! The pixel inspector window and the specular-lobe plot: why a pixel has its colour.

use egui::Ui;
use egui_plot::{Legend, Line, Plot};
use glam::Vec3;

use super::inspector_environment;
use super::light_breakdown::{self, rgb, value_grid, value_row, vec3};
use crate::app::open_windows::WindowId;
use crate::app::pixel_report::{self, PixelReport};
use crate::app::window::{AppContext, AppRequest, AppWindow};
use crate::scene::RenderSettings;
use crate::shading::ibl::inspect_environment::EnvironmentCache;
use crate::shading::lobe_plot;
use crate::shading::lobes::{BLINN, LobeSpec, PHONG};
use crate::shading::{LightingTerms, ShadingContext};

/// The window's width when it opens, in points, where the view has room: a light's filled-in
/// diffuse (in monospace) fits on one line beside its name.
const WIDTH: f32 = 580.0;
/// The narrowest it opens: a light's header, one line that does not wrap, fits.
const MIN_WIDTH: f32 = 380.0;
/// Its distance from the view's edges when placed.
const MARGIN: f32 = 8.0;
/// Passes in which a new inspection places the window.
const PLACING_PASSES: u8 = 3;

/// The pixel inspector: a window floating over the view, not a pane beside it, so opening it
/// ("inspect") leaves the view where it is and the first click lands on what it showed. While
/// it is open a click in the view inspects a pixel; closing it turns that off.
#[derive(Default)]
pub struct InspectorWindow {
    /// The report of the last clicked pixel.
    pub report: Option<PixelReport>,
    /// The environment its numbers were computed from, kept for the next click.
    pub environment_cache: EnvironmentCache,
    /// The pixel the window was last moved aside for, and the passes it is still placed in
    /// (it is moved once per click, then left where the user drags it).
    placed_for: Option<([u32; 2], u8)>,
}

impl AppWindow for InspectorWindow {
    fn id(&self) -> WindowId {
        WindowId::Inspector
    }

    fn show(
        &mut self,
        ui: &mut Ui,
        open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest> {
        let ctx = ui.ctx();
        if let Some(report) = &mut self.report {
            report.mark_stale(&cx.state.scene);
        }
        let view = cx.view.rect;
        // At most half the view's width, so the half it moves to never holds the pixel, and
        // three quarters of its height, so the view's lower corners stay free to click.
        let width = WIDTH.min(view.width() * 0.5 - 1.5 * MARGIN).max(MIN_WIDTH);
        let height = (view.height() * 0.75).max(200.0);
        // Its top-left corner; the window is laid out from there (one pivot, so a move never
        // makes it jump).
        let right = if view.is_positive() {
            view.right_top() + egui::vec2(-MARGIN - width, MARGIN)
        } else {
            ctx.content_rect().right_top() - egui::vec2(width, 0.0)
        };
        // On a new click, the window moves to the top corner of the view away from the
        // inspected pixel, so it never hides what it explains; it stays where it is dragged.
        let clicked = self.report.as_ref().map(|r| r.inspection.pixel);
        let mut window = egui::Window::new(self.id().name()).pivot(egui::Align2::LEFT_TOP);
        if let Some(pixel) = clicked
            && self.placed_for.map(|(p, _)| p) != Some(pixel)
        {
            self.placed_for = Some((pixel, PLACING_PASSES));
        }
        match &mut self.placed_for {
            // Set for a few passes, not one: a pass egui discards (a new layout's sizing pass)
            // would otherwise lose the move.
            Some((pixel, passes)) if *passes > 0 && view.is_positive() => {
                *passes -= 1;
                let x = view.left() + pixel[0] as f32 / ctx.pixels_per_point();
                let at = if x > view.center().x {
                    // Left of the pixel; where the view's left half is too narrow for it, it
                    // reaches over the side panel rather than over the pixel.
                    let left = (x - MARGIN - width)
                        .min(view.left() + MARGIN)
                        .max(cx.view.area.left() + MARGIN);
                    egui::pos2(left, view.top() + MARGIN)
                } else {
                    right
                };
                // egui 0.37 keeps a title-bar-dragged window's stored position over
                // `current_pos`; drag-from-anywhere, for these passes only, lets it through.
                window = window.drag_area(egui::WindowDrag::Anywhere).current_pos(at);
            }
            _ => window = window.default_pos(right),
        }
        let report = self.report.as_ref();
        window
            .open(open)
            .default_size([width, height])
            // Below the top bar: enlarged or dragged, it never covers the menus.
            .constrain_to(cx.view.area)
            .resizable(true)
            .collapsible(true)
            .show(ctx, |ui| {
                // Up and down only: long equations wrap at the window's width instead of
                // widening it over the view or running out of sight.
                egui::ScrollArea::vertical()
                    .auto_shrink([false, true])
                    .show(ui, |ui| contents(ui, report));
            });
        None
    }
}

fn contents(ui: &mut Ui, report: Option<&PixelReport>) {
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
    value_grid(ui, "inspector_vectors").show(ui, |ui| {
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
        "{} evaluates {}. Each light adds ambient + diffuse + specular, each the product of \
         its factors: f (intensity, attenuation, spot cone), V (shadow visibility, 0..1) and, with \
         ambient occlusion on, AO. L is the unit vector to the light, R = reflect(−L, N), \
         H = normalize(L + V).",
        i.model.label(),
        i.model.spec().evaluation.place()
    ));
    let shares = pixel_report::shares(report);
    if shares.is_empty() {
        ui.label("No light is on: every term is 0.");
    }
    for share in &shares {
        light_breakdown::light_ui(ui, report, share);
    }
    ui.separator();
    value_grid(ui, "inspector_terms").show(ui, |ui| {
        let mut row = |name: &str, value: String| value_row(ui, name, value);
        let sum = |term: fn(&LightingTerms) -> Vec3| {
            let parts: Vec<String> = shares.iter().map(|s| rgb(term(&s.terms))).collect();
            if parts.len() > 1 {
                format!("{}\n= {}", parts.join("\n+ "), rgb(term(&i.terms)))
            } else {
                rgb(term(&i.terms))
            }
        };
        row("ambient, all lights", sum(|t| t.ambient));
        row("diffuse, all lights", sum(|t| t.diffuse));
        row("specular, all lights", sum(|t| t.specular));
        // The environment's light, by Monte Carlo as the reference has it (its parts are
        // explained below, beside the split sum the GPU draws).
        if report.scene.settings.environment.is_on() {
            row("environment diffuse (MC)", rgb(i.terms.env_diffuse));
            row("environment specular (MC)", rgb(i.terms.env_specular));
        }
        row("total (CPU)", rgb(i.terms.total()));
    });
    light_breakdown::pixel_ui(ui, report);
    inspector_environment::environment_ui(ui, report);
    ui.separator();
    egui::CollapsingHeader::new("the whole equation, site by site")
        .default_open(false)
        .show(ui, |ui| {
            // Wrapped at the window's width: a line longer than it goes on below, in sight.
            ui.add(egui::Label::new(egui::RichText::new(&i.equation).monospace()).wrap());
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
