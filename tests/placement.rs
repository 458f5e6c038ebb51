//! New things appear where they can be seen (issue 14, item 3): objects in view and clear of
//! each other, lights that light what is in view, spots aimed at the selection, and copies
//! numbered and set beside their original; and the status bar names what is selected (item 6).

mod common;

use common::explorer::{explorer, show_section};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use glam::Vec3;
use shadelab::app::ShadelabApp;
use shadelab::app::placement::bounding_radius;
use shadelab::scene::{LightKind, Scene};

/// Where `p` is in the view, in NDC; `None` behind the camera.
fn ndc(harness: &Harness<'_, ShadelabApp>, p: Vec3) -> Option<glam::Vec2> {
    let rect = harness.state().viewport_rect();
    let camera = &harness.state().state.scene.camera;
    let clip = camera.view_projection(rect.width() / rect.height()) * p.extend(1.0);
    (clip.w > camera.near).then(|| clip.truncate().truncate() / clip.w)
}

fn assert_in_view(harness: &Harness<'_, ShadelabApp>, what: &str, p: Vec3) {
    let at = ndc(harness, p);
    assert!(
        at.is_some_and(|n| n.x.abs() < 0.9 && n.y.abs() < 0.9),
        "{what} at {p} is out of view (NDC {at:?})"
    );
}

fn assert_no_overlaps(scene: &Scene) {
    for (i, a) in scene.objects.iter().enumerate() {
        for b in &scene.objects[i + 1..] {
            let apart = a.transform.translation.distance(b.transform.translation);
            let needed = bounding_radius(a) + bounding_radius(b);
            assert!(
                apart >= needed,
                "{} and {} overlap: {apart:.2} apart, {needed:.2} needed",
                a.name,
                b.name
            );
        }
    }
}

fn add_object(harness: &mut Harness<'_, ShadelabApp>, mesh: &str) {
    harness.get_by_label("add object").click();
    harness.run_steps(2);
    harness.get_by_label(mesh).click();
    harness.run_steps(2);
}

#[test]
fn a_teapot_and_a_torus_appear_in_view_and_inside_nothing() {
    let mut harness = explorer();
    add_object(&mut harness, "teapot");
    add_object(&mut harness, "torus");
    let scene = harness.state().state.scene.clone();
    assert_eq!(scene.objects.len(), 3);
    assert_no_overlaps(&scene);
    for object in &scene.objects {
        assert_in_view(&harness, &object.name, object.transform.translation);
    }
}

#[test]
fn a_new_light_lights_the_side_of_the_selection_the_camera_sees() {
    let mut harness = explorer();
    harness.get_by_label("add light").click();
    harness.run_steps(2);
    let scene = harness.state().state.scene.clone();
    let light = scene.lights.last().expect("a new light");
    let cube = scene.objects[0].transform.translation;
    assert_in_view(&harness, "the new light", light.position);
    let towards_light = (light.position - cube).normalize();
    let towards_camera = (scene.camera.position - cube).normalize();
    assert!(
        towards_light.dot(towards_camera) > 0.3,
        "the new light is behind the cube as the camera sees it"
    );
}

#[test]
fn a_light_switched_to_spot_shines_at_the_selection() {
    let mut harness = explorer();
    // Give the lamp a direction that points away from the scene, as a user's edits might.
    harness.state_mut().state.scene.lights[0].direction = Vec3::Y;
    harness.get_by_label("light 1 · point").click();
    harness.run_steps(2);
    show_section(&mut harness, "Light 1 · point");
    harness.get_by_role_and_label(Role::Button, "spot").click();
    harness.run_steps(2);
    let scene = &harness.state().state.scene;
    let light = &scene.lights[0];
    assert_eq!(light.kind, LightKind::Spot);
    let to_cube = (scene.objects[0].transform.translation - light.position).normalize();
    let angle = light.unit_direction().angle_between(to_cube).to_degrees();
    assert!(
        angle < 1.0,
        "the spot points {angle:.1}° away from the cube"
    );
}

#[test]
fn duplicates_are_numbered_and_set_beside_the_original() {
    let mut harness = explorer();
    for _ in 0..3 {
        harness.get_by_label("duplicate").click();
        harness.run_steps(2);
    }
    let scene = harness.state().state.scene.clone();
    let names: Vec<&str> = scene.objects.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(
        names,
        ["pearl cube", "pearl cube 2", "pearl cube 3", "pearl cube 4"]
    );
    assert_no_overlaps(&scene);
    for object in &scene.objects {
        assert_in_view(&harness, &object.name, object.transform.translation);
    }
}

#[test]
fn the_status_bar_names_the_selection_and_its_mesh() {
    let mut harness = explorer();
    harness.get_by_label_contains("Phong · pearl cube (cube 1×1) · camera fly");
    add_object(&mut harness, "teapot");
    harness.get_by_label_contains("· teapot (teapot 8×8) ·");
    harness.get_by_label("light 1 · point").click();
    harness.run_steps(2);
    harness.get_by_label_contains("· light 1 (point) ·");
}
