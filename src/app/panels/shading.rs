use egui::Ui;

use crate::app::state::AppState;
use crate::scene::{BlinnFactor, OutputMode, RenderSettings};
use crate::shading::cook_torrance::{ROUGHNESS_RANGE, ggx_alpha};
use crate::shading::toon::TOON_BANDS;
use crate::shading::{ShadingModel, TermView};

pub fn ui(ui: &mut Ui, state: &mut AppState) {
    // The selected object's shininess, for the roughness the slider starts from.
    let shininess = state.object_mut().map(|o| o.material.shininess);
    let settings = &mut state.scene.settings;
    for (i, model) in ShadingModel::ALL.into_iter().enumerate() {
        ui.horizontal(|ui| {
            let key = if i < 9 {
                format!(" (key {})", i + 1)
            } else {
                String::new()
            };
            ui.radio_value(&mut settings.model, model, model.label())
                .on_hover_text(format!("{}{key}", model.summary()));
            match model {
                ShadingModel::BlinnPhong => {
                    ui.label("k").on_hover_text(BLINN_TIP);
                    for k in BlinnFactor::ALL {
                        ui.selectable_value(
                            &mut settings.blinn_factor,
                            k,
                            format!("{}", k.value()),
                        )
                        .on_hover_text(BLINN_TIP);
                    }
                }
                ShadingModel::Toon => {
                    ui.add(egui::Slider::new(&mut settings.toon_bands, TOON_BANDS).text("bands"))
                        .on_hover_text(BANDS_TIP);
                }
                _ => {}
            }
        });
        if model == ShadingModel::CookTorrance {
            ui.indent("roughness", |ui| roughness(ui, settings, shininess));
        }
    }
    ui.checkbox(&mut settings.energy_normalised, "energy-normalised")
        .on_hover_text(ENERGY_TIP);
    ui.separator();
    ui.horizontal_wrapped(|ui| {
        ui.label("Show").on_hover_text(
            "Which part of the equation the view shows; the three terms add up to the full result.",
        );
        for term in TermView::ALL {
            ui.radio_value(&mut settings.term, term, term.label())
                .on_hover_text(term.summary());
        }
    });
    ui.separator();
    ui.label("Output").on_hover_text(OUTPUT_TIP);
    ui.horizontal(|ui| {
        ui.radio_value(&mut settings.output, OutputMode::Display, "display values")
            .on_hover_text("Write the result as it is, as fixed-function OpenGL did; the teapots.c materials were tuned for this.");
        ui.radio_value(&mut settings.output, OutputMode::Linear, "linear + sRGB")
            .on_hover_text("Treat colours as linear light and encode the result to sRGB for the display.");
    });
    ui.checkbox(&mut state.msaa, "4× MSAA").on_hover_text(
        "Antialias edges with 4 samples per pixel. Lighting is still computed once per pixel.",
    );
    ui.checkbox(&mut settings.wireframe, "wireframe")
        .on_hover_text("Draw every triangle's edges over the picture: the vertices are the only places Gouraud lights.");
    ui.checkbox(&mut settings.show_light_markers, "show lights")
        .on_hover_text("Draw each light as a small unlit cube in its diffuse colour.");
}

/// Cook–Torrance's α: from each material's shininess, or one value for all.
fn roughness(ui: &mut Ui, settings: &mut RenderSettings, shininess: Option<f32>) {
    ui.horizontal(|ui| {
        let mut from_shininess = settings.roughness.is_none();
        if ui
            .checkbox(&mut from_shininess, "α from n")
            .on_hover_text(FROM_SHININESS_TIP)
            .changed()
        {
            settings.roughness =
                (!from_shininess).then(|| ggx_alpha(None, shininess.unwrap_or(32.0)));
        }
        let shown = settings
            .roughness()
            .unwrap_or_else(|| ggx_alpha(None, shininess.unwrap_or(32.0)));
        let mut alpha = shown;
        let slider = ui
            .add_enabled(
                !from_shininess,
                egui::Slider::new(&mut alpha, ROUGHNESS_RANGE)
                    .logarithmic(true)
                    .text("roughness α")
                    .max_decimals(3),
            )
            .on_hover_text(ROUGHNESS_TIP)
            .on_disabled_hover_text(ROUGHNESS_TIP);
        // The disabled slider only shows the derived α (egui may round the shown copy).
        if slider.changed() && !from_shininess {
            settings.roughness = Some(alpha);
        }
    });
}

const BLINN_TIP: &str = "Blinn-Phong's exponent is shininess × k. k = 4 matches Phong's highlight \
size (N·H's angle is about half of R·V's); k = 2 is what the thesis used; k = 1 is OpenGL's fixed \
function, with wider highlights. Also used by Gouraud-Blinn.";

const BANDS_TIP: &str = "Toon: N·L is quantised into this many equal bands, \
min(floor(N·L·bands), bands − 1) / (bands − 1), so the diffuse term takes only that many values.";

const ROUGHNESS_TIP: &str = "Cook–Torrance's GGX α in D = α² / (π((N·H)²(α² − 1) + 1)²) and in \
Smith's G (k = α/2): small α, a small sharp highlight; α = 1, a broad dim one. Logarithmic scale.";

const FROM_SHININESS_TIP: &str = "Take α from each material's shininess n: α = sqrt(2/(n + 2)), \
the Beckmann roughness whose highlight matches Blinn-Phong's (N·H)^n. Untick to set one α for all.";

const ENERGY_TIP: &str = "Multiply the specular lobe by its normalisation, so a highlight keeps its \
total energy as the exponent changes (smaller exponent: wider and dimmer): Phong, Gouraud, Flat \
× (n + 2)/(2π); Blinn-Phong, Gouraud-Blinn × (e + 8)/(8π) with e = n·k.";

const OUTPUT_TIP: &str = "How a shaded colour becomes a pixel value.";
