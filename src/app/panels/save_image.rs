//! The "Save image" window: the size to render the scene at (the viewport's, a preset or any
//! other), then the file to save it to.

use crate::app::file_dialog::FilePurpose;
use crate::app::open_windows::WindowId;
use crate::app::window::{AppContext, AppRequest, AppWindow};

/// The window's choice: the size to render at.
#[derive(Default)]
pub struct SaveImageWindow {
    pub size: [u32; 2],
}

impl AppWindow for SaveImageWindow {
    fn id(&self) -> WindowId {
        WindowId::SaveImage
    }

    fn show(
        &mut self,
        ui: &mut egui::Ui,
        open: &mut bool,
        cx: &mut AppContext<'_>,
    ) -> Option<AppRequest> {
        let (area, viewport) = (cx.view.area, cx.view.pixels);
        let size = &mut self.size;
        let mut chosen = None;
        egui::Window::new(WindowId::SaveImage.name())
            .collapsible(false)
            .resizable(false)
            .default_pos(area.left_top() + egui::vec2(16.0, 16.0))
            .constrain_to(area)
            .open(open)
            .show(ui.ctx(), |ui| {
                ui.radio_value(
                    size,
                    viewport,
                    format!("viewport size ({}×{})", viewport[0], viewport[1]),
                );
                ui.radio_value(size, [1920, 1080], "1920×1080");
                ui.radio_value(size, [3840, 2160], "3840×2160 (4K)");
                ui.horizontal(|ui| {
                    ui.label("custom");
                    ui.add(
                        egui::DragValue::new(&mut size[0])
                            .range(1..=16384)
                            .suffix(" px wide"),
                    );
                    ui.add(
                        egui::DragValue::new(&mut size[1])
                            .range(1..=16384)
                            .suffix(" px high"),
                    );
                });
                ui.label(
                    "Rendered offscreen with the current model, so any size works up to the \
                     GPU's limit.",
                );
                if ui.button("Save PNG…").clicked() {
                    chosen = Some(*size);
                }
            });
        let size = chosen?;
        *open = false;
        Some(AppRequest::AskFile(FilePurpose::SaveImage { size }))
    }
}
