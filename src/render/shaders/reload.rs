//! What a live reload of changed shader files did, for the status bar and the tests. Each
//! owner of pipelines (the renderer, the window's compositor and shadow-map preview) rebuilds
//! its own modules; they report in this form and the reports add up.

use super::catalogue::Module;
use super::set::{ShaderSet, ShaderSource};
use crate::render::gpu_errors;

/// What reloading some changed files did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ShaderReload {
    /// The changed files that some module of the reloader's is made of, in order.
    pub files: Vec<String>,
    /// The modules rebuilt, by name (`phong`, `gouraud`, `unlit`, `ao-ssao`), in catalogue
    /// order. A module whose pipelines are not built yet (SSAO before it is first on) counts
    /// as rebuilt: its new source is what they will be built from.
    pub reloaded: Vec<&'static str>,
    /// Each module that failed (its old pipelines stay), with the error as
    /// `path:line:column: message`.
    pub errors: Vec<(&'static str, String)>,
}

impl ShaderReload {
    /// One line for a status bar: the first error, else what was reloaded.
    pub fn summary(&self) -> Option<String> {
        if let Some((_, first)) = self.errors.first() {
            return Some(match self.errors.len() {
                1 => first.clone(),
                n => format!("{first} (and {} more)", n - 1),
            });
        }
        (!self.reloaded.is_empty()).then(|| {
            format!(
                "reloaded {} ({})",
                self.files.join(", "),
                self.reloaded.join(", ")
            )
        })
    }
}

impl ShaderReload {
    /// Notes that `files` were looked at for `modules` (those of them some module is made of).
    pub fn note_files(&mut self, files: &[String], modules: &[Module]) {
        for file in files {
            if modules.iter().any(|m| m.uses(file)) && !self.files.contains(file) {
                self.files.push(file.clone());
            }
        }
    }

    /// Live editing of one module, the same for every owner: if `files` touch `module`, it is
    /// composed from `set` and checked by naga, then handed to `build`, whose GPU work runs in
    /// an error scope on `device` so that wgpu's own complaint comes back as a message. What
    /// happened goes into the report; `build`'s value comes back when all of it succeeded.
    pub fn module<T>(
        &mut self,
        device: &wgpu::Device,
        (set, files): (&ShaderSet, &[String]),
        module: Module,
        build: impl FnOnce(&ShaderSource) -> Result<T, String>,
    ) -> Option<T> {
        if !files.iter().any(|f| module.uses(f)) {
            return None;
        }
        self.note_files(files, &[module]);
        let built = set
            .compose(module)
            .and_then(|source| gpu_errors::catch(device, module.name(), || build(&source))?);
        match built {
            Ok(value) => {
                self.reloaded.push(module.name());
                Some(value)
            }
            Err(message) => {
                self.errors.push((module.name(), message));
                None
            }
        }
    }

    /// Another owner's report added to this one.
    pub fn merge(&mut self, other: ShaderReload) {
        for file in other.files {
            if !self.files.contains(&file) {
                self.files.push(file);
            }
        }
        self.reloaded.extend(other.reloaded);
        self.errors.extend(other.errors);
    }
}
