//! The Environment section: which environment lights the scene (none, the procedural sky, a
//! shipped HDRI or a file), its intensity and turn about +Y, and whether the background shows
//! it (blurred) or the solid colour. It edits `settings.environment` in place, so undo and the
//! autosave see its edits as any other setting's. A file is checked by loading it before it
//! is used: one that will not load is reported and the setting stays as it was.

use std::path::{Path, PathBuf};

use egui::Ui;

use crate::app::file_dialog::FilePurpose;
use crate::app::messages::Messages;
use crate::app::state::AppState;
use crate::app::window::{AppContext, AppRequest, Section};
use crate::scene::environment::{
    BACKGROUND_BLUR_RANGE, EnvironmentBackground, EnvironmentError, EnvironmentSettings,
    EnvironmentSource, INTENSITY_RANGE, IrradianceMethod, LoadedEnvironment, ROTATION_RANGE,
    ShippedEnvironment, SpecularMethod, environment_from_bytes, load_environment,
};

pub struct EnvironmentSection;

impl Section for EnvironmentSection {
    fn key(&self) -> &'static str {
        "Environment"
    }

    fn title(&self, state: &AppState) -> String {
        format!(
            "Environment: {}",
            source_label(&state.scene.settings.environment.source)
        )
    }

    fn open_at_first(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        let wants_file = contents(ui, &mut cx.state.scene.settings.environment);
        if cx.state.scene.settings.environment.is_on() {
            compare_button(ui, &mut cx.state.split_view);
        }
        wants_file.then_some(AppRequest::AskFile(FilePurpose::OpenEnvironment))
    }
}

/// Switches the view to the split-sum vs Monte Carlo reference difference: the difference
/// view with B the traced reference, which integrates the environment by Monte Carlo.
fn compare_button(ui: &mut Ui, split: &mut crate::app::split_view::SplitView) {
    use crate::app::split_view::{SecondSide, ViewMode};
    if ui
        .button("compare with the Monte Carlo reference")
        .on_hover_text("Show |split sum − Monte Carlo| per pixel as a heat map: the difference view with B the traced CPU reference, which integrates the environment through each model's own BRDF, its rays traced against the scene. The Split view section shows the noise and the mean and worst difference.")
        .clicked()
    {
        split.mode = ViewMode::Difference;
        split.second_side = SecondSide::TracedReference;
    }
}

/// The source's name as the combo and the header show it.
pub fn source_label(source: &EnvironmentSource) -> String {
    match source {
        EnvironmentSource::None => NONE.to_owned(),
        EnvironmentSource::Sky => SKY.to_owned(),
        EnvironmentSource::Shipped(shipped) => shipped_label(*shipped).to_owned(),
        EnvironmentSource::File(path) => path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into(),
        ),
    }
}

const NONE: &str = "None";
const SKY: &str = "Procedural sky";
/// The combo's entry that asks for a file.
pub const FILE_ENTRY: &str = "File…";
const IRRADIANCE_TIP: &str = "How the environment's diffuse light E(N) is computed: the cube \
    convolved over every texel (exact), or 9 spherical-harmonic coefficients (smooth, but they \
    ring under a sun or studio lights: compare the two in the env-diffuse term view).";

const SPECULAR_TIP: &str = "How a model's environment specular is found. Prefiltered: one \
    lookup of a map blurred ahead by the lobe as it is at N = V (the split sum for \
    Cook–Torrance): cheap, but round where the true lobe is narrower across the plane of \
    incidence and cut by the horizon. Sampled lobe: 64 directions drawn from the model's own \
    lobe at each pixel (filtered importance sampling): the lobe's true shape, closer to the \
    traced reference under broad light (lobby, sunset, park), but 64 samples alias under a few \
    small intense lights (studio, the sky's sun), and it costs far more. Compare both in the \
    split view against the traced reference.";

/// A shipped environment's name in the combo: "Studio".
pub fn shipped_label(shipped: ShippedEnvironment) -> &'static str {
    match shipped {
        ShippedEnvironment::Studio => "Studio",
        ShippedEnvironment::Sunset => "Sunset",
        ShippedEnvironment::Park => "Park",
        ShippedEnvironment::Sky => "Sky (photo)",
        ShippedEnvironment::Lobby => "Lobby",
    }
}

/// One sentence on where the active environment comes from.
fn active_line(source: &EnvironmentSource) -> String {
    match source {
        EnvironmentSource::None => "Active: none, only the scene's lights.".to_owned(),
        EnvironmentSource::Sky => {
            "Active: the procedural sky (a gradient and a sun disc, no file).".to_owned()
        }
        EnvironmentSource::Shipped(s) => format!(
            "Active: {}, {}.exr from Poly Haven (CC0), 512×256, built in.",
            shipped_label(*s),
            s.name()
        ),
        EnvironmentSource::File(path) => format!("Active: the file {}.", path.display()),
    }
}

/// The section's controls. Returns true when "File…" was chosen: the caller asks for the file
/// and passes it to [`use_file`].
fn contents(ui: &mut Ui, env: &mut EnvironmentSettings) -> bool {
    let wants_file = source_combo(ui, &mut env.source);
    ui.label(egui::RichText::new(active_line(&env.source)).small().weak());
    let on = env.is_on();
    ui.add_enabled_ui(on, |ui| {
        ui.horizontal(|ui| {
            // About 1 % of the value per point dragged, so 0.01 and 500 are both in reach.
            let speed = (f64::from(env.intensity) * 0.01).max(0.001);
            let field = ui
                .add(
                    egui::DragValue::new(&mut env.intensity)
                        .range(INTENSITY_RANGE)
                        .speed(speed)
                        .max_decimals(3)
                        .prefix("× "),
                )
                .on_hover_text(INTENSITY_TIP)
                .on_disabled_hover_text(OFF_TIP);
            crate::app::widgets::name_for_screen_readers(ui, &field, "intensity");
            ui.label("intensity").on_hover_text(INTENSITY_TIP);
        });
        ui.add(
            egui::Slider::new(&mut env.rotation_deg, ROTATION_RANGE)
                .clamping(egui::SliderClamping::Always)
                .max_decimals(1)
                .suffix("°")
                .text("rotation"),
        )
        .on_hover_text(ROTATION_TIP)
        .on_disabled_hover_text(OFF_TIP);
        ui.horizontal(|ui| {
            ui.label("background").on_hover_text(BACKGROUND_TIP);
            ui.radio_value(&mut env.background, EnvironmentBackground::Colour, "colour")
                .on_hover_text(COLOUR_TIP);
            ui.radio_value(
                &mut env.background,
                EnvironmentBackground::Environment,
                "environment",
            )
            .on_hover_text(SHOW_TIP);
        });
        let shown = env.background == EnvironmentBackground::Environment;
        ui.add_enabled(
            shown,
            egui::Slider::new(&mut env.background_blur, BACKGROUND_BLUR_RANGE)
                .clamping(egui::SliderClamping::Always)
                .max_decimals(2)
                .text("blur"),
        )
        .on_hover_text(BLUR_TIP)
        .on_disabled_hover_text(BLUR_OFF_TIP);
        ui.horizontal(|ui| {
            ui.label("diffuse from").on_hover_text(IRRADIANCE_TIP);
            for method in IrradianceMethod::ALL {
                ui.radio_value(&mut env.irradiance, method, method.label())
                    .on_hover_text(IRRADIANCE_TIP);
            }
        });
        egui::ComboBox::from_label("specular from")
            .selected_text(env.specular.label())
            .show_ui(ui, |ui| {
                for method in SpecularMethod::ALL {
                    ui.selectable_value(&mut env.specular, method, method.label())
                        .on_hover_text(SPECULAR_TIP);
                }
            })
            .response
            .on_hover_text(SPECULAR_TIP);
    });
    wants_file
}

/// The source combo; true when "File…" was chosen.
fn source_combo(ui: &mut Ui, source: &mut EnvironmentSource) -> bool {
    let mut wants_file = false;
    egui::ComboBox::from_label("source")
        .selected_text(source_label(source))
        .show_ui(ui, |ui| {
            ui.selectable_value(source, EnvironmentSource::None, NONE)
                .on_hover_text("No environment: the scene is lit by its lights alone.");
            ui.selectable_value(source, EnvironmentSource::Sky, SKY)
                .on_hover_text(
                    "A built-in sky: a pale horizon, a blue zenith, a darker ground and a sun \
                     35° up.",
                );
            for shipped in ShippedEnvironment::ALL {
                ui.selectable_value(
                    source,
                    EnvironmentSource::Shipped(shipped),
                    shipped_label(shipped),
                )
                .on_hover_text(format!(
                    "Poly Haven's {} HDRI (CC0), 512×256, shipped with shadelab.",
                    shipped.name()
                ));
            }
            if let EnvironmentSource::File(path) = source {
                // The file in use stays listed, chosen.
                let _ = ui
                    .selectable_label(true, source_label(&EnvironmentSource::File(path.clone())))
                    .on_hover_text(path.display().to_string());
            }
            if ui
                .selectable_label(false, FILE_ENTRY)
                .on_hover_text(
                    "Open an equirectangular .hdr or .exr image (width twice the height).",
                )
                .clicked()
            {
                wants_file = true;
            }
        })
        .response
        .on_hover_text(SOURCE_TIP);
    wants_file
}

/// Uses the environment file at `path` once it loads; one that does not is reported to
/// `messages` (the error names the file) and the scene's setting stays as it was. Loaded here,
/// on the UI thread, as an OBJ mesh is: a file is at most 4096×2048 texels.
pub fn use_file(state: &mut AppState, messages: &mut Messages, path: PathBuf) {
    let loaded = load_environment(&path);
    take(state, messages, &path, loaded);
}

/// As [`use_file`], for a file a browser's picker handed over (`path` is its name). Returns
/// whether it was taken.
pub fn use_bytes(state: &mut AppState, messages: &mut Messages, path: &Path, bytes: &[u8]) -> bool {
    let loaded = environment_from_bytes(bytes, path);
    take(state, messages, path, loaded)
}

fn take(
    state: &mut AppState,
    messages: &mut Messages,
    path: &Path,
    loaded: Result<LoadedEnvironment, EnvironmentError>,
) -> bool {
    match loaded {
        Ok(loaded) => {
            let image = &loaded.image;
            let mut note = format!(
                "Environment {}: {}×{} texels.",
                path.display(),
                image.width,
                image.height
            );
            if loaded.negatives_clamped > 0 {
                note.push_str(&format!(
                    " {} negative channel values (lossy compression's ringing) were set to 0.",
                    loaded.negatives_clamped
                ));
            }
            messages.info(note);
            state.scene.settings.environment.source = EnvironmentSource::File(path.to_owned());
            true
        }
        Err(e) => {
            messages.error(e.to_string());
            false
        }
    }
}

const SOURCE_TIP: &str = "Where the light from all around comes from: none, the built-in sky, a \
shipped HDRI, or an equirectangular .hdr/.exr file of your own.";

const INTENSITY_TIP: &str = "Multiplies the environment's radiance, for its lighting and its \
background alike (drag: about 1 % of the value per point).";

const ROTATION_TIP: &str = "Turns the environment about the vertical (+Y) axis, counter-clockwise \
seen from above, so its bright parts light the scene from another side.";

const BACKGROUND_TIP: &str = "What is drawn where no object covers the view.";

const COLOUR_TIP: &str = "The scene's solid background colour, as without an environment.";

const SHOW_TIP: &str = "The environment itself, scaled by its intensity and turned with it.";

const BLUR_TIP: &str = "Blurs the background as a GGX lobe would, of perceptual roughness \
this value (α = blur²): 0 sharp, 1 the widest.";

const BLUR_OFF_TIP: &str = "Blur applies only when the background shows the environment.";

const OFF_TIP: &str = "Choose an environment above first.";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_source_has_a_distinct_label() {
        let mut labels: Vec<String> = [EnvironmentSource::None, EnvironmentSource::Sky]
            .into_iter()
            .chain(ShippedEnvironment::ALL.map(EnvironmentSource::Shipped))
            .map(|s| source_label(&s))
            .collect();
        labels.push(FILE_ENTRY.to_owned());
        let count = labels.len();
        labels.sort();
        labels.dedup();
        assert_eq!(labels.len(), count, "{labels:?}");
        assert_eq!(
            source_label(&EnvironmentSource::File("/a/b/hall.exr".into())),
            "hall.exr"
        );
    }
}
