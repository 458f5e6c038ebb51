//! The help window: every key and mouse binding.

use super::input::bindings;

pub fn window(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new("Help: keys and mouse")
        .open(open)
        .resizable(false)
        .collapsible(false)
        .show(ctx, |ui| {
            egui::Grid::new("bindings").striped(true).show(ui, |ui| {
                for (keys, action) in bindings() {
                    ui.strong(keys);
                    ui.label(action);
                    ui.end_row();
                }
            });
            ui.separator();
            ui.label("Camera keys work while the pointer is over the 3D view, never while you type in a field.");
            ui.label("Hover any control to see what it does in the lighting equation.");
        });
}
