//! The gizmo's rotate mode draws a ring about each axis (issue 14, item 8): a drag along the
//! Y ring turns the selection about Y, and only about Y. And the selection is outlined in the
//! view (item 7).

mod common;

use common::explorer::explorer;
use egui_kittest::kittest::Queryable;
use glam::Vec3;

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
