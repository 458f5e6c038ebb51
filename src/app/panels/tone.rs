//! The Tone section: exposure in EV, the tone-mapping operator (with Reinhard's white point),
//! and the operator's tone curve over input in stops around mid grey, the exposure marked.

use egui::{Color32, Ui};
use egui_plot::{
    GridMark, HLine, HoverPosition, Line, Plot, PlotPoints, Points, VLine, uniform_grid_spacer,
};

use crate::app::window::{AppContext, AppRequest, Section};
use crate::scene::{EXPOSURE_RANGE, ToneOperator, ToneSettings, WHITE_POINT_RANGE};
use crate::shading::tone;

pub struct ToneSection;

impl Section for ToneSection {
    fn key(&self) -> &'static str {
        "Tone"
    }

    fn title(&self, state: &crate::app::state::AppState) -> String {
        let t = &state.scene.settings.tone;
        format!("Tone: {}, {:+.1} EV", t.operator.label(), t.exposure_ev)
    }

    fn open_at_first(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut AppContext<'_>) -> Option<AppRequest> {
        contents(ui, &mut cx.state.scene.settings.tone);
        None
    }
}

/// Mid grey: the plot's 0 stops, the input the exposure is read against.
pub const MID_GREY: f64 = 0.18;
/// The plot's input range, in stops either side of mid grey.
pub const PLOT_STOPS: f64 = 8.0;

fn contents(ui: &mut Ui, tone: &mut ToneSettings) {
    egui::ComboBox::from_label("operator")
        .selected_text(tone.operator.label())
        .show_ui(ui, |ui| {
            for operator in ToneOperator::ALL {
                ui.selectable_value(&mut tone.operator, operator, operator.label())
                    .on_hover_text(operator.formula());
            }
        })
        .response
        .on_hover_text(OPERATOR_TIP);
    ui.label(egui::RichText::new(tone.operator.formula()).small().weak());
    ui.add(
        egui::Slider::new(&mut tone.exposure_ev, EXPOSURE_RANGE)
            .clamping(egui::SliderClamping::Always)
            .max_decimals(2)
            .suffix(" EV")
            .text("exposure"),
    )
    .on_hover_text(EXPOSURE_TIP);
    if tone.operator.uses_white_point() {
        ui.add(
            egui::Slider::new(&mut tone.white_point, WHITE_POINT_RANGE)
                .clamping(egui::SliderClamping::Always)
                .logarithmic(true)
                .max_decimals(2)
                .text("white point"),
        )
        .on_hover_text(WHITE_POINT_TIP);
    }
    curve_plot(ui, tone);
}

/// The operator's curve for greys: (stops from mid grey after exposure, linear output).
pub fn curve_points(operator: ToneOperator, white: f32, samples: usize) -> Vec<[f64; 2]> {
    (0..samples)
        .map(|i| {
            let stops = -PLOT_STOPS + 2.0 * PLOT_STOPS * i as f64 / (samples - 1).max(1) as f64;
            let x = MID_GREY * stops.exp2();
            [
                stops,
                f64::from(tone::grey_curve(operator, x as f32, white)),
            ]
        })
        .collect()
}

fn curve_plot(ui: &mut Ui, tone: &ToneSettings) {
    let white = tone.white_point;
    let curve = curve_points(tone.operator, white, 257);
    let clip = curve_points(ToneOperator::Clip, white, 257);
    // Where the scene's mid grey lands after the exposure, on the curve.
    let ev = f64::from(tone.exposure_ev);
    let at_mid = [
        ev,
        f64::from(tone::grey_curve(
            tone.operator,
            (MID_GREY * ev.exp2()) as f32,
            white,
        )),
    ];
    let operator = tone.operator;
    Plot::new("tone_curve")
        .height(170.0)
        .include_x(-PLOT_STOPS)
        .include_x(PLOT_STOPS)
        .include_y(0.0)
        .include_y(1.05)
        .x_axis_label("input: stops from 0.18 (after exposure)")
        // Labels every 4 stops and at quarters of the output, lines between: egui_plot's
        // powers of ten would label only 0 on an axis this short.
        .x_grid_spacer(uniform_grid_spacer(|_| [1.0, 2.0, 4.0]))
        .x_axis_formatter(|mark: GridMark, _| label_every(mark.value, 4.0, true))
        .y_grid_spacer(uniform_grid_spacer(|_| [0.05, 0.25, 0.5]))
        .y_axis_formatter(|mark: GridMark, _| label_every(mark.value, 0.5, false))
        .y_axis_label("output (linear)")
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .label_formatter(move |position| match position {
            HoverPosition::NearDataPoint { position, .. } => {
                let x = MID_GREY * position.x.exp2();
                Some(format!(
                    "{:+.2} stops: {x:.4} maps to {:.4}",
                    position.x,
                    tone::grey_curve(operator, x as f32, white)
                ))
            }
            HoverPosition::Elsewhere { .. } => None,
        })
        .show(ui, |plot| {
            plot.hline(
                HLine::new("display white", 1.0)
                    .color(Color32::GRAY)
                    .style(egui_plot::LineStyle::dashed_dense()),
            );
            if operator != ToneOperator::Clip {
                plot.line(
                    Line::new("clip", PlotPoints::new(clip))
                        .color(Color32::from_gray(110))
                        .width(1.0),
                );
            }
            if operator.uses_white_point() {
                plot.vline(
                    VLine::new("white point", (f64::from(white) / MID_GREY).log2())
                        .color(Color32::from_gray(140))
                        .style(egui_plot::LineStyle::dashed_loose()),
                );
            }
            plot.line(Line::new(operator.label(), PlotPoints::new(curve)).width(2.0));
            plot.vline(VLine::new(format!("exposure {ev:+.2} EV"), ev).color(Color32::YELLOW));
            plot.points(
                Points::new("scene's mid grey", vec![at_mid])
                    .radius(4.0)
                    .color(Color32::YELLOW),
            );
        })
        .response
        .on_hover_text(PLOT_TIP);
}

/// `value`'s label where it is a multiple of `every` (with its sign if `signed`), else none.
fn label_every(value: f64, every: f64, signed: bool) -> String {
    let n = value / every;
    if (n - n.round()).abs() > 1e-6 {
        return String::new();
    }
    if !signed || value.abs() < 1e-9 {
        format!("{value}")
    } else {
        format!("{value:+}")
    }
}

const OPERATOR_TIP: &str = "How exposed linear radiance becomes a displayable 0..1 value, still \
linear (the output step encodes it). Hover an operator for its formula; Help (F1) lists them all.";

const EXPOSURE_TIP: &str = "Scales the scene's linear radiance by 2^EV before the operator: each \
stop doubles it. The yellow line in the plot is where the scene's mid grey (0.18) lands.";

const WHITE_POINT_TIP: &str = "Extended Reinhard's white point W: the radiance (after exposure) \
that maps to 1. L (1 + L/W²) / (1 + L); as W grows it becomes plain L / (1 + L).";

const PLOT_TIP: &str = "The operator's curve for greys: input in stops from mid grey 0.18 (after \
exposure), output on a linear axis. The grey line is clip, the dashed line display white; the \
yellow line and dot mark where the scene's mid grey lands at the current exposure.";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_curve_spans_the_plot_in_stops_around_mid_grey() {
        let clip = curve_points(ToneOperator::Clip, 4.0, 17);
        assert_eq!(clip.len(), 17);
        assert_eq!(clip[0][0], -PLOT_STOPS);
        assert_eq!(clip[16][0], PLOT_STOPS);
        // Clip is the identity below 1: 0 stops is mid grey itself, -1 stop half of it, and
        // +8 stops (46) clips.
        assert!((clip[8][1] - 0.18).abs() < 1e-6, "{:?}", clip[8]);
        assert!((clip[7][1] - 0.09).abs() < 1e-6, "{:?}", clip[7]);
        assert_eq!(clip[16][1], 1.0);
    }

    #[test]
    fn axis_labels_fall_on_their_multiples_only() {
        assert_eq!(label_every(4.0, 4.0, true), "+4");
        assert_eq!(label_every(-8.0, 4.0, true), "-8");
        assert_eq!(label_every(0.0, 4.0, true), "0");
        assert_eq!(label_every(2.0, 4.0, true), "");
        assert_eq!(label_every(0.5, 0.5, false), "0.5");
        assert_eq!(label_every(0.25, 0.5, false), "");
    }
}
