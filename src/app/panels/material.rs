use egui::Ui;

use crate::app::state::{AppState, Focus};
use crate::app::widgets;
use crate::app::window::{AppContext, AppRequest, Presence, Section};
use crate::scene::{MaterialLibrary, kebab_case};

pub struct MaterialSection;

impl Section for MaterialSection {
    fn key(&self) -> &'static str {
        "Material"
    }

    fn open_at_first(&self) -> bool {
        true
    }

    /// While a lamp is selected, the object's sections would edit something other than what
    /// the view shows selected; one line stands for both this and Object.
    fn presence(&self, state: &AppState) -> Presence {
        match state.focus {
            Focus::Light => {
                Presence::Note("Material and Object: select an object (in the list or the view).")
            }
            Focus::Object => Presence::Shown,
        }
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        contents(ui, cx.state, cx.library);
        None
    }
}

fn contents(ui: &mut Ui, state: &mut AppState, library: &MaterialLibrary) {
    let output = state.scene.settings.output;
    let settings = state.scene.settings.clone();
    let Some(object) = state.object_mut() else {
        ui.label("No object selected.");
        return;
    };
    let material = &mut object.material;
    let preset = library.get(&material.name).cloned();
    egui::ComboBox::from_label("preset")
        .selected_text(material.name.clone())
        .height(400.0)
        .show_ui(ui, |ui| {
            for m in library.all() {
                if ui
                    .selectable_label(kebab_case(&m.name) == kebab_case(&material.name), &m.name)
                    .clicked()
                {
                    *material = m.clone();
                }
            }
        })
        .response
        .on_hover_text("The 24 materials of OpenGL's teapots demo (teapots.c).");
    ui.horizontal(|ui| {
        let label = ui
            .label("name")
            .on_hover_text("Name this material; a custom name detaches it from its preset.");
        ui.text_edit_singleline(&mut material.name)
            .labelled_by(label.id);
    });
    widgets::colour(
        ui,
        "ambient Ka",
        &mut material.ambient,
        output,
        "Ka: reflected share of the lights' ambient colour. ambient = Ka × La, everywhere, whatever the normal.",
    );
    widgets::colour(
        ui,
        "diffuse Kd",
        &mut material.diffuse,
        output,
        "Kd: reflected share of the lights' diffuse colour. diffuse = max(N·L, 0) × Kd × Ld.",
    );
    widgets::colour(
        ui,
        "specular Ks",
        &mut material.specular,
        output,
        "Ks: colour of the highlight. specular = lobe × Ks × Ls, only where N·L > 0.",
    );
    emission(ui, &mut material.emission);
    // The panel's width, not egui's 100 points: 1 … 1024 on a logarithmic scale needs room
    // for fine control; the number beside it drags in steps of 1% of its value.
    ui.spacing_mut().slider_width = (ui.available_width() - 150.0).max(100.0);
    let fine = (f64::from(material.shininess) * 0.01).max(0.01);
    ui.add(
        egui::Slider::new(&mut material.shininess, 1.0..=1024.0)
            .drag_value_speed(fine)
            // Only the user's edits are clamped and rounded: drawn with the default, the
            // slider would round every frame, silently changing a loaded scene (pearl's
            // 11.264 became 11.26 on the first frame, so every start "changed" the scene).
            .clamping(egui::SliderClamping::Edits)
            .logarithmic(true)
            .text("shininess n")
            .max_decimals(2),
    )
    .on_hover_text("The specular exponent n in (V·R)^n: larger n, smaller and sharper highlight. Logarithmic scale; drag the number for steps of 1%.");
    egui::CollapsingHeader::new("specular lobe")
        .default_open(false)
        .show(ui, |ui| {
            super::inspector::lobe_plot(ui, &settings, material.shininess)
        });
    let reset = ui.add_enabled(preset.is_some(), egui::Button::new("reset to preset"));
    if let Some(preset) = preset {
        if reset
            .on_hover_text(format!(
                "Restore the values of the '{}' preset.",
                preset.name
            ))
            .clicked()
        {
            *material = preset;
        }
    } else {
        reset.on_disabled_hover_text("No library material has this name.");
    }
}

const EMISSION_TIP: &str = "Light the surface gives off itself, per unit area: radiosity's \
E, not bounded by 1 (the Cornell box's lamp has 17, 12, 4). Only the radiosity solution uses \
it; the shading models light with the scene's lights.";

/// The emission colour: three numbers with no upper bound, so no 0–1 swatch.
fn emission(ui: &mut Ui, emission: &mut glam::Vec3) {
    ui.horizontal(|ui| {
        ui.label("emission E").on_hover_text(EMISSION_TIP);
        for (i, channel) in ["R", "G", "B"].into_iter().enumerate() {
            ui.add(
                egui::DragValue::new(&mut emission[i])
                    .range(0.0..=1000.0)
                    .clamp_existing_to_range(false)
                    .speed(0.05)
                    .max_decimals(3)
                    .prefix(format!("{channel} ")),
            )
            .on_hover_text(EMISSION_TIP);
        }
    });
}
