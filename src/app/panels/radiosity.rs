//! The Radiosity section: Start, Pause, Step and Reset for the window's solution, how its form
//! factors are computed and when it stops, what the view shows, and its progress with a
//! convergence plot. The solution itself runs in `app::radiosity`; this only asks.

use egui::Ui;
use egui_plot::{GridMark, HLine, HoverPosition, Line, Plot, PlotPoints, uniform_grid_spacer};

use crate::app::radiosity::{JobStatus, Phase, Published, UserCommand};
use crate::app::state::AppState;
use crate::app::window::{AppContext, AppRequest, Section};
use crate::scene::{
    FormFactorMethod, HEMICUBE_RESOLUTIONS, RAYCAST_SAMPLES, RadiositySettings, RadiosityView,
    StopCriterion,
};

pub const HELP: &str = "Progressive refinement: every step shoots the patch with the most \
unshot light to all the patches it sees, which keep what they reflect to shoot later. The \
picture is usable after a few steps and improves with each; the unshot share falls towards 0.";

pub const START_TIP: &str = "Solve until the stop criterion is met, off the window's thread. \
From \"Direct lighting only\" the view switches to \"Radiosity only\" so that you see it.";
pub const PAUSE_TIP: &str = "Stop after the current shot; Start goes on from there.";
pub const STEP_TIP: &str = "Shoot once: the patch with the most unshot light.";
pub const RESET_TIP: &str = "Forget the solution: back to 0 steps, not started.";

pub const METHOD_TIP: &str = "How each shot's form factors (the share of its light reaching \
each patch) are found. Hemicube: the scene drawn on the GPU from the shooting patch into the \
five faces of a half cube, one id per patch (Cohen & Greenberg 1985); fast, with aliasing. \
Ray cast: rays from every patch to the shooter, on the CPU; slower, the reference.";
pub const RESOLUTION_TIP: &str = "Pixels per side of the hemicube's full face. Patches smaller \
than a pixel are missed or aliased; twice the side, four times the pixels to draw and sum.";
pub const SAMPLES_TIP: &str = "Rays from each receiving patch to points on the shooter. More \
rays: smoother shadows and less noise, for proportionally more time per shot.";
pub const STOP_TIP: &str = "When Start stops: after a number of shots, or once the light not \
yet shot is below this share of the light emitted.";
pub const VIEW_TIP: &str = "Direct lighting only: the shading model with the scene's lights. \
Radiosity only: the solution per vertex (the area-weighted mean of the patches around it), \
Gouraud-interpolated as in the classic papers. Direct + indirect: the model's lighting plus \
the light that bounced. Patches (flat): each patch in its own radiosity, to show the mesh.";
pub const EXPOSURE_TIP: &str = "What radiosity is multiplied by to be shown: radiosity has no \
upper bound (a lamp's is its emission), so a scene may need more or less than 1.";
pub const PLOT_TIP: &str = "Unshot light over emitted light after each step, on a log scale \
(the dashed line is the stop criterion). A straight line on this scale means it falls \
geometrically. Hover the line for a step's value.";
pub const SHOT_TIP: &str = "The light shot so far, as a share of all the light in the \
solution: what has been shot plus what is still unshot. It rises towards 100%.";
/// What the section says before anyone asks for a solution, in place of an error: a scene
/// made for local lighting alone is not wrong for lacking a lamp.
pub const NEEDS: &str = "Radiosity needs an object whose material emits light (emission above \
0, as the Cornell box's lamp) and every reflectance (diffuse colour) below 1.";

pub const UNSHOT_TIP: &str = "The light received but not yet shot on, over the light emitted: \
what the solution still lacks. It only falls.";

/// Beside the shading models: it is the other way of lighting the scene.
pub struct RadiositySection;

impl Section for RadiositySection {
    fn key(&self) -> &'static str {
        "Radiosity"
    }

    fn open_at_first(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        let job = cx.radiosity;
        contents(ui, cx.state, job.status(), job.asked(), job.latest()).map(AppRequest::Radiosity)
    }
}

/// The section's body; returns what the user asked of the solution. `asked`: whether the user
/// asked for the solution there is (Start, Step, a radiosity view): only then is a failure an
/// error.
fn contents(
    ui: &mut Ui,
    state: &mut AppState,
    status: JobStatus,
    asked: bool,
    latest: &Published,
) -> Option<UserCommand> {
    ui.label(egui::RichText::new(HELP).weak());
    let settings = &mut state.scene.settings.radiosity;
    let command = controls(ui, settings, status);
    status_line(ui, status, asked, latest, settings);
    progress(ui, latest);
    if latest.convergence.len() > 1 {
        ui.label("Convergence: unshot light against step (log scale)")
            .on_hover_text(PLOT_TIP);
        convergence_plot(ui, &latest.convergence, settings.stop);
    }
    ui.separator();
    view(ui, settings);
    method(ui, settings);
    stop(ui, settings);
    command
}

fn controls(
    ui: &mut Ui,
    settings: &mut RadiositySettings,
    status: JobStatus,
) -> Option<UserCommand> {
    let solving = status == JobStatus::Working(Phase::Running)
        || status == JobStatus::Working(Phase::Preparing);
    let done =
        status == JobStatus::Working(Phase::Met) || status == JobStatus::Working(Phase::Exhausted);
    let mut command = None;
    ui.horizontal(|ui| {
        if ui
            .add_enabled(!solving && !done, egui::Button::new("Start"))
            .on_hover_text(START_TIP)
            .on_disabled_hover_text(if done {
                "Done: raise the stop criterion to go on, Step for one more shot, or Reset."
            } else {
                "Solving: Pause first."
            })
            .clicked()
        {
            command = Some(UserCommand::Start);
            if settings.view == RadiosityView::Direct {
                settings.view = RadiosityView::Radiosity;
            }
        }
        if ui
            .add_enabled(solving, egui::Button::new("Pause"))
            .on_hover_text(PAUSE_TIP)
            .clicked()
        {
            command = Some(UserCommand::Pause);
        }
        if ui.button("Step").on_hover_text(STEP_TIP).clicked() {
            command = Some(UserCommand::Step);
        }
        if ui
            .add_enabled(status != JobStatus::Idle, egui::Button::new("Reset"))
            .on_hover_text(RESET_TIP)
            .clicked()
        {
            command = Some(UserCommand::Reset);
        }
    });
    command
}

fn status_line(
    ui: &mut Ui,
    status: JobStatus,
    asked: bool,
    latest: &Published,
    settings: &RadiositySettings,
) {
    let view = settings.view;
    if !asked && matches!(status, JobStatus::Idle | JobStatus::Working(Phase::Failed)) {
        // Nobody asked yet: what radiosity needs and, if this scene lacks it, what to change,
        // in the section's ordinary colour.
        ui.label(NEEDS);
        if let Some(why) = latest
            .error
            .as_deref()
            .filter(|_| status != JobStatus::Idle)
        {
            ui.label(format!("This scene: {why}"));
        }
    }
    let text = match status {
        // The radiosity views have nothing to draw yet: say why the view is black.
        JobStatus::Idle if view != RadiosityView::Direct => {
            "Not started: the radiosity views stay black until you press Start (or Step)."
        }
        JobStatus::Idle => "Not started: press Start, or Step for one shot.",
        JobStatus::Restarting => "The scene changed: the solution restarts.",
        JobStatus::Working(Phase::Preparing) => "Dividing the scene into patches…",
        JobStatus::Working(Phase::Running) => {
            // Where it will stop, so a long run does not look stuck.
            ui.label(match settings.stop {
                StopCriterion::Steps(n) => format!("Solving, until step {n}…"),
                StopCriterion::Unshot(f) => {
                    // In f32, as the slider shows it: 0.01 is 1%, not 0.99999998%.
                    format!("Solving, until unshot is below {}%…", f * 100.0)
                }
            });
            return;
        }
        JobStatus::Working(Phase::Paused) => "Paused.",
        JobStatus::Working(Phase::Met) => "Done: the stop criterion is met.",
        JobStatus::Working(Phase::Exhausted) => "Done: no light is left to shoot.",
        JobStatus::Working(Phase::Failed) if !asked => return,
        JobStatus::Working(Phase::Failed) => {
            let error = latest.error.as_deref().unwrap_or("The solution failed.");
            ui.colored_label(ui.visuals().error_fg_color, error);
            return;
        }
    };
    ui.label(text);
}

fn progress(ui: &mut Ui, latest: &Published) {
    if latest.frame.is_none() {
        return;
    }
    let p = &latest.progress;
    egui::Grid::new("radiosity_progress")
        .num_columns(4)
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            ui.label("steps");
            ui.label(p.steps.to_string());
            ui.label("steps/s");
            ui.label(format!("{:.1}", p.steps_per_second));
            ui.end_row();
            ui.label("shot").on_hover_text(SHOT_TIP);
            ui.label(format!("{:.1}%", p.shot_share * 100.0))
                .on_hover_text(SHOT_TIP);
            ui.label("unshot").on_hover_text(UNSHOT_TIP);
            ui.label(percent(p.unshot_fraction))
                .on_hover_text(UNSHOT_TIP);
            ui.end_row();
            ui.label("patches");
            ui.label(p.patches.to_string());
            ui.end_row();
        });
}

/// A fraction as a percentage with three significant digits: 12.3%, 0.0456%.
fn percent(fraction: f32) -> String {
    // Scaled in f32 first, so 0.01 is 1%, not 0.99999998%.
    let pc = f64::from(fraction * 100.0);
    if pc >= 10.0 {
        format!("{pc:.1}%")
    } else if pc > 0.0 {
        let decimals = (2.0 - pc.log10().floor()).clamp(1.0, 8.0) as usize;
        format!("{pc:.decimals$}%")
    } else {
        "0%".to_owned()
    }
}

/// The smallest unshot fraction the plot shows (log10): below it the line stays on the floor.
const PLOT_FLOOR: f64 = -9.0;

fn log10(fraction: f32) -> f64 {
    f64::from(fraction).max(1e-9).log10().max(PLOT_FLOOR)
}

/// A decade as the axis writes it: 1, 0.1, 0.01, 0.001, then 1e-4.
fn decade(exponent: f64) -> String {
    let e = exponent.round() as i32;
    match e {
        0 => "1".to_owned(),
        -3..=-1 => format!("{}", 10f64.powi(e)),
        _ => format!("1e{e}"),
    }
}

/// Unshot fraction against step on a log scale: egui_plot has no log axis, so log10 is
/// plotted and the axis writes the decades.
fn convergence_plot(ui: &mut Ui, points: &[(u32, f32)], stop: StopCriterion) {
    let line: PlotPoints = points
        .iter()
        .map(|&(step, fraction)| [f64::from(step), log10(fraction)])
        .collect();
    let lowest = points.iter().map(|p| log10(p.1)).fold(0.0, f64::min);
    Plot::new("radiosity_convergence")
        .height(130.0)
        // Clear of the side panel's scroll bar, which would cover the last step's label.
        .width((ui.available_width() - 12.0).max(120.0))
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .include_x(0.0)
        .include_y(0.0)
        // At least one decade, so a first step does not fill the plot with a sliver.
        .include_y(lowest.min(-1.0))
        .x_axis_label("step")
        .y_axis_label("unshot")
        .y_grid_spacer(uniform_grid_spacer(|_| [1.0, 1.0, 1.0]))
        .y_axis_formatter(|mark: GridMark, _| {
            if (mark.value - mark.value.round()).abs() < 1e-6 {
                decade(mark.value)
            } else {
                String::new()
            }
        })
        .x_grid_spacer(uniform_grid_spacer(|input| {
            // Labels (egui_plot wants 60 points between them) on a 1-2-5 ladder, at most 3 or 4
            // across a panel this narrow, with nested lines between: egui_plot's powers of ten
            // leave only "0" labelled between 100 and 1000 steps.
            let span = (input.bounds.1 - input.bounds.0).abs().max(1.0);
            let labelled = ladder(span / 3.0);
            [labelled / 10.0, labelled / 2.0, labelled]
        }))
        .label_formatter(|position| match position {
            // Only on the line: a value read off empty space means nothing here.
            HoverPosition::NearDataPoint { position, .. } => Some(format!(
                "step {:.0}: {} unshot",
                position.x.max(0.0),
                percent(10f64.powf(position.y) as f32)
            )),
            HoverPosition::Elsewhere { .. } => None,
        })
        .show(ui, |plot| {
            plot.line(Line::new("unshot", line).width(1.5));
            if let StopCriterion::Unshot(target) = stop {
                plot.hline(
                    HLine::new("stop", log10(target))
                        .stroke(egui::Stroke::new(1.0, egui::Color32::GRAY))
                        .style(egui_plot::LineStyle::dashed_dense()),
                );
            }
        });
}

/// The smallest of 1, 2, 5 × 10^k that is at least `v` (> 0).
fn ladder(v: f64) -> f64 {
    let decade = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|s| *s >= v * (1.0 - 1e-9))
        .unwrap_or(10.0 * decade)
}

fn view(ui: &mut Ui, settings: &mut RadiositySettings) {
    egui::ComboBox::from_label("view")
        .selected_text(settings.view.label())
        .show_ui(ui, |ui| {
            for view in RadiosityView::ALL {
                ui.selectable_value(&mut settings.view, view, view.label());
            }
        })
        .response
        .on_hover_text(VIEW_TIP);
    ui.add(
        egui::Slider::new(&mut settings.exposure, 0.01..=100.0)
            .clamping(egui::SliderClamping::Edits)
            .logarithmic(true)
            .text("exposure"),
    )
    .on_hover_text(EXPOSURE_TIP);
}

fn method(ui: &mut Ui, settings: &mut RadiositySettings) {
    egui::ComboBox::from_label("form factors")
        .selected_text(settings.method.label())
        .show_ui(ui, |ui| {
            for method in FormFactorMethod::ALL {
                ui.selectable_value(&mut settings.method, method, method.label());
            }
        })
        .response
        .on_hover_text(METHOD_TIP);
    match settings.method {
        FormFactorMethod::Hemicube => {
            egui::ComboBox::from_label("hemicube resolution")
                .selected_text(format!("{0} × {0}", settings.hemicube_resolution))
                .show_ui(ui, |ui| {
                    for side in hemicube_resolutions() {
                        ui.selectable_value(
                            &mut settings.hemicube_resolution,
                            side,
                            format!("{side} × {side}"),
                        );
                    }
                })
                .response
                .on_hover_text(RESOLUTION_TIP);
        }
        FormFactorMethod::Raycast => {
            ui.add(
                egui::Slider::new(&mut settings.raycast_samples, RAYCAST_SAMPLES)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("rays per patch"),
            )
            .on_hover_text(SAMPLES_TIP);
        }
    }
}

fn stop(ui: &mut Ui, settings: &mut RadiositySettings) {
    ui.horizontal(|ui| {
        ui.label("stop").on_hover_text(STOP_TIP);
        let mut steps = matches!(settings.stop, StopCriterion::Steps(_));
        let by_steps = ui
            .radio_value(&mut steps, true, "after")
            .on_hover_text(STOP_TIP);
        let by_unshot = ui
            .radio_value(&mut steps, false, "below")
            .on_hover_text(STOP_TIP);
        if by_steps.clicked() || by_unshot.clicked() {
            settings.stop = if steps {
                StopCriterion::Steps(100)
            } else {
                StopCriterion::Unshot(0.01)
            };
        }
    });
    match &mut settings.stop {
        StopCriterion::Steps(n) => {
            ui.add(
                egui::Slider::new(n, 1..=100_000)
                    .clamping(egui::SliderClamping::Edits)
                    .logarithmic(true)
                    .text("steps"),
            )
            .on_hover_text(STOP_TIP);
        }
        StopCriterion::Unshot(fraction) => {
            // In percent: 1% reads better than 0.01.
            let mut pc = *fraction * 100.0;
            let changed = ui
                .add(
                    egui::Slider::new(&mut pc, 0.001..=50.0)
                        .clamping(egui::SliderClamping::Edits)
                        .logarithmic(true)
                        .suffix("%")
                        .text("unshot"),
                )
                .on_hover_text(STOP_TIP)
                .changed();
            if changed {
                *fraction = (pc / 100.0).clamp(1e-5, 0.5);
            }
        }
    }
}

/// The hemicube sides the solver accepts: powers of two, smallest first.
pub fn hemicube_resolutions() -> Vec<u32> {
    std::iter::successors(Some(*HEMICUBE_RESOLUTIONS.start()), |s| s.checked_mul(2))
        .take_while(|s| HEMICUBE_RESOLUTIONS.contains(s))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hemicube_sides_are_the_powers_of_two_from_16_to_1024() {
        assert_eq!(hemicube_resolutions(), [16, 32, 64, 128, 256, 512, 1024]);
    }

    #[test]
    fn the_log_axis_writes_decades_and_percentages_keep_three_digits() {
        assert_eq!(decade(0.0), "1");
        assert_eq!(decade(-1.0), "0.1");
        assert_eq!(decade(-3.0), "0.001");
        assert_eq!(decade(-5.0), "1e-5");
        assert_eq!(percent(0.5), "50.0%");
        assert_eq!(percent(0.0123), "1.23%");
        assert_eq!(percent(0.000456), "0.0456%");
        assert_eq!(log10(0.0), PLOT_FLOOR);
        assert_eq!(
            [ladder(1.0), ladder(1.5), ladder(3.0), ladder(7.5)],
            [1.0, 2.0, 5.0, 10.0]
        );
        assert_eq!(ladder(150.0), 200.0);
    }
}
