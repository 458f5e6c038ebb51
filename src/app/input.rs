//! Keyboard and mouse bindings. Keys act only while no text field has focus, and camera keys
//! only while the pointer is over the viewport or the viewport was the last thing clicked.

use egui::{Key, Modifiers, PointerButton};
use glam::Vec2;

use super::camera_control::{CameraMode, FlyInput};
use crate::shading::ShadingModel;

/// The camera's bindings: (keys, what they do).
const CAMERA_BINDINGS: &[(&str, &str)] = &[
    (
        "W / A / S / D",
        "fly forward / left / back / right (fly camera)",
    ),
    ("Space or E / Shift or Q", "fly up / down"),
    ("Right mouse drag", "look around (fly camera)"),
    (
        "Left mouse drag",
        "orbit around the selected object (orbit camera)",
    ),
    (
        "Scroll wheel",
        "zoom: field of view (fly) or distance (orbit)",
    ),
    ("O", "switch between fly and orbit camera"),
    ("R", "reset the camera"),
];

/// The bindings after the number keys.
const OTHER_BINDINGS: &[(&str, &str)] = &[
    (
        "Left click",
        "select the object or lamp under the pointer (inspect mode: inspect the pixel)",
    ),
    (
        "Drag a gizmo handle",
        "move / rotate / scale the selection along that axis",
    ),
    ("Drag the split line", "move the divider of the split view"),
    (
        "Esc",
        "leave the text field you are typing in: the keys go back to the view",
    ),
    ("Ctrl+O / Ctrl+S", "open / save a scene file"),
    ("Ctrl+Z / Ctrl+Shift+Z", "undo / redo a parameter edit"),
    ("F1", "this help"),
];

/// Every binding, for the help window: (keys, what they do). The number keys' line is made
/// from the models there are, so it cannot go stale when one is added.
pub fn bindings() -> Vec<(String, String)> {
    let models: Vec<&str> = ShadingModel::ALL
        .iter()
        .take(MODEL_KEY_COUNT)
        .map(|m| m.label())
        .collect();
    let owned = |&(keys, action): &(&str, &str)| (keys.to_owned(), action.to_owned());
    CAMERA_BINDINGS
        .iter()
        .map(owned)
        .chain(std::iter::once((
            format!("1 … {}", models.len()),
            models.join(" / "),
        )))
        .chain(OTHER_BINDINGS.iter().map(owned))
        .collect()
}

/// What the user asked for this frame, read from egui's input.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameInput {
    pub fly: FlyInput,
    /// Left-drag in pixels (orbit camera).
    pub orbit_drag: Vec2,
    /// Model chosen with a number key, 0-based.
    pub model_key: Option<usize>,
    pub reset_camera: bool,
    pub toggle_camera_mode: bool,
    pub undo: bool,
    pub redo: bool,
    pub toggle_help: bool,
    /// Camera keys are held: keep repainting.
    pub moving: bool,
}

/// How many models have a number key: 1 … 9.
pub const MODEL_KEY_COUNT: usize = MODEL_KEYS.len();

const MODEL_KEYS: [Key; 9] = [
    Key::Num1,
    Key::Num2,
    Key::Num3,
    Key::Num4,
    Key::Num5,
    Key::Num6,
    Key::Num7,
    Key::Num8,
    Key::Num9,
];

/// Reads the bindings. `viewport` is the viewport's response (hover and drags);
/// `last_clicked` says the viewport was the last thing clicked, so its keys stay with it while
/// the pointer is elsewhere.
pub fn read(
    ctx: &egui::Context,
    viewport: &egui::Response,
    last_clicked: bool,
    mode: CameraMode,
) -> FrameInput {
    let mut out = FrameInput::default();
    // Only a text field takes the keys: a focused button or slider does not type letters, and
    // egui's "wants keyboard input" (any focused widget) once turned the view's keys off after
    // a click in it.
    let typing = ctx.text_edit_focused();
    let over_viewport = viewport.hovered() || last_clicked || viewport.dragged();
    ctx.input(|i| {
        if !typing {
            out.undo = i.modifiers.matches_exact(Modifiers::COMMAND) && i.key_pressed(Key::Z);
            out.redo = (i
                .modifiers
                .matches_exact(Modifiers::COMMAND | Modifiers::SHIFT)
                && i.key_pressed(Key::Z))
                || (i.modifiers.matches_exact(Modifiers::COMMAND) && i.key_pressed(Key::Y));
            out.toggle_help = i.key_pressed(Key::F1);
            if i.modifiers.is_none() {
                out.model_key = MODEL_KEYS.iter().position(|k| i.key_pressed(*k));
            }
        }
        if typing || !over_viewport {
            return;
        }
        let no_command = !i.modifiers.command;
        let axis = |plus: Key, minus: Key| {
            f32::from(u8::from(i.key_down(plus))) - f32::from(u8::from(i.key_down(minus)))
        };
        if no_command {
            out.fly.forward = axis(Key::W, Key::S);
            out.fly.right = axis(Key::D, Key::A);
            let up = i.key_down(Key::Space) || i.key_down(Key::E);
            let down = i.modifiers.shift || i.key_down(Key::Q);
            out.fly.up = f32::from(u8::from(up)) - f32::from(u8::from(down));
            out.reset_camera = i.key_pressed(Key::R);
            out.toggle_camera_mode = i.key_pressed(Key::O);
        }
        out.moving = out.fly.forward != 0.0 || out.fly.right != 0.0 || out.fly.up != 0.0;
        if viewport.hovered() {
            out.fly.zoom = i.smooth_scroll_delta.y / 50.0;
        }
    });
    let drag = Vec2::new(viewport.drag_delta().x, viewport.drag_delta().y);
    match mode {
        CameraMode::Fly if viewport.dragged_by(PointerButton::Secondary) => out.fly.look = drag,
        CameraMode::Orbit if viewport.dragged_by(PointerButton::Primary) => out.orbit_drag = drag,
        _ => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_number_keys_line_names_every_model_in_key_order() {
        let bindings = bindings();
        let (keys, models) = bindings
            .iter()
            .find(|(keys, _)| keys.starts_with("1 … "))
            .expect("a number keys line");
        let count = ShadingModel::ALL.len().min(MODEL_KEY_COUNT);
        assert_eq!(*keys, format!("1 … {count}"));
        let names: Vec<&str> = models.split(" / ").collect();
        let expected: Vec<&str> = ShadingModel::ALL[..count]
            .iter()
            .map(|m| m.label())
            .collect();
        assert_eq!(names, expected);
        // Every fixed binding is there too, once.
        assert_eq!(
            bindings.len(),
            CAMERA_BINDINGS.len() + 1 + OTHER_BINDINGS.len()
        );
    }
}
