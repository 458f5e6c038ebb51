//! A small transform gizmo drawn over the viewport: three axis handles on the selected object
//! (or light). Dragging a handle translates, rotates or scales along that axis.

use egui::{Color32, Pos2, Rect, Stroke, Ui};
use glam::{Mat4, Vec2, Vec3};
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum GizmoMode {
    #[default]
    Translate,
    Rotate,
    Scale,
}

impl GizmoMode {
    pub const ALL: [GizmoMode; 3] = [GizmoMode::Translate, GizmoMode::Rotate, GizmoMode::Scale];

    pub fn label(self) -> &'static str {
        match self {
            GizmoMode::Translate => "move",
            GizmoMode::Rotate => "rotate",
            GizmoMode::Scale => "scale",
        }
    }
}

/// What a drag on a handle asks for this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GizmoEdit {
    /// Move by this world-space offset.
    Translate(Vec3),
    /// Turn by this many degrees about this axis (0 = X, 1 = Y, 2 = Z).
    Rotate { axis: usize, degrees: f32 },
    /// Multiply the scale along this axis by this factor.
    Scale { axis: usize, factor: f32 },
}

/// Maps world points to screen points of the viewport rect.
pub struct Projector {
    pub view_projection: Mat4,
    pub rect: Rect,
}

impl Projector {
    pub fn to_screen(&self, world: Vec3) -> Option<Pos2> {
        let clip = self.view_projection * world.extend(1.0);
        if clip.w <= 1e-4 {
            return None;
        }
        let ndc = Vec2::new(clip.x / clip.w, clip.y / clip.w);
        Some(Pos2::new(
            self.rect.left() + (ndc.x + 1.0) * 0.5 * self.rect.width(),
            self.rect.top() + (1.0 - ndc.y) * 0.5 * self.rect.height(),
        ))
    }
}

const AXIS_COLOURS: [Color32; 3] = [
    Color32::from_rgb(230, 70, 70),
    Color32::from_rgb(90, 200, 90),
    Color32::from_rgb(80, 130, 240),
];

/// Draws the handles at `centre` and returns the edit a drag on one of them asks for. `modes`
/// limits what makes sense (a light has no rotation or scale).
pub fn show(
    ui: &mut Ui,
    projector: &Projector,
    centre: Vec3,
    mode: GizmoMode,
    id: egui::Id,
) -> Option<GizmoEdit> {
    let origin = projector.to_screen(centre)?;
    // Handles are a fixed fraction of the distance to the camera, so they keep their size.
    let inverse = projector.view_projection.inverse();
    let eye = inverse.project_point3(Vec3::new(0.0, 0.0, 0.0));
    let length = (centre - eye).length().max(0.1) * 0.15;
    let painter = ui.painter_at(projector.rect);
    let mut edit = None;
    for axis in 0..3 {
        let direction = Vec3::AXES[axis];
        let Some(tip) = projector.to_screen(centre + direction * length) else {
            continue;
        };
        let screen_axis = tip - origin;
        if screen_axis.length() < 4.0 {
            continue; // Pointing at the camera: no way to drag along it.
        }
        let response = ui.interact(
            Rect::from_center_size(tip, egui::vec2(18.0, 18.0)),
            id.with(axis),
            egui::Sense::drag(),
        );
        let hot = response.hovered() || response.dragged();
        let colour = if hot {
            Color32::WHITE
        } else {
            AXIS_COLOURS[axis]
        };
        painter.line_segment(
            [origin, tip],
            Stroke::new(if hot { 3.0 } else { 2.0 }, colour),
        );
        match mode {
            GizmoMode::Translate => {
                painter.circle_filled(tip, 6.0, colour);
            }
            GizmoMode::Rotate => {
                painter.circle_stroke(tip, 6.0, Stroke::new(2.0, colour));
            }
            GizmoMode::Scale => {
                painter.rect_filled(
                    Rect::from_center_size(tip, egui::vec2(10.0, 10.0)),
                    0.0,
                    colour,
                );
            }
        }
        let response = response.on_hover_text(format!(
            "Drag to {} along {}",
            mode.label(),
            ["X", "Y", "Z"][axis]
        ));
        if response.dragged() {
            let delta = response.drag_delta();
            let along = (delta.x * screen_axis.x + delta.y * screen_axis.y) / screen_axis.length();
            let pixels_per_unit = screen_axis.length() / length;
            edit = Some(match mode {
                GizmoMode::Translate => GizmoEdit::Translate(direction * (along / pixels_per_unit)),
                GizmoMode::Rotate => {
                    let across =
                        (delta.x * -screen_axis.y + delta.y * screen_axis.x) / screen_axis.length();
                    GizmoEdit::Rotate {
                        axis,
                        degrees: across * 0.5,
                    }
                }
                GizmoMode::Scale => GizmoEdit::Scale {
                    axis,
                    factor: (1.0 + along / screen_axis.length()).clamp(0.5, 2.0),
                },
            });
        }
    }
    painter.circle_filled(origin, 3.0, Color32::WHITE);
    edit
}
