//! The Ambient occlusion section: SSAO on or off and its settings, with tooltips that say what
//! a screen-space method cannot see.

use egui::Ui;

use crate::app::state::AppState;
use crate::app::window::{AppContext, AppRequest, Section};
use crate::scene::{AO_BLUR, AO_SAMPLES, AoResolution, AoTarget, AoTechnique};

pub const TECHNIQUE_TIP: &str = "Screen-space ambient occlusion: around each pixel's surface \
point, samples in the hemisphere above it are tested against the depth of what the camera \
sees. It misses what the camera does not see: geometry off screen, and geometry hidden behind \
the first surface, occludes nothing. Where a near object stands in front of a far one, the far \
one gets a dark halo around the near one's outline.";

pub const RADIUS_TIP: &str = "How far away an occluder still counts, in scene units. Larger \
radii darken wider creases but show SSAO's halos around outlines more.";

pub const INTENSITY_TIP: &str = "How strongly occlusion darkens: drawn = 1 − intensity × \
(1 − AO). 1 is the AO factor itself, 0 no darkening.";

pub const SAMPLES_TIP: &str = "Hemisphere samples per pixel. Few samples leave noise (which \
the blur hides); more cost time in the AO pass.";

pub const BLUR_TIP: &str = "Radius in SSAO's pixels of the depth-aware blur that smooths \
SSAO's noise without blurring across edges (at half resolution a pixel is 2×2 of the view's). \
0: no blur, the raw samples.";

pub const RESOLUTION_TIP: &str = "Where SSAO estimates and blurs the occlusion. Half: at every \
second pixel along each axis, the normal/depth pre-pass included, each pixel taking a quarter \
of the samples (the blur gathers them again), well under a third of full's cost in all. The \
lit pass fills every pixel from its four nearest as it reads them, counting only those on the \
pixel's own surface, so outlines stay sharp; creases narrower than two pixels come out a \
little softer. Full: every pixel, the reference to compare with, at about three times the \
cost or more.";

pub const TARGET_TIP: &str = "Ambient only: AO estimates how much of the light from everywhere \
reaches a point, which is what the ambient term stands for. All terms darkens diffuse and \
specular too: not physical (direct light is blocked by shadows, not AO), but a stronger look \
that many games use.";

pub struct AmbientOcclusionSection;

impl Section for AmbientOcclusionSection {
    fn key(&self) -> &'static str {
        "Ambient occlusion"
    }

    fn open_at_first(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        contents(ui, cx.state);
        None
    }
}

fn contents(ui: &mut Ui, state: &mut AppState) {
    let ao = &mut state.scene.settings.ambient_occlusion;
    ui.horizontal(|ui| {
        ui.label("technique")
            .on_hover_text(TECHNIQUE_TIP)
            .on_disabled_hover_text(TECHNIQUE_TIP);
        for technique in AoTechnique::ALL {
            let label = match technique {
                AoTechnique::Off => "off",
                AoTechnique::Ssao => "SSAO",
            };
            ui.radio_value(&mut ao.technique, technique, label)
                .on_hover_text(TECHNIQUE_TIP)
                .on_disabled_hover_text(TECHNIQUE_TIP);
        }
    });
    ui.add_enabled_ui(ao.technique == AoTechnique::Ssao, |ui| {
        ui.add(
            egui::Slider::new(&mut ao.radius, 0.01..=5.0)
                .clamping(egui::SliderClamping::Edits)
                .logarithmic(true)
                .max_decimals(3)
                .text("radius")
                .suffix(" units"),
        )
        .on_hover_text(RADIUS_TIP)
        .on_disabled_hover_text(RADIUS_TIP);
        ui.add(
            egui::Slider::new(&mut ao.intensity, 0.0..=1.0)
                .clamping(egui::SliderClamping::Edits)
                .max_decimals(2)
                .text("intensity"),
        )
        .on_hover_text(INTENSITY_TIP)
        .on_disabled_hover_text(INTENSITY_TIP);
        ui.add(
            egui::Slider::new(&mut ao.samples, AO_SAMPLES)
                .clamping(egui::SliderClamping::Edits)
                .logarithmic(true)
                .text("samples"),
        )
        .on_hover_text(SAMPLES_TIP)
        .on_disabled_hover_text(SAMPLES_TIP);
        ui.add(
            egui::Slider::new(&mut ao.blur, AO_BLUR)
                .clamping(egui::SliderClamping::Edits)
                .text("blur")
                .suffix(" px"),
        )
        .on_hover_text(BLUR_TIP)
        .on_disabled_hover_text(BLUR_TIP);
        ui.horizontal(|ui| {
            ui.label("resolution")
                .on_hover_text(RESOLUTION_TIP)
                .on_disabled_hover_text(RESOLUTION_TIP);
            for resolution in AoResolution::ALL {
                ui.radio_value(&mut ao.resolution, resolution, resolution.name())
                    .on_hover_text(RESOLUTION_TIP)
                    .on_disabled_hover_text(RESOLUTION_TIP);
            }
        });
        ui.horizontal(|ui| {
            ui.label("applies to")
                .on_hover_text(TARGET_TIP)
                .on_disabled_hover_text(TARGET_TIP);
            ui.radio_value(&mut ao.applies_to, AoTarget::Ambient, "ambient only")
                .on_hover_text(TARGET_TIP)
                .on_disabled_hover_text(TARGET_TIP);
            ui.radio_value(
                &mut ao.applies_to,
                AoTarget::All,
                "all terms (not physical)",
            )
            .on_hover_text(TARGET_TIP)
            .on_disabled_hover_text(TARGET_TIP);
        });
    });
}
