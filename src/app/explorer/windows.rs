//! The app's windows, one of each in one set, shown in [`WindowId::ALL`]'s order while their
//! flags in `state.windows` say they are open; and what a window or section asks of the app,
//! carried out at once.

use super::ShadelabApp;
use crate::app::help::HelpWindow;
use crate::app::open_windows::WindowId;
use crate::app::panels::TabbedSection;
use crate::app::panels::changed_on_disk::ChangedOnDiskWindow;
use crate::app::panels::file_dialog::FileDialogWindow;
use crate::app::panels::inspector::InspectorWindow;
use crate::app::panels::measure::Measure;
use crate::app::panels::save_image::SaveImageWindow;
use crate::app::panels::shadow_map::ShadowMapWindow;
use crate::app::panels::source::SourcePane;
use crate::app::window::{AppContext, AppRequest, AppWindow, Place, ViewFacts};

#[derive(Default)]
pub(super) struct Windows {
    pub source: SourcePane,
    pub inspector: InspectorWindow,
    pub help: HelpWindow,
    pub shadow_map: ShadowMapWindow,
    pub measure: Measure,
    pub changed_on_disk: ChangedOnDiskWindow,
    pub save_image: SaveImageWindow,
    pub file_dialog: FileDialogWindow,
}

impl Windows {
    pub fn get_mut(&mut self, id: WindowId) -> &mut dyn AppWindow {
        match id {
            WindowId::ShaderSource => &mut self.source,
            WindowId::Inspector => &mut self.inspector,
            WindowId::Help => &mut self.help,
            WindowId::ShadowMap => &mut self.shadow_map,
            WindowId::Measure => &mut self.measure,
            WindowId::ChangedOnDisk => &mut self.changed_on_disk,
            WindowId::SaveImage => &mut self.save_image,
            WindowId::FileDialog => &mut self.file_dialog,
        }
    }
}

impl ShadelabApp {
    /// The open windows that go in `place`, in order; each one's request is carried out before
    /// the next is shown (so a file asked for by one is in the file dialog this frame).
    pub(super) fn show_windows(&mut self, ui: &mut egui::Ui, place: Place) {
        let view = self.view_facts(ui.ctx());
        for id in WindowId::ALL {
            let mut open = self.state.windows.is_open(id);
            if !open || self.windows.get_mut(id).place() != place {
                continue;
            }
            let (windows, _, mut cx) = self.parts(view);
            let request = windows.get_mut(id).show(ui, &mut open, &mut cx);
            self.state.windows.set(id, open);
            if let Some(request) = request {
                self.carry_out(request);
            }
        }
    }

    /// The view as the windows and sections see it.
    pub(super) fn view_facts(&self, ctx: &egui::Context) -> ViewFacts {
        ViewFacts {
            rect: self.view.rect,
            pixels: self.view.pixels,
            area: self.below_top_bar(ctx),
            max_texture_side: self.view.max_texture_side(),
            difference: self.view.difference,
            traced: self.view.traced.status(),
            traced_note: self.view.traced.note(),
            selection_span: self.view.selection_span,
        }
    }

    /// The windows and sections, and the context they are shown with: the app split into the
    /// parts a unit may see and the units themselves.
    pub(super) fn parts(
        &mut self,
        view: ViewFacts,
    ) -> (&mut Windows, &mut [TabbedSection], AppContext<'_>) {
        let cx = AppContext {
            state: &mut self.state,
            messages: &mut self.messages,
            gpu: self.gpu.as_ref(),
            shaders: &mut self.shaders,
            library: &self.library,
            radiosity: &self.radiosity,
            view,
        };
        (&mut self.windows, &mut self.sections, cx)
    }

    pub(super) fn carry_out(&mut self, request: AppRequest) {
        match request {
            AppRequest::AskFile(purpose) => self.ask_file(purpose),
            AppRequest::TakeFile(purpose, path) => self.take_file(purpose, path),
            AppRequest::SaveTo(path) => self.save_to(&path),
            AppRequest::SaveAs => self.save(true),
            AppRequest::Reload(path) => self.reload(&path),
            AppRequest::Radiosity(command) => self.radiosity.command(command, &self.state.scene),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_window_id_names_its_own_window() {
        let mut windows = Windows::default();
        for id in WindowId::ALL {
            assert_eq!(windows.get_mut(id).id(), id);
        }
    }
}
