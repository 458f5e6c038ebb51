use std::path::PathBuf;

use egui::Ui;

use crate::app::state::{AppState, Focus};
use crate::app::widgets;
use crate::app::window::{AppContext, AppRequest, Presence, Section};
use crate::scene::mesh::{
    MAX_ICOSPHERE_DETAIL, MAX_SPHERE_SEGMENTS, MAX_SUBDIVISIONS, MAX_TEAPOT_LEVEL,
    MIN_SPHERE_SEGMENTS, ObjLimits,
};
use crate::scene::{MeshKind, PATCH_SUBDIVISION};

/// The selected object's section.
pub struct ObjectSection;

impl Section for ObjectSection {
    fn key(&self) -> &'static str {
        "Object"
    }

    fn open_at_first(&self) -> bool {
        true
    }

    /// Left out while a lamp is selected (the Material section's line says so).
    fn presence(&self, state: &AppState) -> Presence {
        match state.focus {
            Focus::Light => Presence::Hidden,
            Focus::Object => Presence::Shown,
        }
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        contents(ui, cx.state);
        None
    }
}

fn contents(ui: &mut Ui, state: &mut AppState) {
    let Some(object) = state.object_mut() else {
        ui.label("No object selected.");
        return;
    };
    // The outliner's presets, plus an OBJ file (its path is typed below).
    let mut kinds = super::outliner::mesh_presets();
    kinds.push((
        "OBJ file",
        MeshKind::Obj {
            path: PathBuf::new(),
            smooth: true,
        },
    ));
    let current = object.mesh.family();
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
            ui.add(egui::Slider::new(subdivisions, 1..=MAX_SUBDIVISIONS).clamping(egui::SliderClamping::Edits).logarithmic(true).text("subdivisions N"))
                .on_hover_text("Each face is an N×N grid of quads. N = 1 is the thesis's 24-vertex cube, on which Gouraud misses the highlight.");
        }
        MeshKind::Sphere { segments, rings } => {
            ui.add(
                egui::Slider::new(segments, MIN_SPHERE_SEGMENTS..=MAX_SPHERE_SEGMENTS)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("segments"),
            )
            .on_hover_text("Vertices around the equator.");
            ui.add(
                egui::Slider::new(rings, 2..=MAX_SPHERE_SEGMENTS)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("rings"),
            )
            .on_hover_text("Vertices from pole to pole.");
        }
        MeshKind::Icosphere { detail } => {
            ui.add(egui::Slider::new(detail, 0..=MAX_ICOSPHERE_DETAIL).clamping(egui::SliderClamping::Edits).text("detail"))
                .on_hover_text("Times each triangle of an icosahedron is split in four: 20·4^N evenly sized triangles and no poles, unlike the UV sphere.");
        }
        MeshKind::Cylinder { segments } => {
            ui.add(
                egui::Slider::new(segments, MIN_SPHERE_SEGMENTS..=MAX_SPHERE_SEGMENTS)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("segments"),
            )
            .on_hover_text("Vertices around the side. The side's normals are smooth; the caps are flat, with normals of their own at the rim.");
        }
        MeshKind::Torus { segments, rings } => {
            ui.add(
                egui::Slider::new(segments, MIN_SPHERE_SEGMENTS..=MAX_SPHERE_SEGMENTS)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("segments"),
            )
            .on_hover_text("Vertices around the ring's big circle (major radius 0.35).");
            ui.add(
                egui::Slider::new(rings, MIN_SPHERE_SEGMENTS..=MAX_SPHERE_SEGMENTS)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("rings"),
            )
            .on_hover_text("Vertices around the tube (radius 0.15). Its inside curves the other way: watch the highlight flip.");
        }
        MeshKind::Teapot { level } => {
            ui.add(
                egui::Slider::new(level, 1..=MAX_TEAPOT_LEVEL)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("level N"),
            )
            .on_hover_text("Each of Newell's 32 Bézier patches becomes an N×N grid of quads, with normals from the patch's own derivatives.");
        }
        MeshKind::Obj { path, smooth } => {
            obj_path(ui, path);
            ui.checkbox(smooth, "smooth normals").on_hover_text(
                "On: the file's normals, or where it has none the area-weighted average of the faces around each vertex. Off: flat, one normal per triangle.",
            );
        }
    }
    if let Err(message) = object.mesh.check() {
        ui.colored_label(ui.visuals().error_fg_color, message)
            .on_hover_text(
                "The mesh cannot be drawn until this is fixed; until then the object is empty.",
            );
    }
    ui.add(
        egui::Slider::new(&mut object.patch_subdivision, PATCH_SUBDIVISION)
            .clamping(egui::SliderClamping::Edits)
            .logarithmic(true)
            .text("radiosity patches N"),
    )
    .on_hover_text(PATCHES_TIP);
    ui.horizontal(|ui| {
        ui.label("shadows").on_hover_text(SHADOWS_TIP);
        ui.checkbox(&mut object.casts_shadows, "casts")
            .on_hover_text(
                "Drawn into the lights' shadow maps, so it shadows what is behind it. Off: light \
             passes through it (it is still lit itself).",
            );
        ui.checkbox(&mut object.receives_shadows, "receives")
            .on_hover_text(
                "Darkened where other objects (or itself) block a light. Off: it is lit as if \
             nothing were in the way.",
            );
    });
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

const PATCHES_TIP: &str = "Radiosity splits each triangle or quad of this mesh into N×N \
patches, each with one radiosity. More patches: finer shadows and colour bleeding; each shot \
costs time in proportion to the scene's patch count (the Radiosity section shows it).";

const SHADOWS_TIP: &str = "What this object does when the scene has shadows on (the Shadows \
section).";

/// The OBJ file's path as a text field. The mesh changes only when the field loses focus (or on
/// Enter), so that the file is not looked up at every keystroke.
fn obj_path(ui: &mut Ui, path: &mut PathBuf) {
    let id = ui.make_persistent_id("obj-path");
    let mut text = ui
        .data_mut(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| path.display().to_string());
    let limit_mib = ObjLimits::DEFAULT.bytes / (1024 * 1024);
    let response = ui
        .add(egui::TextEdit::singleline(&mut text).hint_text("path/to/model.obj"))
        .on_hover_text(format!(
            "A Wavefront OBJ file, relative to the working directory. It is centred and scaled so its longest side is 1. At most {limit_mib} MiB, {} vertices and {} triangles.",
            ObjLimits::DEFAULT.vertices,
            ObjLimits::DEFAULT.triangles
        ));
    if response.lost_focus() {
        *path = PathBuf::from(text.trim());
        ui.data_mut(|d| d.remove::<String>(id));
    } else if response.has_focus() {
        ui.data_mut(|d| d.insert_temp(id, text));
    }
}
