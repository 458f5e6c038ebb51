//! Watching a shader directory and its subdirectories (`lobes/`, …, with `notify`): the
//! watcher's thread sends the paths, relative to the directory, of the `.wgsl` files that changed over a channel and asks egui for a repaint; the app drains the
//! channel each frame without blocking and gets a file only once its events have been quiet
//! for [`DEBOUNCE`], so an editor's burst of writes for one save reloads once.

use std::path::Path;
use std::sync::mpsc::{self, Receiver};
use std::time::Duration;

use crate::platform::time::Instant;

use notify::{EventKind, RecursiveMode, Watcher};

/// How long a file's events must have stopped before it is reloaded.
pub const DEBOUNCE: Duration = Duration::from_millis(150);

pub struct ShaderWatch {
    /// Kept alive: dropping it stops the watching.
    _watcher: notify::RecommendedWatcher,
    events: Receiver<String>,
    /// Changed files not handed out yet, and when the last event came.
    pending: Vec<String>,
    last_event: Option<Instant>,
}

impl ShaderWatch {
    /// Watches `dir` and its subdirectories; a changed file is named by its path under `dir`
    /// with `/` separators (`lobes/phong.wgsl`), as the renderer names its parts. `repaint`,
    /// when given, is asked to repaint whenever an event arrives, so an idle window still
    /// notices the change.
    pub fn start(dir: &Path, repaint: Option<egui::Context>) -> Result<Self, String> {
        if let Some(why) = crate::platform::host::no_shader_watcher() {
            return Err(why.to_owned());
        }
        let (sender, events) = mpsc::channel();
        // Events name paths under the watched one as given; canonical in case it was relative.
        let roots = [
            dir.to_path_buf(),
            dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf()),
        ];
        let mut watcher =
            notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
                let Ok(event) = event else {
                    return;
                };
                if matches!(event.kind, EventKind::Access(_)) {
                    return;
                }
                for path in &event.paths {
                    let name = roots
                        .iter()
                        .find_map(|root| path.strip_prefix(root).ok())
                        .map(relative_name);
                    if let Some(name) = name.filter(|n| n.ends_with(".wgsl")) {
                        // The app has gone: nothing to tell.
                        let _ = sender.send(name);
                    }
                }
                if let Some(ctx) = &repaint {
                    ctx.request_repaint();
                }
            })
            .map_err(|e| format!("cannot watch {}: {e}", dir.display()))?;
        watcher
            .watch(dir, RecursiveMode::Recursive)
            .map_err(|e| format!("cannot watch {}: {e}", dir.display()))?;
        Ok(Self {
            _watcher: watcher,
            events,
            pending: Vec::new(),
            last_event: None,
        })
    }

    /// The files that changed and have been quiet for [`DEBOUNCE`] at `now`, each once; empty
    /// while nothing changed or events are still coming. Never blocks.
    pub fn poll(&mut self, now: Instant) -> Vec<String> {
        while let Ok(name) = self.events.try_recv() {
            if !self.pending.contains(&name) {
                self.pending.push(name);
            }
            self.last_event = Some(now);
        }
        match self.last_event {
            Some(last) if now.duration_since(last) >= DEBOUNCE => {
                self.last_event = None;
                std::mem::take(&mut self.pending)
            }
            _ => Vec::new(),
        }
    }

    /// How long until the pending files are due, if any are waiting.
    pub fn due_in(&self, now: Instant) -> Option<Duration> {
        self.last_event
            .map(|last| DEBOUNCE.saturating_sub(now.duration_since(last)))
    }
}

/// `a/b.wgsl` from a relative path, whatever the platform's separator.
fn relative_name(path: &Path) -> String {
    path.components()
        .map(|c| c.as_os_str().to_string_lossy())
        .collect::<Vec<_>>()
        .join("/")
}
