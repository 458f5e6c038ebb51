//! The "Shadow map" window: the selected light's shadow map as a depth image (one of a point
//! light's six cube faces at a time), with a legend that says which distances black and white
//! stand for. It says plainly when there is nothing to show, and why.

use egui::Ui;

use crate::app::open_windows::WindowId;
use crate::app::state::AppState;
use crate::app::window::{AppContext, AppRequest, AppWindow};
use crate::render::shadow_preview::DepthShading;
use crate::scene::{
    Bounds, LightKind, LightView, Projection, ShadowTechnique, layer_count, light_views,
};

/// A point light's faces, in `scene::CUBE_FACES` order (the renderer's layer order).
pub const FACE_NAMES: [&str; 6] = ["+X", "−X", "+Y", "−Y", "+Z", "−Z"];

/// The side the image is shown at, in points.
const SHOWN_SIDE: f32 = 256.0;

/// The window. Its choices (the face, the shading) are the user's and persist with the rest
/// (`AppState::shadow_map_face`, `shadow_map_inverted`): the view draws the face it shows.
#[derive(Default)]
pub struct ShadowMapWindow;

impl AppWindow for ShadowMapWindow {
    fn id(&self) -> WindowId {
        WindowId::ShadowMap
    }

    fn show(
        &mut self,
        ui: &mut Ui,
        open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest> {
        let subject = subject(cx.state);
        let image = match (&subject, cx.gpu) {
            (Ok(s), Some(gpu)) => {
                let maps = gpu.shadow_maps(s.light);
                let layer = maps.as_ref().map_or(0, |(_, first)| first + s.face as u32);
                gpu.shadow_map_image(
                    maps.as_ref().map(|(view, _)| view),
                    layer,
                    shading(cx.state),
                )
            }
            (Ok(_), None) => Err("No wgpu renderer: there are no shadow maps.".to_owned()),
            (Err(_), _) => Ok(None),
        };
        let area = cx.view.area;
        egui::Window::new(self.id().name())
            .open(open)
            .default_pos(area.right_top() + egui::vec2(-300.0, 40.0))
            .constrain_to(area)
            .resizable(false)
            .show(ui.ctx(), |ui| contents(ui, cx.state, &subject, &image));
        None
    }
}

/// The map the window shows: the selected light's, one face of it.
#[derive(Clone, Debug, PartialEq)]
pub struct ShadowMapSubject {
    pub light: usize,
    pub kind: LightKind,
    /// Which of the light's layers (a cube face for a point light, else 0).
    pub face: usize,
    pub view: LightView,
}

/// What the window has to show for `state`, or why there is nothing (a sentence for the user).
pub fn subject(state: &AppState) -> Result<ShadowMapSubject, String> {
    let scene = &state.scene;
    if scene.settings.shadows.technique == ShadowTechnique::Off {
        return Err("Shadows are off: choose \"shadow maps\" in the Shadows section.".into());
    }
    let casting = |l: &crate::scene::Light| l.enabled && l.casts_shadows;
    if !scene.lights.iter().any(casting) {
        return Err("No light casts shadows: tick \"casts shadows\" on a light.".into());
    }
    let Some(light) = scene.lights.get(state.selected_light) else {
        return Err("No light is selected.".into());
    };
    if !casting(light) {
        let why = if light.enabled {
            "casts no shadows"
        } else {
            "is off"
        };
        return Err(format!(
            "Light {} {why}: select a light that casts shadows (in the Scene list or the view).",
            state.selected_light + 1
        ));
    }
    let Some(bounds) = Bounds::of_scene(scene) else {
        return Err("The scene has no objects: there is nothing to cast a shadow.".into());
    };
    let views = light_views(light, &bounds);
    let face = state.shadow_map_face.min(views.len().saturating_sub(1));
    let Some(view) = views.get(face).copied() else {
        return Err("This light has no shadow-map view.".into());
    };
    Ok(ShadowMapSubject {
        light: state.selected_light,
        kind: light.kind,
        face,
        view,
    })
}

/// How depth is shown, from the user's choice.
pub fn shading(state: &AppState) -> DepthShading {
    if state.shadow_map_inverted {
        DepthShading::NearLight
    } else {
        DepthShading::NearDark
    }
}

/// The window's body. `image` is the map drawn as grey (`Ok(None)`: the renderer has no map to
/// show yet; `Err`: drawing it failed, and why).
fn contents(
    ui: &mut Ui,
    state: &mut AppState,
    subject: &Result<ShadowMapSubject, String>,
    image: &Result<Option<egui::TextureId>, String>,
) {
    let subject = match subject {
        Ok(s) => s,
        Err(why) => {
            ui.label(why);
            return;
        }
    };
    ui.label(format!(
        "Light {} · {} · {}",
        subject.light + 1,
        subject.kind.label(),
        match subject.view.projection {
            Projection::Orthographic => "orthographic map fitted to the scene",
            Projection::Perspective if subject.kind == LightKind::Point => "cube map, six faces",
            Projection::Perspective => "perspective map from the cone",
        }
    ));
    if layer_count(subject.kind) > 1 {
        ui.horizontal(|ui| {
            ui.label("face")
                .on_hover_text("A point light renders six maps, one per cube face.");
            for (i, name) in FACE_NAMES.into_iter().enumerate() {
                ui.selectable_value(&mut state.shadow_map_face, i, name)
                    .on_hover_text(format!("The face that looks along {name} from the light."));
            }
        });
    }
    ui.checkbox(&mut state.shadow_map_inverted, "invert (near light)")
        .on_hover_text("Show near as light and far as dark instead.");
    match image {
        Ok(Some(texture)) => {
            ui.add(egui::Image::new(egui::load::SizedTexture::new(
                *texture,
                egui::vec2(SHOWN_SIDE, SHOWN_SIDE),
            )))
            .on_hover_text(
                "What the light sees, as depth: a pixel is in shadow where the surface is \
                 farther from the light than what is stored here (plus the bias).",
            );
        }
        Ok(None) => {
            ui.weak("The renderer has not drawn this light's shadow map yet.");
        }
        Err(why) => {
            ui.colored_label(ui.visuals().error_fg_color, why);
        }
    }
    legend(ui, &subject.view, shading(state));
}

/// A grey ramp from black to white, with the distances its ends stand for.
fn legend(ui: &mut Ui, view: &LightView, shading: DepthShading) {
    let (near, far, from) = match view.projection {
        // Orthographic depth: 0 at the near plane, 1 at the far one.
        Projection::Orthographic => (view.near, view.far, "from the map's plane behind the scene"),
        // distance / far: 0 at the light itself.
        Projection::Perspective => (0.0, view.far, "from the light"),
    };
    let (dark, light) = match shading {
        DepthShading::NearDark => (near, far),
        DepthShading::NearLight => (far, near),
    };
    ui.horizontal(|ui| {
        ui.label(format!("{dark:.2}"));
        let (rect, _) = ui.allocate_exact_size(egui::vec2(160.0, 12.0), egui::Sense::hover());
        let steps = 16;
        for i in 0..steps {
            let grey = (255.0 * i as f32 / (steps - 1) as f32) as u8;
            let x0 = rect.left() + rect.width() * i as f32 / steps as f32;
            let x1 = rect.left() + rect.width() * (i + 1) as f32 / steps as f32;
            ui.painter().rect_filled(
                egui::Rect::from_x_y_ranges(x0..=x1, rect.y_range()),
                0.0,
                egui::Color32::from_gray(grey),
            );
        }
        ui.label(format!("{light:.2} units"));
    })
    .response
    .on_hover_text(format!(
        "Stored depth is linear: black and white are these distances {from} ({}).",
        shading.label()
    ));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    #[test]
    fn the_window_says_why_there_is_nothing_to_show() {
        let mut state = AppState::with_scene(Scene::default());
        state.scene.settings.shadows.technique = ShadowTechnique::Off;
        assert!(
            subject(&state)
                .expect_err("off")
                .contains("Shadows are off")
        );
        state.scene.settings.shadows.technique = ShadowTechnique::Map;
        for light in &mut state.scene.lights {
            light.casts_shadows = false;
        }
        assert!(
            subject(&state)
                .expect_err("none casts")
                .contains("No light casts shadows")
        );
        state.scene.lights[0].casts_shadows = true;
        state.scene.lights[0].kind = LightKind::Point;
        state.shadow_map_face = 9;
        let shown = subject(&state).expect("a point light with a map");
        // Out of range faces are clamped to the last (−Z).
        assert_eq!(shown.face, 5);
    }
}
