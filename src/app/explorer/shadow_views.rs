//! The shadow teaching view over the scene: the selected light's shadow-map frustum, with the
//! face the "Shadow map" window shows (`panels/shadow_map.rs`) drawn thicker.

use glam::{Mat4, Vec3, Vec4};

use super::ShadelabApp;
use crate::app::open_windows::WindowId;
use crate::app::state::Focus;
use crate::scene::{Bounds, ShadowTechnique, light_views};

/// Below this clip-space w a point is treated as behind the camera; edges are cut there.
const MIN_W: f32 = 1e-3;

impl ShadelabApp {
    /// The selected light's shadow-map frusta (six for a point light, the face the window
    /// shows drawn thicker), thin, in the light's colour, while shadows are on and the light
    /// is what the user works on (selected in the view or the list) or its map is shown: at
    /// other times six frusta would only cross the picture.
    pub(super) fn shadow_frustum(&self, ui: &egui::Ui, rect: egui::Rect, aspect: f32) {
        let scene = &self.state.scene;
        if scene.settings.shadows.technique == ShadowTechnique::Off {
            return;
        }
        let map_shown = self.state.windows.is_open(WindowId::ShadowMap);
        if !(self.state.focus == Focus::Light || map_shown) {
            return;
        }
        let Some(light) = scene.lights.get(self.state.selected_light) else {
            return;
        };
        if !(light.enabled && light.casts_shadows) {
            return;
        }
        let Some(bounds) = Bounds::of_scene(scene) else {
            return;
        };
        let camera = scene.camera.view_projection(aspect);
        let painter = ui.painter_at(rect);
        let colour = light_colour(light.diffuse);
        // The other faces fainter, so six frusta do not crowd the picture.
        let faint = colour.gamma_multiply(0.6);
        let shown_face = map_shown.then_some(self.state.shadow_map_face);
        let views = light_views(light, &bounds);
        let last = views.len().saturating_sub(1);
        for (i, view) in views.iter().enumerate() {
            let highlighted = views.len() == 1 || shown_face.map(|f| f.min(last)) == Some(i);
            let stroke = if highlighted {
                egui::Stroke::new(1.5, colour)
            } else {
                egui::Stroke::new(1.0, faint)
            };
            let corners = frustum_corners(view.view_projection);
            for (a, b) in frustum_edges() {
                if let Some(segment) = project_segment(camera, rect, corners[a], corners[b]) {
                    painter.line_segment(segment, stroke);
                }
            }
        }
    }
}

/// The light's diffuse colour as a line colour, brightened so a dim light's lines still show,
/// and a little transparent so they do not hide the picture.
fn light_colour(diffuse: Vec3) -> egui::Color32 {
    let c = diffuse.clamp(Vec3::ZERO, Vec3::ONE);
    let peak = c.max_element();
    let c = if peak < 0.6 {
        c + Vec3::splat(0.6 - peak)
    } else {
        c
    };
    let byte = |v: f32| (v * 255.0).round() as u8;
    egui::Color32::from_rgba_unmultiplied(byte(c.x), byte(c.y), byte(c.z), 200)
}

/// The world-space corners of the volume a view-projection sees: the inverse applied to the
/// NDC box (x, y in −1..1, depth 0..1, wgpu's convention). Corner i has x from bit 0, y from
/// bit 1 and depth from bit 2.
pub fn frustum_corners(view_projection: Mat4) -> [Vec3; 8] {
    let inverse = view_projection.inverse();
    std::array::from_fn(|i| {
        let ndc = Vec4::new(
            if i & 1 == 0 { -1.0 } else { 1.0 },
            if i & 2 == 0 { -1.0 } else { 1.0 },
            if i & 4 == 0 { 0.0 } else { 1.0 },
            1.0,
        );
        let world = inverse * ndc;
        world.truncate() / world.w
    })
}

/// The twelve edges of a box of corners indexed as in [`frustum_corners`]: pairs that differ
/// in one bit.
fn frustum_edges() -> impl Iterator<Item = (usize, usize)> {
    (0..8).flat_map(|i| {
        [1, 2, 4]
            .into_iter()
            .filter(move |bit| i & bit == 0)
            .map(move |bit| (i, i | bit))
    })
}

/// The segment a–b on screen, cut where it passes behind the camera; `None` when all of it is
/// behind.
fn project_segment(camera: Mat4, rect: egui::Rect, a: Vec3, b: Vec3) -> Option<[egui::Pos2; 2]> {
    let (mut ca, mut cb) = (camera * a.extend(1.0), camera * b.extend(1.0));
    if ca.w < MIN_W && cb.w < MIN_W {
        return None;
    }
    // Move the end behind the camera along the segment to w = MIN_W.
    if ca.w < MIN_W {
        ca = cb + (ca - cb) * ((cb.w - MIN_W) / (cb.w - ca.w));
    } else if cb.w < MIN_W {
        cb = ca + (cb - ca) * ((ca.w - MIN_W) / (ca.w - cb.w));
    }
    let screen = |c: Vec4| {
        egui::pos2(
            rect.left() + (c.x / c.w + 1.0) * 0.5 * rect.width(),
            rect.top() + (1.0 - c.y / c.w) * 0.5 * rect.height(),
        )
    };
    Some([screen(ca), screen(cb)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_orthographic_frustum_has_the_corners_of_its_box() {
        // Looking down −Z from the origin: x, y in −2..2, z from −1 (near) to −5 (far).
        let vp = Mat4::orthographic_rh(-2.0, 2.0, -2.0, 2.0, 1.0, 5.0);
        let corners = frustum_corners(vp);
        assert!(corners[0].abs_diff_eq(Vec3::new(-2.0, -2.0, -1.0), 1e-5));
        assert!(corners[7].abs_diff_eq(Vec3::new(2.0, 2.0, -5.0), 1e-5));
        assert_eq!(frustum_edges().count(), 12);
    }

    #[test]
    fn a_perspective_frustum_widens_to_its_far_plane() {
        // 90° square frustum: at distance d the half-width is d.
        let vp = Mat4::perspective_rh(std::f32::consts::FRAC_PI_2, 1.0, 0.5, 4.0);
        let corners = frustum_corners(vp);
        assert!(corners[0].abs_diff_eq(Vec3::new(-0.5, -0.5, -0.5), 1e-4));
        assert!(corners[7].abs_diff_eq(Vec3::new(4.0, 4.0, -4.0), 1e-3));
    }

    #[test]
    fn a_segment_through_the_camera_plane_is_cut_not_dropped() {
        let camera = Mat4::perspective_rh(1.0, 1.0, 0.1, 100.0);
        let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(100.0, 100.0));
        let ahead = Vec3::new(0.0, 0.0, -5.0);
        let behind = Vec3::new(0.0, 0.0, 5.0);
        assert!(project_segment(camera, rect, ahead, behind).is_some());
        assert!(project_segment(camera, rect, behind, behind * 2.0).is_none());
        let [p, _] = project_segment(camera, rect, ahead, ahead * 2.0).expect("in front");
        assert!((p - egui::pos2(50.0, 50.0)).length() < 1e-3, "{p:?}");
    }
}
