//! The Shadows section: the shadow-map technique and its settings (bias, filtering, the depth
//! pass's culling), with tooltips that say what goes wrong when each is set badly.

use egui::Ui;

use crate::app::open_windows::WindowId;
use crate::app::state::AppState;
use crate::app::widgets;
use crate::app::window::{AppContext, AppRequest, Section};
use crate::scene::{PcfKernel, SHADOW_RESOLUTIONS, ShadowCull, ShadowSettings, ShadowTechnique};

/// The largest bias the sliders offer, in light-depth units (0 near plane, 1 far plane).
pub const MAX_BIAS: f32 = 0.1;
/// The smallest bias above 0 the logarithmic sliders step to.
const SMALLEST_BIAS: f64 = 1e-5;

pub const TECHNIQUE_TIP: &str = "Shadow maps: each casting light first renders the scene's \
depth from where it stands; a point is in shadow when something nearer the light is stored \
there. A directional light has one orthographic map, a spot one perspective map, a point light \
six (a cube).";

pub const CONSTANT_BIAS_TIP: &str = "Added to every depth before it is compared with the map. \
Too little: shadow acne, a lit surface shadows itself in stripes because the map's texels are \
coarser than the surface. Too much: peter-panning, shadows come loose from their casters \
(objects seem to float).";

pub const SLOPE_BIAS_TIP: &str = "Bias per unit of tan θ (θ between N and L, tan θ clamped to \
10): surfaces the light grazes get more, where acne is worst. Too little: stripes of acne on \
slopes; too much: shadows detach from their casters (peter-panning).";

pub const CULL_TIP: &str = "Which faces the depth pass leaves out. Back faces: the usual. Front \
faces: the map stores the back of closed objects, so a lit surface never compares against \
itself (no acne on it) but light leaks where objects touch the ground. None: both sides, for \
open meshes such as the plane and the teapot. The Utah teapot is open (a ring-shaped gap under \
its lid): seen through the gap only the inside of its far wall, just above the floor, stops \
the light, so with back faces culled its shadow has a bright ring, and with none a bias larger \
than that short distance lets thin streaks of light into it; keep the bias small there.";

pub const KERNEL_TIP: &str = "Percentage-closer filtering: how the map comparisons around a \
lookup are weighted. Hard is one (aliased stair steps, what the ray-traced reference shows); \
3×3 and 5×5 ramp the edge smoothly over 3 and 5 texels, in 4 and 9 filtered taps (each weighs \
2×2 texels' comparisons); Poisson takes 16 filtered taps on a disc.";

pub const RESOLUTION_TIP: &str = "Side of each shadow map in texels. Larger maps give sharper \
edges and less acne for more memory and depth-pass time (a point light renders six).";

pub struct ShadowsSection;

impl Section for ShadowsSection {
    fn key(&self) -> &'static str {
        "Shadows"
    }

    fn open_at_first(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        contents(ui, cx.state, cx.view.max_texture_side);
        None
    }
}

/// The section's body. `max_texture_side` is the device's limit (0 without a GPU: nothing
/// refused).
fn contents(ui: &mut Ui, state: &mut AppState, max_texture_side: u32) {
    let casting = state
        .scene
        .lights
        .iter()
        .filter(|l| l.enabled && l.casts_shadows)
        .count();
    let shadows = &mut state.scene.settings.shadows;
    ui.horizontal(|ui| {
        ui.label("technique")
            .on_hover_text(TECHNIQUE_TIP)
            .on_disabled_hover_text(TECHNIQUE_TIP);
        for technique in ShadowTechnique::ALL {
            let label = match technique {
                ShadowTechnique::Off => "off",
                ShadowTechnique::Map => "shadow maps",
            };
            ui.radio_value(&mut shadows.technique, technique, label)
                .on_hover_text(TECHNIQUE_TIP)
                .on_disabled_hover_text(TECHNIQUE_TIP);
        }
    });
    let on = shadows.technique == ShadowTechnique::Map;
    if on && casting == 0 {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            "No light casts shadows: tick \"casts shadows\" on a light.",
        );
    }
    ui.add_enabled_ui(on, |ui| settings(ui, shadows, max_texture_side));
    widgets::window_toggle(
        ui,
        &mut state.windows,
        WindowId::ShadowMap,
        "show shadow map",
    )
    .on_hover_text(
        "Open a window with the selected light's shadow map as a depth image (near dark, \
             far light); its frustum is drawn in the view while shadows are on.",
    );
}

fn settings(ui: &mut Ui, shadows: &mut ShadowSettings, max_texture_side: u32) {
    resolution(ui, shadows, max_texture_side);
    ui.add(
        egui::Slider::new(&mut shadows.constant_bias, 0.0..=MAX_BIAS)
            .clamping(egui::SliderClamping::Edits)
            .logarithmic(true)
            .smallest_positive(SMALLEST_BIAS)
            .max_decimals(5)
            .text("constant bias"),
    )
    .on_hover_text(CONSTANT_BIAS_TIP)
    .on_disabled_hover_text(CONSTANT_BIAS_TIP);
    ui.add(
        egui::Slider::new(&mut shadows.slope_bias, 0.0..=MAX_BIAS)
            .clamping(egui::SliderClamping::Edits)
            .logarithmic(true)
            .smallest_positive(SMALLEST_BIAS)
            .max_decimals(5)
            .text("slope bias"),
    )
    .on_hover_text(SLOPE_BIAS_TIP)
    .on_disabled_hover_text(SLOPE_BIAS_TIP);
    ui.horizontal(|ui| {
        ui.label("PCF")
            .on_hover_text(KERNEL_TIP)
            .on_disabled_hover_text(KERNEL_TIP);
        for kernel in PcfKernel::ALL {
            let taps = kernel.taps();
            let tip = format!(
                "{taps} tap{} per lookup. {KERNEL_TIP}",
                if taps == 1 { "" } else { "s" }
            );
            ui.selectable_value(&mut shadows.kernel, kernel, kernel_label(kernel))
                .on_hover_text(&tip)
                .on_disabled_hover_text(&tip);
        }
    });
    ui.horizontal(|ui| {
        ui.label("depth pass culls")
            .on_hover_text(CULL_TIP)
            .on_disabled_hover_text(CULL_TIP);
        for cull in ShadowCull::ALL {
            ui.radio_value(&mut shadows.cull, cull, cull_label(cull))
                .on_hover_text(CULL_TIP)
                .on_disabled_hover_text(CULL_TIP);
        }
    });
}

/// The map side as a combo of the powers of two the renderer accepts; sides beyond the
/// device's limit are shown, refused, with the reason.
fn resolution(ui: &mut Ui, shadows: &mut ShadowSettings, max_texture_side: u32) {
    let sides = resolutions();
    egui::ComboBox::from_label("map resolution")
        .selected_text(format!("{0} × {0}", shadows.resolution))
        .show_ui(ui, |ui| {
            for side in sides {
                let fits = max_texture_side == 0 || side <= max_texture_side;
                let item = ui
                    .add_enabled(
                        fits,
                        egui::Button::selectable(
                            shadows.resolution == side,
                            format!("{side} × {side}"),
                        ),
                    )
                    .on_disabled_hover_text(format!(
                        "This device's textures are at most {max_texture_side} texels wide."
                    ));
                if item.clicked() {
                    shadows.resolution = side;
                }
            }
        })
        .response
        .on_hover_text(RESOLUTION_TIP)
        .on_disabled_hover_text(RESOLUTION_TIP);
}

/// Every side the renderer accepts, smallest first.
pub fn resolutions() -> Vec<u32> {
    std::iter::successors(Some(*SHADOW_RESOLUTIONS.start()), |s| s.checked_mul(2))
        .take_while(|s| SHADOW_RESOLUTIONS.contains(s))
        .collect()
}

pub fn kernel_label(kernel: PcfKernel) -> &'static str {
    match kernel {
        PcfKernel::Hard => "hard",
        PcfKernel::Box3 => "3×3",
        PcfKernel::Box5 => "5×5",
        PcfKernel::Poisson => "Poisson",
    }
}

pub fn cull_label(cull: ShadowCull) -> &'static str {
    match cull {
        ShadowCull::Back => "back",
        ShadowCull::Front => "front",
        ShadowCull::None => "none",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_combo_offers_every_power_of_two_from_256_to_4096() {
        assert_eq!(resolutions(), [256, 512, 1024, 2048, 4096]);
    }
}
