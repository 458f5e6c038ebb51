//! The gizmo's rotate mode draws a ring about each axis (issue 14, item 8): a drag along the
//! Y ring turns the selection about Y, and only about Y. And the selection is outlined in the
//! view (item 7). The rings are easy to hit and turn as far as the pointer goes round them
//! (issue 23, item 14).

mod common;

use common::explorer::explorer;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use glam::Vec3;
use shadelab::app::ShadelabApp;
use shadelab::scene::Camera;

/// The view as the gizmo sees it, in rotate mode: the camera, the selection's centre, the
/// rings' radius (0.15 × the distance to the camera) and a map from world to screen points.
struct RotateView {
    camera: Camera,
    centre: Vec3,
    radius: f32,
    rect: egui::Rect,
}

impl RotateView {
    fn of(harness: &mut Harness<'_, ShadelabApp>) -> Self {
        harness.get_by_label("rotate").click();
        harness.run_steps(2);
        let app = harness.state();
        let scene = &app.state.scene;
        let centre = scene.objects[0].transform.translation;
        Self {
            radius: (centre - scene.camera.position).length() * 0.15,
            camera: scene.camera.clone(),
            centre,
            rect: app.viewport_rect(),
        }
    }

    fn to_screen(&self, p: Vec3) -> egui::Pos2 {
        let view_projection = self
            .camera
            .view_projection(self.rect.width() / self.rect.height());
        let ndc = view_projection.project_point3(p);
        egui::pos2(
            self.rect.left() + (ndc.x + 1.0) * 0.5 * self.rect.width(),
            self.rect.top() + (1.0 - ndc.y) * 0.5 * self.rect.height(),
        )
    }

    /// The Y ring's point nearest the camera, and the screen direction of the ring there.
    fn front_of_y_ring(&self) -> (egui::Pos2, egui::Vec2) {
        let d = self.camera.position - self.centre;
        let towards_camera = Vec3::new(d.x, 0.0, d.z).normalize();
        let side = Vec3::Y.cross(towards_camera);
        let front = self.to_screen(self.centre + towards_camera * self.radius);
        let further =
            self.to_screen(self.centre + (towards_camera + side * 0.01).normalize() * self.radius);
        (front, (further - front).normalized())
    }
}

/// A left-button drag through `points`, one frame at each, as a slow mouse gives it.
fn drag_through(harness: &mut Harness<'_, ShadelabApp>, points: &[egui::Pos2]) {
    let (first, last) = (points[0], points[points.len() - 1]);
    harness.hover_at(first);
    harness.run_steps(2);
    harness.drag_at(first);
    harness.step();
    for p in &points[1..] {
        harness.hover_at(*p);
        harness.step();
    }
    harness.drop_at(last);
    harness.run_steps(2);
}

/// The selected object's rotation, degrees about X, Y and Z.
fn rotation(harness: &Harness<'_, ShadelabApp>) -> Vec3 {
    harness.state().state.scene.objects[0].transform.rotation
}

#[test]
fn a_short_drag_along_a_ring_turns_the_cube_a_little() {
    let mut harness = explorer();
    let view = RotateView::of(&mut harness);
    let (front, along) = view.front_of_y_ring();
    // 10 points along the ring, a point a frame.
    let points: Vec<egui::Pos2> = (0..=10).map(|i| front + along * i as f32).collect();
    drag_through(&mut harness, &points);
    let turned = rotation(&harness);
    assert!(
        turned.y.abs() > 0.5 && turned.y.abs() < 10.0,
        "a 10-point drag along the Y ring turned the cube {}° about Y",
        turned.y
    );
    assert_eq!(
        (turned.x, turned.z),
        (0.0, 0.0),
        "turned about another axis"
    );
}

#[test]
fn a_pointer_a_few_points_off_the_ring_still_grabs_it() {
    for off in [-8.0, 8.0] {
        let mut harness = explorer();
        let view = RotateView::of(&mut harness);
        let (front, along) = view.front_of_y_ring();
        // Across the ring, inwards or outwards, by `off` points.
        let across = egui::vec2(-along.y, along.x);
        let start = front + across * off;
        let points: Vec<egui::Pos2> = (0..=20).map(|i| start + along * i as f32).collect();
        drag_through(&mut harness, &points);
        let turned = rotation(&harness);
        assert!(
            turned.y.abs() > 1.0,
            "a drag {off} points off the Y ring did not turn the cube: {turned}"
        );
        // The drag did not fall through to the camera.
        assert_eq!(
            harness.state().state.scene.camera.position,
            view.camera.position
        );
    }
}

#[test]
fn dragging_a_quarter_way_round_a_ring_turns_a_quarter() {
    let mut harness = explorer();
    let view = RotateView::of(&mut harness);
    // The Z ring faces the camera: a quarter of the way round it, on it, in steps, from 20°
    // past its +X point (where the Y ring crosses it).
    let points: Vec<egui::Pos2> = (0..=30)
        .map(|i| {
            let t = (20.0 + 90.0 * i as f32 / 30.0).to_radians();
            view.to_screen(view.centre + Vec3::new(t.cos(), t.sin(), 0.0) * view.radius)
        })
        .collect();
    drag_through(&mut harness, &points);
    let turned = rotation(&harness);
    // X towards Y is a positive turn about Z; the point under the pointer stays under it.
    assert!(
        (turned.z - 90.0).abs() < 5.0,
        "a quarter of the way round the Z ring turned the cube {turned}°"
    );
    assert_eq!(
        (turned.x, turned.y),
        (0.0, 0.0),
        "turned about another axis"
    );
}

#[test]
fn dragging_along_the_y_ring_turns_the_cube_about_y() {
    let mut harness = explorer();
    harness.get_by_label("rotate").click();
    harness.run_steps(2);
    let (rect, camera, centre) = {
        let app = harness.state();
        let scene = &app.state.scene;
        (
            app.viewport_rect(),
            scene.camera.clone(),
            scene.objects[0].transform.translation,
        )
    };
    let view_projection = camera.view_projection(rect.width() / rect.height());
    let to_screen = |p: Vec3| {
        let ndc = view_projection.project_point3(p);
        egui::pos2(
            rect.left() + (ndc.x + 1.0) * 0.5 * rect.width(),
            rect.top() + (1.0 - ndc.y) * 0.5 * rect.height(),
        )
    };
    // The Y ring: radius 0.15 × the distance to the camera, in the XZ plane. Its point nearest
    // the camera, and a little further round it.
    let radius = (centre - camera.position).length() * 0.15;
    let towards_camera = {
        let d = camera.position - centre;
        Vec3::new(d.x, 0.0, d.z).normalize()
    };
    let side = Vec3::Y.cross(towards_camera);
    let start = to_screen(centre + towards_camera * radius);
    let end = to_screen(centre + (towards_camera + side * 0.3).normalize() * radius);
    common::explorer::drag(&mut harness, start, end);
    let rotation = harness.state().state.scene.objects[0].transform.rotation;
    assert!(rotation.y.abs() > 2.0, "no turn about Y: {rotation}");
    assert_eq!(
        (rotation.x, rotation.z),
        (0.0, 0.0),
        "turned about another axis"
    );
}

/// Pixels of the selection outline's colour.
fn outline_pixels(image: &image::RgbaImage) -> usize {
    image
        .pixels()
        .filter(|p| p.0[0] > 230 && (150..=220).contains(&p.0[1]) && p.0[2] < 110)
        .count()
}

#[test]
fn the_selected_object_is_outlined_and_a_selected_lamp_takes_the_outline_away() {
    let mut harness = explorer();
    let selected = harness.render().expect("render");
    assert!(
        outline_pixels(&selected) > 300,
        "no outline round the selected cube ({} pixels)",
        outline_pixels(&selected)
    );
    harness.get_by_label("light 1 · point").click();
    harness.run_steps(2);
    let lamp = harness.render().expect("render");
    assert!(
        outline_pixels(&lamp) < 20,
        "the cube kept its outline with the lamp selected ({} pixels)",
        outline_pixels(&lamp)
    );
}
