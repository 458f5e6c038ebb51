use egui::Ui;

use crate::app::state::AppState;
use crate::scene::{BlinnFactor, OutputMode};
use crate::shading::ShadingModel;

pub fn ui(ui: &mut Ui, state: &mut AppState) {
    let settings = &mut state.scene.settings;
    for (i, model) in ShadingModel::ALL.into_iter().enumerate() {
        ui.horizontal(|ui| {
            ui.radio_value(&mut settings.model, model, model.label())
                .on_hover_text(format!("{} (key {})", model.summary(), i + 1));
            if model == ShadingModel::BlinnPhong {
                ui.label("k").on_hover_text(BLINN_TIP);
                for k in BlinnFactor::ALL {
                    ui.selectable_value(&mut settings.blinn_factor, k, format!("{}", k.value()))
                        .on_hover_text(BLINN_TIP);
                }
            }
        });
    }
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
    ui.checkbox(&mut settings.show_light_markers, "show lights")
        .on_hover_text("Draw each light as a small unlit cube in its diffuse colour.");
}

const BLINN_TIP: &str = "Blinn-Phong's exponent is shininess × k. k = 4 matches Phong's highlight \
size (N·H's angle is about half of R·V's); k = 2 is what the thesis used; k = 1 is OpenGL's fixed \
function, with wider highlights.";

const OUTPUT_TIP: &str = "How a shaded colour becomes a pixel value.";
