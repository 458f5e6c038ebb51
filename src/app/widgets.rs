//! Small editors shared by the panels. Each returns whether it changed the value (or its
//! response, which says so).

use egui::Ui;
use glam::Vec3;

use crate::app::open_windows::{OpenWindows, WindowId};
use crate::scene::OutputMode;
use crate::shading::encode_output;

/// A toggle button that opens and closes a window.
pub fn window_toggle(
    ui: &mut Ui,
    windows: &mut OpenWindows,
    id: WindowId,
    text: &str,
) -> egui::Response {
    let mut open = windows.is_open(id);
    let response = ui.toggle_value(&mut open, text);
    windows.set(id, open);
    response
}

/// A colour: a swatch plus numeric R, G, B fields (0..1).
///
/// The swatch shows the colour as the renderer will: in display mode the numbers are display
/// values, in linear mode linear ones, encoded to sRGB for the swatch.
pub fn colour(ui: &mut Ui, label: &str, value: &mut Vec3, output: OutputMode, tip: &str) -> bool {
    ui.horizontal(|ui| colour_parts(ui, label, value, ColourLook::PLAIN, output, tip))
        .inner
}

/// How [`colour_parts`] shows a colour.
#[derive(Clone, Copy, Debug)]
pub struct ColourLook {
    /// The swatch shows the colour times this, at most 1 (a light's colour as its intensity
    /// makes it look, up to full).
    pub brightness: f32,
    /// The fields' decimals, at most.
    pub decimals: usize,
    /// "R 0.5" rather than "0.5" (a light's row leaves them out to make room for its
    /// intensity; screen readers hear the channel either way).
    pub channel_prefixes: bool,
}

impl ColourLook {
    /// A material's colour.
    pub const PLAIN: Self = Self {
        brightness: 1.0,
        decimals: 4,
        channel_prefixes: true,
    };
}

/// [`colour`]'s label, swatch and fields, laid out in the caller's row (the light's colour
/// adds its intensity after them). A value outside 0..1 from a file is shown and kept as it
/// is; only what the user drags or types is limited to 0..1.
pub fn colour_parts(
    ui: &mut Ui,
    label: &str,
    value: &mut Vec3,
    look: ColourLook,
    output: OutputMode,
    tip: &str,
) -> bool {
    let mut changed = false;
    ui.label(label).on_hover_text(tip);
    changed |= swatch(ui, label, value, look.brightness.min(1.0), output)
        .on_hover_text(tip)
        .changed();
    for (i, channel) in ["R", "G", "B"].into_iter().enumerate() {
        let mut field = egui::DragValue::new(&mut value[i])
            .range(0.0..=1.0)
            .clamp_existing_to_range(false)
            .speed(0.005)
            .max_decimals(look.decimals);
        if look.channel_prefixes {
            field = field.prefix(format!("{channel} "));
        }
        let field = ui.add(field).on_hover_text(tip);
        name_for_screen_readers(ui, &field, &format!("{label} {channel}"));
        changed |= field.changed();
    }
    changed
}

/// Names a field "diffuse Kd R" for screen readers (and tests), where egui would name it by
/// its prefix alone, the same "R" in every row.
pub fn name_for_screen_readers(ui: &Ui, response: &egui::Response, name: &str) {
    ui.ctx()
        .accesskit_node_builder(response.id, |node| node.set_label(name));
}

/// A swatch of the colour as the renderer shows it; a click opens sliders for R, G and B in
/// the same 0–1 numbers as the fields beside it. (egui's own picker shows 0–255 bytes and
/// glyphs the bundled fonts lack, so it is not used.)
fn swatch(
    ui: &mut Ui,
    label: &str,
    value: &mut Vec3,
    brightness: f32,
    output: OutputMode,
) -> egui::Response {
    let shown = encode_output(*value * brightness, output);
    let byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    let colour = egui::Color32::from_rgb(byte(shown.x), byte(shown.y), byte(shown.z));
    let size = ui.spacing().interact_size;
    let (rect, mut response) = ui.allocate_exact_size(size, egui::Sense::click());
    response.widget_info(|| {
        egui::WidgetInfo::labeled(
            egui::accesskit::Role::ColorWell,
            true,
            format!("{label} colour"),
        )
    });
    if ui.is_rect_visible(rect) {
        let visuals = ui.style().interact(&response);
        ui.painter().rect_filled(rect, 2.0, colour);
        ui.painter()
            .rect_stroke(rect, 2.0, visuals.bg_stroke, egui::StrokeKind::Inside);
    }
    let popup = egui::Popup::menu(&response)
        .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside)
        .show(|ui| {
            let mut changed = false;
            ui.label(match output {
                OutputMode::Display => "Display values, 0 to 1",
                OutputMode::Linear => "Linear values, 0 to 1",
            });
            for (i, channel) in ["R", "G", "B"].into_iter().enumerate() {
                changed |= ui
                    .add(
                        egui::Slider::new(&mut value[i], 0.0..=1.0)
                            // The file's value stays until the user moves the slider.
                            .clamping(egui::SliderClamping::Edits)
                            .text(channel)
                            .fixed_decimals(3),
                    )
                    .changed();
            }
            changed
        });
    if popup.is_some_and(|p| p.inner) {
        response.mark_changed();
    }
    response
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
