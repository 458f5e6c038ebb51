//! Live shader editing in the window: the shader set the viewport's renderer was built from,
//! its watcher, the modules that currently fail to compile, and the file texts the source
//! pane shows. Each frame [`LiveShaders::tick`] reloads what changed in the viewport's
//! renderer; a module that fails keeps drawing with its last good pipelines.

use crate::platform::time::Instant;
use std::collections::{BTreeMap, HashMap};

use super::shader_watch::ShaderWatch;
use super::viewport::WindowGpu;
use crate::render::{ShaderReload, ShaderSet};

pub struct LiveShaders {
    set: ShaderSet,
    watch: Option<ShaderWatch>,
    /// Passes (by name) whose latest version failed, with the error (`path:line:column: message`).
    broken: BTreeMap<&'static str, String>,
    /// File texts read for the source pane, dropped when the file changes.
    texts: HashMap<String, Result<String, String>>,
    /// Why watching is off, when it should be on.
    watch_problem: Option<String>,
    /// What the start-up build from the directory said, for the first frame's status.
    startup_status: Option<String>,
}

impl LiveShaders {
    /// Watches `set`'s directory, if it has one, and builds the viewport's modules from it.
    pub fn start(set: ShaderSet, ctx: &egui::Context, gpu: Option<&WindowGpu>) -> Self {
        let (watch, watch_problem) = match set.dir() {
            Some(dir) => match ShaderWatch::start(dir, Some(ctx.clone())) {
                Ok(watch) => (Some(watch), None),
                Err(problem) => (None, Some(problem)),
            },
            None => (None, None),
        };
        let mut live = Self {
            set,
            watch,
            broken: BTreeMap::new(),
            texts: HashMap::new(),
            watch_problem,
            startup_status: None,
        };
        if let Some(gpu) = gpu
            && live.set.dir().is_some()
        {
            // The viewport's renderer starts from the embedded shaders; the directory's may
            // have been edited since this binary was built.
            let files = live.set.files_differing_from_embedded();
            if !files.is_empty() {
                live.startup_status = live.reload(gpu, &files);
            }
        }
        live
    }

    pub fn set(&self) -> &ShaderSet {
        &self.set
    }

    /// Whether edits to the shader files are picked up.
    pub fn watching(&self) -> bool {
        self.watch.is_some()
    }

    pub fn watch_problem(&self) -> Option<&str> {
        self.watch_problem.as_deref()
    }

    /// The error of `file`'s module, if its latest version failed.
    pub fn error_of(&self, file: &str) -> Option<&str> {
        self.broken.get(file).map(String::as_str)
    }

    /// Every failing pass, by name, with its error.
    pub fn failing(&self) -> impl Iterator<Item = (&'static str, &str)> {
        self.broken.iter().map(|(pass, e)| (*pass, e.as_str()))
    }

    /// Every failing module's error.
    pub fn errors(&self) -> impl Iterator<Item = &str> {
        self.broken.values().map(String::as_str)
    }

    /// A file's text, for the source pane (read once, again after it changes).
    pub fn text(&mut self, file: &str) -> &Result<String, String> {
        let set = &self.set;
        self.texts
            .entry(file.to_owned())
            .or_insert_with(|| set.read(file))
    }

    /// Reloads what changed since the last frame (debounced); returns the status line to
    /// show when something was reloaded or failed.
    pub fn tick(&mut self, ctx: &egui::Context, gpu: Option<&WindowGpu>) -> Option<String> {
        if let Some(status) = self.startup_status.take() {
            return Some(status);
        }
        let watch = self.watch.as_mut()?;
        let now = Instant::now();
        let files = watch.poll(now);
        if let Some(wait) = watch.due_in(now) {
            ctx.request_repaint_after(wait);
        }
        if files.is_empty() {
            return None;
        }
        self.reload(gpu?, &files)
    }

    fn reload(&mut self, gpu: &WindowGpu, files: &[String]) -> Option<String> {
        for file in files {
            self.texts.remove(file);
        }
        let report = gpu.reload_shader_files(&self.set, files)?;
        self.record(&report);
        if let Some((_, first)) = self.broken.iter().next() {
            let more = self.broken.len() - 1;
            return Some(if more > 0 {
                format!("{first} (and {more} more failing)")
            } else {
                first.clone()
            });
        }
        report.summary()
    }

    fn record(&mut self, report: &ShaderReload) {
        for file in &report.reloaded {
            self.broken.remove(file);
        }
        for (file, message) in &report.errors {
            log::warn!("{message}");
            self.broken.insert(file, message.clone());
        }
    }
}
