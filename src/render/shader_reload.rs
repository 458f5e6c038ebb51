//! Rebuilding one module's pipelines from new WGSL while the app runs. The source is checked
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
    /// The pass files whose modules were rebuilt, in order.
    pub reloaded: Vec<&'static str>,
    /// Each pass file whose module failed (its old pipelines stay), with the error as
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
        (!self.reloaded.is_empty()).then(|| format!("reloaded {}", self.reloaded.join(", ")))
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
    let source = set.module(kind)?;
    let file = shader_source::pass_file(kind);
    let mut creator = Creator::new(device, counts);
    let layout = pipelines.layout();
    let built = gpu_errors::catch(device, &set.display_name(file), || {
        build_module(&mut creator, layout, file, source)
    })?;
    pipelines.replace(kind, built);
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
    for file in files {
        for kind in shader_source::passes_using(file) {
            if !kinds.contains(&kind) {
                kinds.push(kind);
            }
        }
    }
    let mut report = ShaderReload::default();
    for kind in kinds {
        match rebuild(device, pipelines, counts, set, kind) {
            Ok(()) => report.reloaded.push(shader_source::pass_file(kind)),
            Err(message) => report
                .errors
                .push((shader_source::pass_file(kind), message)),
        }
    }
    report
}
