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
    if mode == GizmoMode::Rotate {
        return rings(ui, projector, centre, origin, length, id);
    }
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
            // Rotation has rings (above) and never comes here.
            GizmoMode::Translate | GizmoMode::Rotate => {
                painter.circle_filled(tip, 6.0, colour);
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
                GizmoMode::Translate | GizmoMode::Rotate => {
                    GizmoEdit::Translate(direction * (along / pixels_per_unit))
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

/// Points per rotation ring.
const RING_SEGMENTS: usize = 64;
/// How near the pointer must be to a ring to grab it, in points.
const RING_GRAB: f32 = 7.0;

/// The rotate mode's three rings, one about each axis, as in Blender: a drag along a ring turns
/// the selection about that ring's axis.
fn rings(
    ui: &mut Ui,
    projector: &Projector,
    centre: Vec3,
    origin: Pos2,
    length: f32,
    id: egui::Id,
) -> Option<GizmoEdit> {
    let painter = ui.painter_at(projector.rect);
    let pointer = ui.input(|i| i.pointer.hover_pos());
    let mut edit = None;
    for axis in 0..3 {
        let (u, v) = (Vec3::AXES[(axis + 1) % 3], Vec3::AXES[(axis + 2) % 3]);
        let ring: Vec<Pos2> = (0..=RING_SEGMENTS)
            .filter_map(|k| {
                let t = k as f32 / RING_SEGMENTS as f32 * std::f32::consts::TAU;
                projector.to_screen(centre + (u * t.cos() + v * t.sin()) * length)
            })
            .collect();
        if ring.len() < 2 {
            continue;
        }
        // The nearest point of the ring to the pointer, and the ring's way round there.
        let nearest = pointer.and_then(|p| {
            ring.windows(2)
                .map(|w| {
                    let (a, b) = (w[0], w[1]);
                    let ab = b - a;
                    let t = ((p - a).dot(ab) / ab.length_sq().max(1e-6)).clamp(0.0, 1.0);
                    ((a + ab * t).distance(p), ab.normalized())
                })
                .min_by(|x, y| x.0.total_cmp(&y.0))
        });
        let axis_id = id.with(("ring", axis));
        let dragging = ui.ctx().is_being_dragged(axis_id);
        let near = nearest.is_some_and(|(d, _)| d < RING_GRAB);
        let mut hot = dragging;
        if let (Some(p), true) = (pointer, near || dragging) {
            // A small grab area under the pointer, only near this ring: the rest of the view
            // keeps its clicks and drags.
            let response = ui
                .interact(
                    egui::Rect::from_center_size(p, egui::vec2(2.0 * RING_GRAB, 2.0 * RING_GRAB)),
                    axis_id,
                    egui::Sense::drag(),
                )
                .on_hover_text(format!(
                    "Drag along the ring to rotate about {}",
                    ["X", "Y", "Z"][axis]
                ));
            hot = true;
            if response.dragged()
                && let Some((_, along)) = nearest
            {
                let delta = response.drag_delta();
                // Round the ring the way it is drawn: u towards v, seen as projected.
                let moved = delta.x * along.x + delta.y * along.y;
                edit = Some(GizmoEdit::Rotate {
                    axis,
                    degrees: moved * 0.5,
                });
            }
        }
        let colour = if hot {
            Color32::WHITE
        } else {
            AXIS_COLOURS[axis]
        };
        painter.add(egui::Shape::line(
            ring,
            Stroke::new(if hot { 3.0 } else { 2.0 }, colour),
        ));
    }
    painter.circle_filled(origin, 3.0, Color32::WHITE);
    edit
}
