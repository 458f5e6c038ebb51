//! The outliner: the scene's objects and lights, to select, add, duplicate, rename and delete.

use crate::app::file_dialog::FilePurpose;
use crate::app::messages::Messages;
use crate::app::placement::{self, numbered_name};
use crate::app::state::{AppState, Focus};
use crate::app::window::{AppContext, AppRequest, Section};
use crate::render::MAX_OBJECTS;
use crate::scene::{MAX_LIGHTS, MeshKind, Object, Transform};
use egui::Ui;

/// The meshes offered by "add object", with the detail they start with.
pub fn mesh_presets() -> Vec<(&'static str, MeshKind)> {
    vec![
        ("cube", MeshKind::Cube { subdivisions: 1 }),
        (
            "sphere",
            MeshKind::Sphere {
                segments: 48,
                rings: 24,
            },
        ),
        ("icosphere", MeshKind::Icosphere { detail: 3 }),
        ("cylinder", MeshKind::Cylinder { segments: 32 }),
        (
            "torus",
            MeshKind::Torus {
                segments: 48,
                rings: 24,
            },
        ),
        ("teapot", MeshKind::Teapot { level: 8 }),
        ("plane", MeshKind::Plane { subdivisions: 1 }),
    ]
}

/// The outliner. Returns true when "add object ▸ OBJ file…" was chosen: the caller asks for
/// the file (its dialog falls back to an in-app one) and passes it to [`add_obj`].
/// The "Scene" section.
pub struct OutlinerSection;

impl Section for OutlinerSection {
    fn key(&self) -> &'static str {
        "Scene"
    }

    fn open_at_first(&self) -> bool {
        true
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        contents(ui, cx.state).then_some(AppRequest::AskFile(FilePurpose::OpenObj))
    }
}

fn contents(ui: &mut Ui, state: &mut AppState) -> bool {
    let wants_obj = objects(ui, state);
    ui.separator();
    lights(ui, state);
    wants_obj
}

/// Adds the OBJ file at `path` as a new object. A file that will not load is reported to
/// `messages`; the scene stays as it was.
pub fn add_obj(state: &mut AppState, messages: &mut Messages, path: std::path::PathBuf) {
    let mesh = MeshKind::Obj { path, smooth: true };
    match mesh.try_generate() {
        Ok(_) => add_object(state, "obj", mesh),
        Err(e) => messages.error(e.to_string()),
    }
}

fn objects(ui: &mut Ui, state: &mut AppState) -> bool {
    let mut wants_obj = false;
    ui.label("Objects")
        .on_hover_text("Click one to edit it below; click it in the 3D view too.");
    for (i, object) in state.scene.objects.iter().enumerate() {
        let selected = state.focus == Focus::Object && state.selected_object == i;
        let text = format!("{} · {}", object.name, object.mesh.describe());
        if ui.selectable_label(selected, text).clicked() {
            state.selected_object = i;
            state.focus = Focus::Object;
        }
    }
    ui.horizontal(|ui| {
        let full = state.scene.objects.len() >= MAX_OBJECTS;
        ui.add_enabled_ui(!full, |ui| {
            ui.menu_button("add object", |ui| {
                for (name, mesh) in mesh_presets() {
                    if ui.button(name).clicked() {
                        add_object(state, name, mesh);
                        ui.close();
                    }
                }
                if ui
                    .button("OBJ file…")
                    .on_hover_text(
                        "Load a Wavefront OBJ mesh (normals computed when the file has none).",
                    )
                    .clicked()
                {
                    ui.close();
                    // Asked for by the explorer, which falls back to its in-app dialog.
                    wants_obj = true;
                }
            })
            .response
            .on_hover_text(format!(
                "Add a new object beside the selection, in view and clear of the others (at \
                 most {MAX_OBJECTS})."
            ))
            .on_disabled_hover_text(format!(
                "The scene has {MAX_OBJECTS} objects, as many as it takes: delete one to add \
                 another."
            ));
        });
        let has = state.selected_object < state.scene.objects.len();
        if ui
            .add_enabled(has && !full, egui::Button::new("duplicate"))
            .on_hover_text("Copy the selected object, beside it where it overlaps nothing.")
            .clicked()
        {
            let scene = &state.scene;
            let mut copy = scene.objects[state.selected_object].clone();
            copy.name = numbered_name(&copy.name, scene.objects.iter().map(|o| o.name.as_str()));
            copy.transform.translation = placement::place_object(
                scene,
                Some(state.selected_object),
                placement::bounding_radius(&copy),
            );
            state.scene.objects.push(copy);
            state.selected_object = state.scene.objects.len() - 1;
            state.focus = Focus::Object;
        }
        if ui
            .add_enabled(has, egui::Button::new("delete"))
            .on_hover_text("Remove the selected object (Ctrl+Z brings it back).")
            .clicked()
        {
            state.scene.objects.remove(state.selected_object);
            state.clamp_selection();
        }
    });
    // Only while the object is what is selected: with a light selected, the field would
    // rename an object the list does not show as selected.
    let object = match state.focus {
        Focus::Object => state.scene.objects.get_mut(state.selected_object),
        Focus::Light => None,
    };
    if let Some(object) = object {
        ui.horizontal(|ui| {
            let label = ui.label("object name");
            ui.text_edit_singleline(&mut object.name)
                .labelled_by(label.id)
                .on_hover_text("Rename the selected object.");
        });
    }
    wants_obj
}

/// Adds an object beside the selection (or in front of the camera), where it overlaps nothing
/// and is in view, named "sphere", "sphere 2"…
fn add_object(state: &mut AppState, name: &str, mesh: MeshKind) {
    let scene = &state.scene;
    let anchor = (state.selected_object < scene.objects.len()).then_some(state.selected_object);
    let material = anchor
        .map(|i| scene.objects[i].material.clone())
        .unwrap_or_default();
    let mut object = Object {
        name: numbered_name(name, scene.objects.iter().map(|o| o.name.as_str())),
        mesh,
        transform: Transform::default(),
        material,
        ..Object::default()
    };
    object.transform.translation =
        placement::place_object(scene, anchor, placement::bounding_radius(&object));
    state.scene.objects.push(object);
    state.selected_object = state.scene.objects.len() - 1;
    state.focus = Focus::Object;
}

fn lights(ui: &mut Ui, state: &mut AppState) {
    ui.label("Lights")
        .on_hover_text("Click one to edit it in the Light section.");
    for i in 0..state.scene.lights.len() {
        let selected = state.focus == Focus::Light && state.selected_light == i;
        ui.horizontal(|ui| {
            let light = &mut state.scene.lights[i];
            ui.checkbox(&mut light.enabled, "")
                .on_hover_text("Switch this light on or off.");
            let kind = format!("{:?}", light.kind).to_lowercase();
            if ui
                .selectable_label(selected, format!("light {} · {kind}", i + 1))
                .clicked()
            {
                state.selected_light = i;
                state.focus = Focus::Light;
            }
        });
    }
    ui.horizontal(|ui| {
        let full = state.scene.lights.len() >= MAX_LIGHTS;
        if ui
            .add_enabled(!full, egui::Button::new("add light"))
            .on_hover_text(
                "Add a grey light at half intensity in front of and above the selection, so it \
                 lights the side you see.",
            )
            .on_disabled_hover_text(format!(
                "The scene has {MAX_LIGHTS} lights, as many as the shaders take: delete one to \
                 add another."
            ))
            .clicked()
        {
            let target = placement::focus_point(&state.scene, Some(state.selected_object));
            let light = placement::new_light(&state.scene, target);
            state.scene.lights.push(light);
            state.selected_light = state.scene.lights.len() - 1;
            state.focus = Focus::Light;
        }
        let has = state.selected_light < state.scene.lights.len();
        if ui
            .add_enabled(has, egui::Button::new("delete light"))
            .on_hover_text("Remove the selected light (Ctrl+Z brings it back).")
            .clicked()
        {
            state.scene.lights.remove(state.selected_light);
            state.clamp_selection();
        }
    });
}
