//! Rebuilding modules' pipelines from new WGSL while the app runs. The source is checked
//! with naga first, so a bad file never reaches wgpu; wgpu's own checks run inside an error
//! scope. On any failure the old pipelines stay, so the last good shader keeps drawing. A
//! rebuild replaces the module's pipelines (one per MSAA setting): the count never grows.

use super::gpu_errors;
use super::pipelines::{PassKind, Pipelines, build_module};
use super::resources::{Creator, ResourceCounts};
use super::shader_source::{self, ShaderSet};

/// What reloading some changed files did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ShaderReload {
    /// The changed files that some live module is made of, in order.
    pub files: Vec<String>,
    /// The passes whose modules were rebuilt, by name (`phong`, `gouraud`, `unlit`), in order.
    pub reloaded: Vec<&'static str>,
    /// Each pass whose module failed (its old pipelines stay), with the error as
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

/// Rebuilds `kind`'s pipelines from `set`; on failure nothing is replaced.
pub(crate) fn rebuild(
    device: &wgpu::Device,
    pipelines: &mut Pipelines,
    counts: &mut ResourceCounts,
    set: &ShaderSet,
    kind: PassKind,
) -> Result<(), String> {
    let body = set.module(kind)?;
    let name = shader_source::pass_name(kind);
    let mut creator = Creator::new(device, counts);
    let layout = pipelines.layout();
    let built = gpu_errors::catch(device, name, || {
        build_module(&mut creator, layout, name, kind, &body)
    })?;
    pipelines.replace(kind, body, built);
    Ok(())
}

/// Rebuilds every module that uses one of `files` (all of them for `common.wgsl`).
pub(crate) fn rebuild_files(
    device: &wgpu::Device,
    pipelines: &mut Pipelines,
    counts: &mut ResourceCounts,
    set: &ShaderSet,
    files: &[String],
) -> ShaderReload {
    let mut kinds: Vec<PassKind> = Vec::new();
    let mut report = ShaderReload::default();
    for file in files {
        let using = shader_source::passes_using(file);
        if !using.is_empty() && !report.files.contains(file) {
            report.files.push(file.clone());
        }
        for kind in using {
            if !kinds.contains(&kind) {
                kinds.push(kind);
            }
        }
    }
    for kind in kinds {
        let name = shader_source::pass_name(kind);
        match rebuild(device, pipelines, counts, set, kind) {
            Ok(()) => report.reloaded.push(name),
            Err(message) => report.errors.push((name, message)),
        }
    }
    report
}
