//! The shading panel: the model table as radio buttons, the active model's parameters, the
//! term view and the output settings.

use egui::Ui;

use crate::app::input::MODEL_KEY_COUNT;
use crate::app::state::AppState;
use crate::app::window::{AppContext, AppRequest, Section};
use crate::scene::{BlinnFactor, OutputMode, ROUGHNESS_RANGE, RenderSettings, TOON_BANDS};
use crate::shading::lobes::ggx_alpha;
use crate::shading::{Parameter, ShadingModel, TermView};

pub struct ShadingSection;

impl Section for ShadingSection {
    fn key(&self) -> &'static str {
        "Shading model"
    }

    fn open_at_first(&self) -> bool {
        true
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        contents(ui, cx.state);
        None
    }
}

fn contents(ui: &mut Ui, state: &mut AppState) {
    // The selected object's shininess, for the roughness the slider starts from.
    let shininess = state.object_mut().map(|o| o.material.shininess);
    let settings = &mut state.scene.settings;
    for (i, model) in ShadingModel::ALL.into_iter().enumerate() {
        let key = if i < MODEL_KEY_COUNT {
            format!(" (key {})", i + 1)
        } else {
            String::new()
        };
        ui.radio_value(&mut settings.model, model, model.label())
            .on_hover_text(format!(
                "{}{key}\n{}",
                model.summary(),
                model.spec().composition()
            ));
    }
    let spec = settings.model.spec();
    ui.group(|ui| {
        ui.label(format!("{}: {}", spec.label, spec.composition()))
            .on_hover_text(
                "What the model is made of: a lobe, a diffuse form and where it is evaluated.",
            );
        let parameters = spec.parameters();
        if parameters.is_empty() {
            ui.weak("No settings of its own besides the material.");
        }
        for parameter in parameters {
            parameter_widget(ui, parameter, settings, shininess);
        }
    });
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

/// One parameter's widget, from its definition in `shading::parameter`.
fn parameter_widget(
    ui: &mut Ui,
    parameter: Parameter,
    settings: &mut RenderSettings,
    shininess: Option<f32>,
) {
    let tip = parameter.tip();
    match parameter {
        Parameter::BlinnFactor => {
            ui.horizontal(|ui| {
                ui.label(parameter.label()).on_hover_text(tip);
                for k in BlinnFactor::ALL {
                    ui.selectable_value(&mut settings.blinn_factor, k, format!("{}", k.value()))
                        .on_hover_text(tip);
                }
            });
        }
        Parameter::EnergyNormalised => {
            ui.checkbox(&mut settings.energy_normalised, parameter.label())
                .on_hover_text(tip);
        }
        Parameter::Roughness => roughness(ui, settings, shininess),
        Parameter::ToonBands => {
            ui.add(
                egui::Slider::new(&mut settings.toon_bands, TOON_BANDS)
                    .clamping(egui::SliderClamping::Edits)
                    .text(parameter.label()),
            )
            .on_hover_text(tip);
        }
    }
}

/// The GGX α: from each material's shininess, or one value for all.
fn roughness(ui: &mut Ui, settings: &mut RenderSettings, shininess: Option<f32>) {
    let tip = Parameter::Roughness.tip();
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
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text(Parameter::Roughness.label())
                    .max_decimals(3),
            )
            .on_hover_text(tip)
            .on_disabled_hover_text(tip);
        // The disabled slider only shows the derived α (egui may round the shown copy).
        if slider.changed() && !from_shininess {
            settings.roughness = Some(alpha);
        }
    });
}

const FROM_SHININESS_TIP: &str = "Take α from each material's shininess n: α = sqrt(2/(n + 2)), \
the Beckmann roughness whose highlight matches Blinn-Phong's (N·H)^n. Untick to set one α for all.";

const OUTPUT_TIP: &str = "How a shaded colour becomes a pixel value.";
