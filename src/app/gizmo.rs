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

    /// The ray from the eye through a screen point: a point on it and its unit direction.
    pub fn ray(&self, screen: Pos2) -> Option<(Vec3, Vec3)> {
        let ndc_x = (screen.x - self.rect.left()) / self.rect.width() * 2.0 - 1.0;
        let ndc_y = 1.0 - (screen.y - self.rect.top()) / self.rect.height() * 2.0;
        let inverse = self.view_projection.inverse();
        // Two depths that lie in front of the eye whichever depth range the projection uses.
        let near = inverse.project_point3(Vec3::new(ndc_x, ndc_y, 0.1));
        let far = inverse.project_point3(Vec3::new(ndc_x, ndc_y, 0.9));
        let direction = (far - near).try_normalize()?;
        Some((near, direction))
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
/// How near the pointer must be to a ring to grab it, in points: a band wider than the drawn
/// line, so a ring is easy to hit.
pub const RING_GRAB: f32 = 12.0;
/// Below this cosine between the pointer's ray and a ring's axis, the ring is seen at a slant:
/// where the ray meets its plane runs fast round the ring's narrow parts (and jumps when it is
/// edge-on), so a drag turns by its length along the ring instead. At or above it, following
/// the pointer turns at most twice as fast as a ring facing the camera.
const SLANTED: f32 = 0.5;
/// Nearer the ring's centre than this fraction of its radius, the pointer's angle round it
/// jumps: such a move turns by its length instead.
const CENTRE_DEAD_ZONE: f32 = 0.1;

/// One rotation ring: its plane, and its line as drawn on screen.
struct Ring {
    centre: Vec3,
    axis: Vec3,
    /// The ring runs from `u` towards `v`: the way a positive turn about `axis` goes.
    u: Vec3,
    v: Vec3,
    radius: f32,
    points: Vec<Pos2>,
    /// Its farthest point from the centre on screen, in points.
    reach: f32,
}

impl Ring {
    fn new(projector: &Projector, centre: Vec3, origin: Pos2, axis: usize, radius: f32) -> Self {
        let (u, v) = (Vec3::AXES[(axis + 1) % 3], Vec3::AXES[(axis + 2) % 3]);
        let points: Vec<Pos2> = (0..=RING_SEGMENTS)
            .filter_map(|k| {
                let t = k as f32 / RING_SEGMENTS as f32 * std::f32::consts::TAU;
                projector.to_screen(centre + (u * t.cos() + v * t.sin()) * radius)
            })
            .collect();
        let reach = points
            .iter()
            .map(|p| p.distance(origin))
            .fold(0.0, f32::max);
        Self {
            centre,
            axis: Vec3::AXES[axis],
            u,
            v,
            radius,
            points,
            reach,
        }
    }

    /// The pointer's distance to the ring on screen, and the ring's way round (u towards v)
    /// there.
    fn nearest(&self, pointer: Pos2) -> Option<(f32, egui::Vec2)> {
        self.points
            .windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let ab = b - a;
                let t = ((pointer - a).dot(ab) / ab.length_sq().max(1e-6)).clamp(0.0, 1.0);
                ((a + ab * t).distance(pointer), ab.normalized())
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))
    }

    /// The angle round the ring, from `u` towards `v` in radians, of where the pointer's ray
    /// meets the ring's plane; `None` where that is unsteady (slanted, or at the centre).
    fn angle_under(&self, projector: &Projector, pointer: Pos2) -> Option<f32> {
        let (from, direction) = projector.ray(pointer)?;
        let facing = direction.dot(self.axis);
        if facing.abs() < SLANTED {
            return None;
        }
        let hit = from + direction * ((self.centre - from).dot(self.axis) / facing);
        let offset = hit - self.centre;
        (offset.length() >= CENTRE_DEAD_ZONE * self.radius)
            .then(|| offset.dot(self.v).atan2(offset.dot(self.u)))
    }

    /// Degrees the ring turns for the pointer's move from `from` to `to`: the change of the
    /// angle under the pointer, so the ring's point under it stays under it; where that is
    /// unsteady, the move along the ring over its reach on screen, as an arc of that radius
    /// would turn.
    fn turn(&self, projector: &Projector, from: Pos2, to: Pos2, along: egui::Vec2) -> f32 {
        let angles = (
            self.angle_under(projector, from),
            self.angle_under(projector, to),
        );
        if let (Some(a), Some(b)) = angles {
            // The short way round: a drag never turns half a circle between two frames.
            let turn = (b - a + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU)
                - std::f32::consts::PI;
            return turn.to_degrees();
        }
        let moved = (to - from).dot(along);
        (moved / self.reach.max(1.0)).to_degrees()
    }
}

/// The rotate mode's three rings, one about each axis, as in Blender: a drag along a ring turns
/// the selection about that ring's axis, following the pointer round the ring's centre.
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
    let rings: Vec<Ring> = (0..3)
        .map(|axis| Ring::new(projector, centre, origin, axis, length))
        .collect();
    let ring_id = |axis: usize| id.with(("ring", axis));
    // The ring being dragged keeps the pointer; else the nearest within reach takes it, so
    // where rings cross the pointer grabs one, not whichever was drawn last.
    let dragged = (0..3).find(|&axis| ui.ctx().is_being_dragged(ring_id(axis)));
    let grabbed = dragged.or_else(|| {
        let p = pointer?;
        (0..3)
            .filter(|&axis| rings[axis].points.len() >= 2)
            .filter_map(|axis| Some((axis, rings[axis].nearest(p)?.0)))
            .filter(|&(_, d)| d < RING_GRAB)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(axis, _)| axis)
    });
    let mut edit = None;
    if let (Some(axis), Some(p)) = (grabbed, pointer) {
        // A small grab area under the pointer, only near a ring: the rest of the view keeps
        // its clicks and drags.
        let response = ui
            .interact(
                Rect::from_center_size(p, egui::vec2(2.0 * RING_GRAB, 2.0 * RING_GRAB)),
                ring_id(axis),
                egui::Sense::drag(),
            )
            .on_hover_text(format!(
                "Drag round the ring to rotate about {}",
                ["X", "Y", "Z"][axis]
            ));
        // Where the pointer was last frame: from the press, so the turn starts where it did.
        let last = ring_id(axis).with("last");
        if response.drag_started() {
            let from = ui.input(|i| i.pointer.press_origin()).unwrap_or(p);
            ui.data_mut(|d| d.insert_temp(last, from));
        }
        if response.dragged() {
            let from = ui.data(|d| d.get_temp::<Pos2>(last)).unwrap_or(p);
            let along = rings[axis].nearest(p).map_or(egui::Vec2::ZERO, |n| n.1);
            let degrees = rings[axis].turn(projector, from, p, along);
            ui.data_mut(|d| d.insert_temp(last, p));
            if degrees != 0.0 {
                edit = Some(GizmoEdit::Rotate { axis, degrees });
            }
        }
    }
    for (axis, ring) in rings.into_iter().enumerate() {
        if ring.points.len() < 2 {
            continue;
        }
        let hot = grabbed == Some(axis);
        let colour = if hot {
            Color32::WHITE
        } else {
            AXIS_COLOURS[axis]
        };
        painter.add(egui::Shape::line(
            ring.points,
            Stroke::new(if hot { 4.0 } else { 2.5 }, colour),
        ));
    }
    painter.circle_filled(origin, 3.0, Color32::WHITE);
    edit
}
