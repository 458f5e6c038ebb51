//! The help window: every key and mouse binding.

use super::input::bindings;
use super::open_windows::WindowId;
use super::side_tab::SideTab;
use super::window::{AppContext, AppRequest, AppWindow};
use crate::scene::ToneOperator;

/// The help window (F1, or "help" in the top bar).
#[derive(Default)]
pub struct HelpWindow;

impl AppWindow for HelpWindow {
    fn id(&self) -> WindowId {
        WindowId::Help
    }

    fn show(
        &mut self,
        ui: &mut egui::Ui,
        open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest> {
        window(ui.ctx(), open, cx.view.area);
        None
    }
}

/// The widest the window gets, in points.
const MAX_WIDTH: f32 = 600.0;
/// Its distance from the edges of the area it is kept in.
const MARGIN: f32 = 16.0;

/// The window, inside `area` (below the top bar, so it never covers the menus). Its width is
/// fixed, so the title bar and the body are one width: the bindings' long lines wrap in their
/// column instead of widening the body past the title bar, and what does not fit the height
/// scrolls.
fn window(ctx: &egui::Context, open: &mut bool, area: egui::Rect) {
    let width = MAX_WIDTH.min(area.width() - 2.0 * MARGIN).max(200.0);
    egui::Window::new(WindowId::Help.name())
        .open(open)
        .default_pos(area.left_top() + egui::vec2(MARGIN, MARGIN))
        .constrain_to(area)
        .resizable(false)
        .collapsible(false)
        .min_width(width)
        .max_width(width)
        .show(ctx, |ui| {
            // The title bar and the frame take about this much of the area's height.
            const CHROME: f32 = 48.0;
            let height = area.height() - 2.0 * MARGIN - CHROME;
            // As tall as the area allows (egui would otherwise stop a scrolled area short).
            egui::ScrollArea::vertical()
                .max_height(height)
                .min_scrolled_height(height)
                .auto_shrink([false, true])
                .show(ui, |ui| {
                    // The scroll bar's room stays free, so the text never runs under it.
                    let bar = ui.spacing().scroll.allocated_width();
                    contents(ui, ui.available_width() - bar);
                });
        });
}

fn contents(ui: &mut egui::Ui, width: f32) {
    // The keys' column is narrow; the actions' wraps in what is left of the width.
    const KEYS: f32 = 150.0;
    egui::Grid::new("bindings")
        .striped(true)
        .min_col_width(KEYS)
        .max_col_width(width - KEYS - ui.spacing().item_spacing.x * 2.0)
        .show(ui, |ui| {
            for (keys, action) in bindings() {
                ui.strong(keys);
                ui.label(action);
                ui.end_row();
            }
        });
    ui.separator();
    ui.label(
        "Camera keys work while the pointer is over the 3D view or the view was the last \
         thing you clicked, never while you type in a field (Esc leaves it).",
    );
    ui.label("Hover any control to see what it does in the lighting equation.");
    ui.separator();
    ui.strong("The side panel");
    for tab in SideTab::ALL {
        ui.label(format!("{}: {}", tab.label(), tab.hint()));
    }
    ui.separator();
    ui.strong("Shadows");
    ui.label(SHADOWS_HELP);
    ui.strong("Ambient occlusion");
    ui.label(AO_HELP);
    ui.strong("Radiosity");
    ui.label(RADIOSITY_HELP);
    ui.strong("Tone mapping");
    ui.label(TONE_HELP);
    for operator in ToneOperator::ALL {
        ui.label(format!("{}: {}", operator.label(), operator.formula()));
    }
    ui.strong("Environment");
    ui.label(ENVIRONMENT_HELP);
}

pub const SHADOWS_HELP: &str = "Shadow maps: each light that casts shadows renders the scene's \
depth from where it stands, and a point is in shadow where something nearer the light is stored. \
The bias sliders decide how much nearer: too little bias gives shadow acne (a lit surface \
shadows itself in stripes), too much gives peter-panning (shadows come loose from their \
casters). The soft kernels (3×3, 5×5, Poisson) compare texels farther from the point than \
hard's one, so they scale the slope bias by how far they reach (×4, ×6, about ×7) and a lit slope \
stays lit under every kernel. Culling front faces in the depth pass removes acne on lit sides but leaks light where \
objects touch. \"show shadow map\" (Shadows section) shows the selected light's map; its frustum is drawn \
in the view. The \"shadow\" term view shows the shadow factor alone.";

pub const AO_HELP: &str = "SSAO darkens creases from what the camera sees: geometry off screen \
or hidden behind the first surface occludes nothing, and a near object leaves a dark halo on \
what is far behind it. It darkens the ambient term (all terms if chosen: not physical). The \
\"ao\" term view shows the factor alone; compare it with the traced reference in the split \
view. By default it is estimated at half resolution and upsampled along surfaces as the lit \
pass reads it (well under a third of the cost); \"full\" resolution is there to compare.";

pub const RADIOSITY_HELP: &str = "Light bouncing between diffuse surfaces, by progressive \
refinement: the scene is cut into patches (\"radiosity patches N\" per object), a material's \
emission makes a lamp, and each step shoots the patch with the most unshot light. Start solves \
off the window's thread; the Radiosity section's plot shows the unshot light falling. An edit \
to the geometry, materials or form-factor settings restarts the solution; moving the camera \
does not. Open assets/scenes/cornell-box.ron to see colour bleeding.";

pub const TONE_HELP: &str = "The Tone section (Lighting tab): exposure scales the linear \
radiance by 2^EV (each stop doubles it), then an operator maps it into 0..1, still linear, and \
the output step (display or linear + sRGB) encodes it once. Its plot shows the operator's curve \
for greys over input in stops around mid grey 0.18, with the exposure marked. The operators:";

pub const ENVIRONMENT_HELP: &str = "The Environment section (Lighting tab): light from all around \
the scene, from the procedural sky, a shipped HDRI or an equirectangular .hdr/.exr file (File…; \
a file that will not load is refused and the environment stays). Intensity scales its radiance, \
rotation turns it about the vertical axis, and the background shows the solid colour or the \
environment, blurred as a GGX lobe of the chosen roughness. File › Examples: \
environment-spheres.ron and environment-lobby.ron.";
