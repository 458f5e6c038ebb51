//! The Split view section: two models of the same frame side by side with a divider, or their
//! difference as a heat map (the settings are `app/split_view.rs`). (Timing the models is the
//! Measure window's job, `measure/`.)

use egui::Ui;

use crate::app::split_view::{SecondSide, ViewMode, view_label};
use crate::app::state::AppState;
use crate::app::traced_reference::{TraceNote, TraceStatus};
use crate::app::window::{AppContext, AppRequest, Section};
use crate::scene::RadiosityView;
use crate::shading::ShadingModel;

const TRACED_HELP: &str = "The scene's model evaluated by the CPU reference, with shadows traced by a ray to each light and ambient occlusion by rays over the hemisphere (where the scene has them on). Compare it with shadow maps (acne, peter-panning, blocky edges) and SSAO (halos, missing occlusion from what is off screen or hidden). It is traced on a worker thread each time the view holds still; light markers are not in it.";

pub struct SplitViewSection;

impl Section for SplitViewSection {
    fn key(&self) -> &'static str {
        "Split view"
    }

    fn open_at_first(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        contents(ui, cx.state, cx.view.difference, cx.view.traced);
        environment_note(ui, cx.state, cx.view.traced_note);
        divider_note(ui, cx.state, cx.view.selection_span);
        None
    }
}

/// `stats`: the last measured (mean, max) difference in 0..255, when there is one; `traced`:
/// where the traced reference stands, when B shows it.
fn contents(ui: &mut Ui, state: &mut AppState, stats: Option<(f32, u8)>, traced: TraceStatus) {
    let first = view_label(
        state.scene.settings.model,
        state.scene.settings.radiosity.view,
    );
    let a_model = state.scene.settings.model;
    let c = &mut state.split_view;
    let was_single = c.mode == ViewMode::Single;
    ui.horizontal(|ui| {
        ui.radio_value(&mut c.mode, ViewMode::Single, "one model")
            .on_hover_text("Show the scene with its shading model only.");
        ui.radio_value(&mut c.mode, ViewMode::Split, "split")
            .on_hover_text("Left of the divider: the scene's model; right: the second model. Drag the divider in the view.");
        ui.radio_value(&mut c.mode, ViewMode::Difference, "difference")
            .on_hover_text("|A − B| per pixel as a heat map: black equal, then red, yellow, white.");
    });
    if c.mode == ViewMode::Single {
        return;
    }
    if was_single {
        c.compare_with(a_model);
    }
    ui.horizontal(|ui| {
        ui.label(format!("A: {first}")).on_hover_text(
            "The scene's model (choose it above or with keys 1 …) in the scene's radiosity view.",
        );
        let label = ui.label("B:");
        egui::ComboBox::from_id_salt("second_model")
            .selected_text(c.second_label())
            .height(400.0)
            .show_ui(ui, |ui| {
                ui.selectable_value(
                    &mut c.second_side,
                    SecondSide::TracedReference,
                    "traced reference (CPU)",
                )
                .on_hover_text(TRACED_HELP);
                ui.separator();
                for model in ShadingModel::ALL {
                    let chosen = c.second_side == SecondSide::Model && c.second_model == model;
                    if ui
                        .selectable_label(chosen, model.label())
                        .on_hover_text(model.summary())
                        .clicked()
                    {
                        c.second_side = SecondSide::Model;
                        c.second_model = model;
                    }
                }
            })
            .response
            .labelled_by(label.id)
            .on_hover_text("What is compared with the scene's model.");
    });
    if c.second_side == SecondSide::Model {
        ui.horizontal(|ui| {
            let label = ui.label("B radiosity view:");
            egui::ComboBox::from_id_salt("second_radiosity_view")
                .selected_text(c.second_view.label())
                .show_ui(ui, |ui| {
                    for view in RadiosityView::ALL {
                        ui.selectable_value(&mut c.second_view, view, view.label());
                    }
                })
                .response
                .labelled_by(label.id)
                .on_hover_text("What B shows of the radiosity solution: the second model's direct lighting alone, the radiosity, direct + indirect, or the patches flat. Black (radiosity, patches) until a solution is computed.");
        });
    }
    if c.second_side == SecondSide::TracedReference {
        let text = match traced {
            TraceStatus::Idle | TraceStatus::Waiting => {
                "B: tracing starts when the view holds still".to_owned()
            }
            TraceStatus::Tracing(f) => format!("B: tracing… {:.0} %", f * 100.0),
            TraceStatus::Done => "B: traced (of this view)".to_owned(),
        };
        ui.label(text).on_hover_text(TRACED_HELP);
        if let TraceStatus::Tracing(f) = traced {
            ui.add(egui::ProgressBar::new(f).desired_height(6.0));
        }
    }
    match c.mode {
        ViewMode::Split => {
            ui.add(
                egui::Slider::new(&mut c.divider, 0.0..=1.0)
                    .clamping(egui::SliderClamping::Edits)
                    .text("divider (fraction of the width)"),
            )
            .on_hover_text("Where A ends and B begins; or drag the line in the view.");
        }
        ViewMode::Difference => {
            ui.add(
                egui::Slider::new(&mut c.gain, 1.0..=64.0)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("gain ×"),
            )
            .on_hover_text(
                "Multiplies the difference before colouring, so small differences show.",
            );
            heat_legend(ui, c.gain);
            match stats {
                Some((mean, max)) => ui.label(format!("mean {mean:.2} / 255 · max {max} / 255")),
                None => ui.label("mean / max: measuring…"),
            }
            .on_hover_text("Per pixel the largest channel difference, averaged over the view, and the largest.");
        }
        ViewMode::Single => {}
    }
}

const MONTE_CARLO_HELP: &str = "With an environment on, B lights the scene by Monte Carlo: for each pixel, rays over the sphere through the model's own BRDF, each traced against the scene (what the split sum's prefiltered maps approximate, and what they leave out: nothing blocks them, so light leaks under objects). σ: the noise of the estimate per pixel at the exposure, of 255.";

/// With an environment on and B the traced reference, names the comparison (the split sum
/// against Monte Carlo) and says how noisy B's estimate is, or that its file cannot be read.
fn environment_note(ui: &mut Ui, state: &AppState, note: Option<TraceNote>) {
    let c = &state.split_view;
    if c.mode == ViewMode::Single
        || c.second_side != SecondSide::TracedReference
        || !state.scene.settings.environment.is_on()
    {
        return;
    }
    let name = match c.mode {
        ViewMode::Difference => "difference: split-sum vs Monte Carlo reference",
        _ => "split: split-sum vs Monte Carlo reference",
    };
    ui.label(egui::RichText::new(name).strong())
        .on_hover_text(MONTE_CARLO_HELP);
    match note {
        Some(TraceNote::Environment { samples, sigma }) => {
            ui.label(format!(
                "B: {samples} environment samples per site, noise σ ≈ {:.2} / 255",
                sigma * 255.0
            ))
            .on_hover_text(MONTE_CARLO_HELP);
        }
        Some(TraceNote::EnvironmentUnreadable) => {
            ui.label(
                "B is lit without the environment: its image cannot be read (the Environment \
                 section says why).",
            );
        }
        Some(TraceNote::NoEnvironment) | None => {}
    }
}

/// Says so when the divider misses the selected object, so the halves compare different
/// objects (or one's edge), and offers to move it onto the object's middle. `span`: the
/// object's extent across the view, as fractions of its width.
fn divider_note(ui: &mut Ui, state: &mut AppState, span: Option<(f32, f32)>) {
    let c = &mut state.split_view;
    let Some((lo, hi)) = span.filter(|_| c.mode == ViewMode::Split) else {
        return;
    };
    if (lo..=hi).contains(&c.divider) {
        return;
    }
    let name = state
        .scene
        .objects
        .get(state.selected_object)
        .map_or("the selection", |o| o.name.as_str());
    ui.label(format!(
        "The divider does not cross {name}: each half shows other objects, not one object \
         under both models."
    ));
    if ui
        .button(format!("centre the divider on {name}"))
        .on_hover_text(
            "Move the divider to the middle of the selected object's extent in the view.",
        )
        .clicked()
    {
        c.divider = (lo + hi) / 2.0;
    }
}

/// The heat map's colours and the differences they stand for at this gain: black for none,
/// then red, yellow and white at a third, two thirds and all of 255 / gain (the largest of a
/// pixel's channel differences, in 0..255), as `heat` in shaders/composite.wgsl maps them.
fn heat_legend(ui: &mut Ui, gain: f32) {
    let (rect, _) = ui.allocate_exact_size(
        egui::vec2(ui.available_width().min(240.0), 12.0),
        egui::Sense::hover(),
    );
    let painter = ui.painter_at(rect);
    const STEPS: usize = 48;
    for i in 0..STEPS {
        let t = (i as f32 + 0.5) / STEPS as f32;
        let [r, g, b] = crate::app::split_view::heat(t);
        let x0 = rect.left() + rect.width() * i as f32 / STEPS as f32;
        let x1 = rect.left() + rect.width() * (i + 1) as f32 / STEPS as f32;
        painter.rect_filled(
            egui::Rect::from_x_y_ranges(x0..=x1, rect.y_range()),
            0.0,
            egui::Color32::from_rgb(r, g, b),
        );
    }
    let full = 255.0 / gain;
    ui.label(format!(
        "black 0 · red {:.1} · yellow {:.1} · white ≥ {full:.1} (of 255)",
        full / 3.0,
        2.0 * full / 3.0
    ))
    .on_hover_text("The heat map's scale: the largest channel difference |A − B| a colour stands for, in 0..255, at this gain.");
}
