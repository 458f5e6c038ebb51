use egui::Ui;

use crate::app::state::AppState;
use crate::app::widgets;
use crate::scene::MeshKind;
use crate::scene::mesh::{MAX_SPHERE_SEGMENTS, MAX_SUBDIVISIONS, MIN_SPHERE_SEGMENTS};

pub fn ui(ui: &mut Ui, state: &mut AppState) {
    let Some(object) = state.object_mut() else {
        ui.label("No object selected.");
        return;
    };
    let kinds = [
        ("cube", MeshKind::Cube { subdivisions: 1 }),
        (
            "sphere",
            MeshKind::Sphere {
                segments: 32,
                rings: 16,
            },
        ),
        ("plane", MeshKind::Plane { subdivisions: 1 }),
    ];
    let current = match object.mesh {
        MeshKind::Cube { .. } => "cube",
        MeshKind::Sphere { .. } => "sphere",
        MeshKind::Plane { .. } => "plane",
    };
    egui::ComboBox::from_label("mesh")
        .selected_text(current)
        .show_ui(ui, |ui| {
            for (name, kind) in kinds {
                if ui.selectable_label(name == current, name).clicked() && name != current {
                    object.mesh = kind;
                }
            }
        })
        .response
        .on_hover_text("The shape. Gouraud lights only its vertices, so detail matters.");
    match &mut object.mesh {
        MeshKind::Cube { subdivisions } | MeshKind::Plane { subdivisions } => {
            ui.add(egui::Slider::new(subdivisions, 1..=MAX_SUBDIVISIONS).logarithmic(true).text("subdivisions N"))
                .on_hover_text("Each face is an N×N grid of quads. N = 1 is the thesis's 24-vertex cube, on which Gouraud misses the highlight.");
        }
        MeshKind::Sphere { segments, rings } => {
            ui.add(
                egui::Slider::new(segments, MIN_SPHERE_SEGMENTS..=MAX_SPHERE_SEGMENTS)
                    .logarithmic(true)
                    .text("segments"),
            )
            .on_hover_text("Vertices around the equator.");
            ui.add(
                egui::Slider::new(rings, 2..=MAX_SPHERE_SEGMENTS)
                    .logarithmic(true)
                    .text("rings"),
            )
            .on_hover_text("Vertices from pole to pole.");
        }
    }
    let t = &mut object.transform;
    widgets::vector(
        ui,
        "position",
        &mut t.translation,
        0.01,
        "",
        "Where the object's centre is, in scene units.",
    );
    widgets::vector(
        ui,
        "rotation",
        &mut t.rotation,
        0.5,
        "°",
        "Rotation about X, then Y, then Z, in degrees.",
    );
    widgets::vector(
        ui,
        "scale",
        &mut t.scale,
        0.01,
        "×",
        "Size along each axis. Non-uniform scale bends normals: they go through the normal matrix.",
    );
    // A zero scale has no inverse for the normal matrix.
    t.scale = t.scale.map(|s| if s.abs() < 1e-3 { 1e-3 } else { s });
}
