//! The help window: every key and mouse binding.

use super::input::bindings;

/// The help window, inside `area` (below the top bar, so it never covers the menus).
pub fn window(ctx: &egui::Context, open: &mut bool, area: egui::Rect) {
    egui::Window::new("Help: keys and mouse")
        .open(open)
        .default_pos(area.left_top() + egui::vec2(16.0, 16.0))
        .constrain_to(area)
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
            ui.label(
                "Camera keys work while the pointer is over the 3D view or the view was the last \
                 thing you clicked, never while you type in a field (Esc leaves it).",
            );
            ui.label("Hover any control to see what it does in the lighting equation.");
        });
}
