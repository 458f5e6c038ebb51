use egui::Ui;

use crate::app::state::AppState;
use crate::app::widgets;

pub fn ui(ui: &mut Ui, state: &mut AppState) {
    let output = state.scene.settings.output;
    let (orbit, speed) = (&mut state.orbit_light, &mut state.orbit_speed);
    let Some(light) = state.scene.lights.get_mut(state.selected_light) else {
        ui.label("The scene has no light.");
        return;
    };
    widgets::colour(
        ui,
        "ambient La",
        &mut light.ambient,
        output,
        "La: light that reaches every surface, whatever its direction. ambient = Ka × La.",
    );
    widgets::colour(
        ui,
        "diffuse Ld",
        &mut light.diffuse,
        output,
        "Ld: light scattered evenly in all directions. diffuse = max(N·L, 0) × Kd × Ld.",
    );
    widgets::colour(
        ui,
        "specular Ls",
        &mut light.specular,
        output,
        "Ls: colour of the light's highlights. specular = lobe × Ks × Ls.",
    );
    for (i, axis) in ["X", "Y", "Z"].into_iter().enumerate() {
        ui.add(
            egui::Slider::new(&mut light.position[i], -10.0..=10.0)
                .text(format!("position {axis}"))
                .suffix(" units"),
        )
        .on_hover_text("Where the point light is; L points from the surface to here.");
    }
    ui.horizontal(|ui| {
        ui.checkbox(orbit, "orbit the light")
            .on_hover_text("Turn the light about the vertical axis through the selected object, so highlights move by themselves.");
        ui.add_enabled(*orbit, egui::DragValue::new(speed).range(-360.0..=360.0).suffix(" °/s"))
            .on_hover_text("Orbit speed in degrees per second.");
    });
}
