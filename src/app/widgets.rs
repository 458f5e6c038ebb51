//! Small editors shared by the panels. Each returns whether it changed the value.

use egui::Ui;
use glam::Vec3;

use crate::scene::OutputMode;

/// A colour: a picker swatch plus numeric R, G, B fields (0..1).
///
/// The swatch shows the colour as the renderer will: in display mode the numbers are display
/// values (egui's sRGB swatch); in linear mode they are linear (egui's linear swatch).
pub fn colour(ui: &mut Ui, label: &str, value: &mut Vec3, output: OutputMode, tip: &str) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label(label).on_hover_text(tip);
        changed |= swatch(ui, value, output).on_hover_text(tip).changed();
        for (i, channel) in ["R", "G", "B"].into_iter().enumerate() {
            changed |= ui
                .add(
                    egui::DragValue::new(&mut value[i])
                        .range(0.0..=1.0)
                        .speed(0.005)
                        .max_decimals(4)
                        .prefix(format!("{channel} ")),
                )
                .on_hover_text(tip)
                .changed();
        }
    });
    changed
}

fn swatch(ui: &mut Ui, value: &mut Vec3, output: OutputMode) -> egui::Response {
    match output {
        OutputMode::Linear => {
            let mut rgb = value.to_array();
            let response = ui.color_edit_button_rgb(&mut rgb);
            if response.changed() {
                *value = Vec3::from_array(rgb);
            }
            response
        }
        OutputMode::Display => {
            let to_byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
            let mut rgb = [to_byte(value.x), to_byte(value.y), to_byte(value.z)];
            let response = ui.color_edit_button_srgb(&mut rgb);
            if response.changed() {
                *value = Vec3::new(rgb[0] as f32, rgb[1] as f32, rgb[2] as f32) / 255.0;
            }
            response
        }
    }
}

/// Three numeric fields for a vector, with a unit suffix.
pub fn vector(
    ui: &mut Ui,
    label: &str,
    value: &mut Vec3,
    speed: f32,
    suffix: &str,
    tip: &str,
) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label(label).on_hover_text(tip);
        for (i, axis) in ["X", "Y", "Z"].into_iter().enumerate() {
            changed |= ui
                .add(
                    egui::DragValue::new(&mut value[i])
                        .speed(speed)
                        .max_decimals(3)
                        .prefix(format!("{axis} "))
                        .suffix(suffix),
                )
                .on_hover_text(tip)
                .changed();
        }
    });
    changed
}
