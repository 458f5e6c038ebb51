use egui::Ui;
use glam::Vec3;

use crate::app::placement;
use crate::app::state::AppState;
use crate::app::window::{AppContext, AppRequest, Section};
use crate::scene::{Light, LightKind};

mod colour;

use colour::light_colour;

/// The selected light's section.
pub struct LightSection;

impl Section for LightSection {
    fn key(&self) -> &'static str {
        "light_section"
    }

    /// "Light 2 · spot": which light it edits.
    fn title(&self, state: &AppState) -> String {
        match state.scene.lights.get(state.selected_light) {
            Some(l) => format!("Light {} · {}", state.selected_light + 1, l.kind.label()),
            None => "Light".to_owned(),
        }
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
    let output = state.scene.settings.output;
    let target = state
        .scene
        .objects
        .get(state.selected_object)
        .map(|o| (o.name.clone(), o.transform.translation));
    let aim = placement::focus_point(&state.scene, Some(state.selected_object));
    let (orbit, speed) = (&mut state.orbit_light, &mut state.orbit_speed);
    let Some(light) = state.scene.lights.get_mut(state.selected_light) else {
        ui.label("The scene has no light.");
        return;
    };
    ui.horizontal(|ui| {
        ui.checkbox(&mut light.enabled, "on").on_hover_text(
            "Switch the light on or off. Off, it adds nothing: no ambient, diffuse or specular.",
        );
        ui.separator();
        for kind in LightKind::ALL {
            let picked = ui
                .selectable_value(&mut light.kind, kind, kind.label())
                .on_hover_text(kind_tip(kind));
            // A light that starts to shine one way shines at what is in view, not wherever
            // its old direction pointed.
            if picked.changed() {
                placement::aim_at(light, aim);
            }
        }
    });
    intensity(ui, light);
    light_colour(
        ui,
        "ambient La",
        &mut light.ambient,
        output,
        "La: light that reaches every surface, whatever its direction. ambient = factor × Ka × La \
         (factor: intensity × attenuation × spot cone; intensity alone for a directional light).",
    );
    light_colour(
        ui,
        "diffuse Ld",
        &mut light.diffuse,
        output,
        "Ld: light scattered evenly in all directions. diffuse = factor × max(N·L, 0) × Kd × Ld.",
    );
    light_colour(
        ui,
        "specular Ls",
        &mut light.specular,
        output,
        "Ls: colour of the light's highlights. specular = factor × lobe × Ks × Ls.",
    );
    // A directional light has no position (it is infinitely far away): only its marker has
    // one, and the gizmo moves that.
    if light.kind.has_position() {
        for (i, axis) in ["X", "Y", "Z"].into_iter().enumerate() {
            ui.add(
                egui::Slider::new(&mut light.position[i], -10.0..=10.0)
                    // A position beyond ±10 in a file stays until the user moves the slider.
                    .clamping(egui::SliderClamping::Edits)
                    .text(format!("position {axis}"))
                    .suffix(" units"),
            )
            .on_hover_text(
                "Where the light is; L points from the surface to here, and d (for \
                 attenuation) is the distance to here.",
            );
        }
    }
    if light.kind.has_direction() {
        direction(ui, light, target);
    }
    if light.kind.has_position() {
        attenuation(ui, light);
    }
    if light.kind == LightKind::Spot {
        cone(ui, light);
    }
    ui.checkbox(&mut light.casts_shadows, "casts shadows")
        .on_hover_text(CASTS_TIP);
    ui.horizontal(|ui| {
        ui.checkbox(orbit, "orbit the light")
            .on_hover_text("Turn the light about the vertical axis through the selected object, so highlights move by themselves.");
        ui.add_enabled(*orbit, egui::DragValue::new(speed).range(-360.0..=360.0).clamp_existing_to_range(false).suffix(" °/s"))
            .on_hover_text("Orbit speed in degrees per second.");
    });
}

const INTENSITY_TIP: &str = "I: scales the light's ambient, diffuse and specular colours \
alike (it is a factor of f). Above 1 is normal: the scene keeps linear radiance above 1, and the \
Tone section's exposure and operator decide how it is shown (clip, today's look, clips it).";

/// The light's intensity I: a multiplier of all three colours, kept above 1.
fn intensity(ui: &mut Ui, light: &mut Light) {
    ui.horizontal(|ui| {
        let field = ui
            .add(
                egui::DragValue::new(&mut light.intensity)
                    .range(crate::scene::INTENSITY_RANGE)
                    // A file's value outside the range is shown and kept; the check refuses it.
                    .clamp_existing_to_range(false)
                    .speed(0.01)
                    .max_decimals(3)
                    .prefix("× "),
            )
            .on_hover_text(INTENSITY_TIP);
        crate::app::widgets::name_for_screen_readers(ui, &field, "light intensity");
        ui.label("intensity I").on_hover_text(INTENSITY_TIP);
    });
}

const CASTS_TIP: &str = "With shadows on (the Shadows section), objects between this light and a \
surface block its diffuse and specular light there; its ambient light still arrives. Off: this \
light renders no shadow map and reaches everything that faces it.";

fn kind_tip(kind: LightKind) -> &'static str {
    match kind {
        LightKind::Point => {
            "Point light: shines every way from its position. L = normalize(position − p); \
             factor = intensity × attenuation."
        }
        LightKind::Directional => {
            "Directional light: infinitely far away, like the sun. L = −direction everywhere; \
             factor = intensity (no attenuation)."
        }
        LightKind::Spot => {
            "Spot light: a point light limited to a cone around its direction. factor = \
             intensity × attenuation × spot cone."
        }
    }
}

fn direction(ui: &mut Ui, light: &mut Light, target: Option<(String, Vec3)>) {
    let tip = if light.kind == LightKind::Spot {
        "The spot's axis, the way it shines (normalised before use). θ, the angle between this \
         and the ray from the light to the surface, decides the cone term."
    } else {
        "The way the light shines (normalised before use): L = −direction at every surface."
    };
    // The sliders show the unit vector, so a longer vector in a file is not clamped to ±1
    // just by being shown; the edited vector is stored as it is (it is normalised before use).
    let mut unit = light.unit_direction();
    let mut changed = false;
    for (i, axis) in ["X", "Y", "Z"].into_iter().enumerate() {
        changed |= ui
            .add(
                egui::Slider::new(&mut unit[i], -1.0..=1.0)
                    // Not rounded to the shown decimals unless moved (that rounding would
                    // count as an edit, and store it).
                    .clamping(egui::SliderClamping::Edits)
                    .text(format!("direction {axis}"))
                    .max_decimals(3),
            )
            .on_hover_text(tip)
            .changed();
    }
    // A zero vector has no direction; keep the last one.
    if changed && unit != Vec3::ZERO {
        light.direction = unit;
    }
    if let Some((name, at)) = target {
        let towards = at - light.position;
        let button = ui.add_enabled(towards != Vec3::ZERO, egui::Button::new("aim at object"));
        if button
            .on_hover_text(format!(
                "Point the direction from the light's position at {name}'s centre."
            ))
            .clicked()
        {
            light.direction = towards.normalize();
        }
    }
}

const ATTENUATION_TIP: &str = "Dimming with distance d to the light (units): factor = 1 / (kc + \
kl·d + kq·d²), as OpenGL's GL_*_ATTENUATION. It scales ambient, diffuse and specular, as in \
OpenGL. (1, 0, 0) does not dim.";

fn attenuation(ui: &mut Ui, light: &mut Light) {
    let before = light.attenuation;
    let a = &mut light.attenuation;
    ui.label("attenuation 1 / (kc + kl·d + kq·d²)")
        .on_hover_text(ATTENUATION_TIP);
    ui.horizontal(|ui| {
        for (value, prefix, suffix, tip) in [
            (
                &mut a.constant,
                "kc ",
                "",
                "kc, constant: the factor at distance 0 is 1 / kc.",
            ),
            (
                &mut a.linear,
                "kl ",
                " /unit",
                "kl, linear: adds kl·d to the divisor; d in units.",
            ),
            (
                &mut a.quadratic,
                "kq ",
                " /unit²",
                "kq, quadratic: adds kq·d² to the divisor (the physical inverse-square law).",
            ),
        ] {
            ui.add(
                egui::DragValue::new(value)
                    .range(0.0..=100.0)
                    .clamp_existing_to_range(false)
                    .speed(0.005)
                    .max_decimals(4)
                    .prefix(prefix)
                    .suffix(suffix),
            )
            .on_hover_text(format!("{tip} {ATTENUATION_TIP}"));
        }
    });
    // All three zero would divide by zero; keep the last valid values.
    if a.constant == 0.0 && a.linear == 0.0 && a.quadratic == 0.0 {
        *a = before;
    }
}

const CONE_TIP: &str = "spot = clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1)^falloff, \
θ the angle from the spot's axis: 1 inside the inner cone, 0 outside the outer one.";

fn cone(ui: &mut Ui, light: &mut Light) {
    let inner = ui
        .add(
            egui::Slider::new(&mut light.inner_cone, 0.0..=90.0)
                .clamping(egui::SliderClamping::Edits)
                .text("inner cone")
                .suffix("°"),
        )
        .on_hover_text(format!(
            "Half-angle of the cone at full intensity (≤ outer). {CONE_TIP}"
        ));
    if inner.changed() && light.inner_cone > light.outer_cone {
        light.outer_cone = light.inner_cone;
    }
    let outer = ui
        .add(
            egui::Slider::new(&mut light.outer_cone, 0.0..=90.0)
                .clamping(egui::SliderClamping::Edits)
                .text("outer cone")
                .suffix("°"),
        )
        .on_hover_text(format!(
            "Half-angle beyond which the spot gives no light (≥ inner). {CONE_TIP}"
        ));
    if outer.changed() && light.outer_cone < light.inner_cone {
        light.inner_cone = light.outer_cone;
    }
    ui.add(
        egui::Slider::new(&mut light.falloff, 0.0..=8.0)
            .clamping(egui::SliderClamping::Edits)
            .text("falloff exponent")
            .max_decimals(2),
    )
    .on_hover_text(format!(
        "The exponent: 1 fades linearly in cos θ between the cones; more keeps the light nearer \
         the inner cone; 0 gives a hard edge at the outer cone. {CONE_TIP}"
    ));
}
