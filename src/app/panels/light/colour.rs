//! A light's colour as a 0–1 colour times an intensity. A light may be brighter than 1 (the
//! Cornell box's lamp has diffuse (7.39, 5.21, 1.74)); the fields show it as its colour, the
//! value over its largest channel, and that channel as the intensity. Only the panel splits
//! it: the scene keeps the plain product.

use egui::Ui;
use glam::Vec3;

use crate::app::widgets;
use crate::scene::OutputMode;

/// Larger than any lamp needs; only a typed or dragged intensity is held to it.
const MAX_INTENSITY: f32 = 1000.0;

const INTENSITY_TIP: &str = "Intensity: the colour is multiplied by this. Above 1 is a light \
brighter than white (the value stored is colour × intensity).";

/// A light colour split into a 0–1 colour and a multiplier.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Split {
    pub colour: Vec3,
    pub intensity: f32,
}

impl Split {
    /// The colour over its largest channel, and that channel; black is white at intensity 0,
    /// so raising the intensity of a black light gives white.
    pub fn of(value: Vec3) -> Self {
        let intensity = value.max_element();
        if intensity > 0.0 {
            Self {
                colour: value / intensity,
                intensity,
            }
        } else {
            Self {
                colour: Vec3::ONE,
                intensity: 0.0,
            }
        }
    }

    /// What the scene stores.
    pub fn value(self) -> Vec3 {
        self.colour * self.intensity
    }
}

/// The colour's swatch and fields, then its intensity. Writes `value` only when the user
/// edits one of them, so a file's value is shown and kept.
pub fn light_colour(
    ui: &mut Ui,
    label: &str,
    value: &mut Vec3,
    output: OutputMode,
    tip: &str,
) -> bool {
    // The split the user last edited, while the value is still its product: without it, a
    // colour dragged below another channel would renormalise under the pointer, and a colour
    // chosen at intensity 0 would be lost (black has no colour).
    let id = ui.make_persistent_id(("light colour", label));
    let mut split = ui
        .data(|d| d.get_temp::<Split>(id))
        .filter(|s| s.value() == *value)
        .unwrap_or_else(|| Split::of(*value));
    let changed = ui
        .horizontal(|ui| {
            // The intensity must fit in the width a material's colour takes, or the side
            // panel grows: closer spacing, three decimals (enough for a hue), no R G B
            // prefixes (the tip names them).
            ui.spacing_mut().item_spacing.x = 4.0;
            let look = widgets::ColourLook {
                brightness: split.intensity,
                decimals: 3,
                channel_prefixes: false,
            };
            let tip = format!("{tip} The three numbers: R, G, B of the colour (0–1).");
            let colour = widgets::colour_parts(ui, label, &mut split.colour, look, output, &tip);
            let field = ui
                .add(
                    egui::DragValue::new(&mut split.intensity)
                        .range(0.0..=MAX_INTENSITY)
                        .clamp_existing_to_range(false)
                        .speed(0.01)
                        .max_decimals(3)
                        .prefix("× "),
                )
                .on_hover_text(INTENSITY_TIP);
            widgets::name_for_screen_readers(ui, &field, &format!("{label} intensity"));
            colour | field.changed()
        })
        .inner;
    if changed {
        *value = split.value();
    }
    ui.data_mut(|d| d.insert_temp(id, split));
    changed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bright_colour_is_its_hue_times_its_largest_channel() {
        let split = Split::of(Vec3::new(7.39, 5.21, 1.74));
        assert_eq!(split.intensity, 7.39);
        assert_eq!(split.colour.x, 1.0);
        assert!((split.colour.y - 5.21 / 7.39).abs() < 1e-6);
        assert!(
            (split.value() - Vec3::new(7.39, 5.21, 1.74))
                .abs()
                .max_element()
                < 1e-5
        );
    }

    #[test]
    fn black_is_white_at_intensity_zero() {
        let split = Split::of(Vec3::ZERO);
        assert_eq!((split.colour, split.intensity), (Vec3::ONE, 0.0));
        assert_eq!(split.value(), Vec3::ZERO);
        let dim = Split::of(Vec3::new(0.5, 0.25, 0.0));
        assert_eq!((dim.colour, dim.intensity), (Vec3::new(1.0, 0.5, 0.0), 0.5));
    }
}
