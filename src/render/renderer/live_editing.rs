//! Live shader editing on the renderer: the modules of its own pipelines — the scene passes
//! and every feature's — rebuilt from edited files. A module is composed and checked by naga
//! first ([`ShaderSet::compose`]), so a bad file never reaches wgpu; wgpu's own checks run
//! inside an error scope. On any failure the old pipelines stay, so the last good shader keeps
//! drawing. A rebuild replaces a module's pipelines: the count never grows.

use super::Renderer;
use crate::render::core::Creator;
use crate::render::shaders::{Module, ShaderReload, ShaderSet, ShaderSource};

impl Renderer {
    /// A renderer whose modules come from `set`: built like [`Renderer::new`], then every
    /// module whose files in `set` differ from the embedded ones is rebuilt from them. A module
    /// that fails keeps the embedded shader; the report says why.
    pub fn with_shaders(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        set: &ShaderSet,
    ) -> (Self, ShaderReload) {
        let mut renderer = Self::new(device, queue);
        let files = set.files_differing_from_embedded();
        let report = renderer.reload_shader_files(set, &files);
        (renderer, report)
    }

    /// Every module the renderer builds pipelines from: the scene passes and its features'.
    pub fn modules(&self) -> Vec<Module> {
        let mut modules: Vec<Module> = crate::render::core::PassKind::all()
            .into_iter()
            .map(Module::Scene)
            .collect();
        for feature in self.features.all() {
            modules.extend(feature.modules());
        }
        modules
    }

    /// Rebuilds every module of the renderer's that is made of one of `files` (paths under
    /// `shaders/` such as `lobes/phong.wgsl`; `common.wgsl` touches most) from `set`. Each
    /// rebuilt scene pass makes one shader module and one pipeline per MSAA setting, replacing
    /// the old ones: [`Renderer::pipeline_count`] stays the same. Modules that are not the
    /// renderer's (the window's compositor, the hemicube) are not in the report.
    pub fn reload_shader_files(&mut self, set: &ShaderSet, files: &[String]) -> ShaderReload {
        let owned = self.modules();
        let mut report = ShaderReload::default();
        report.note_files(files, &owned);
        let mut scene_changed = false;
        let device = self.device.clone();
        for module in Module::using(files) {
            if !owned.contains(&module) {
                continue;
            }
            let rebuilt = report.module(&device, (set, files), module, |source| {
                self.rebuild(module, source)
            });
            scene_changed |= rebuilt.is_some() && matches!(module, Module::Scene(_));
        }
        if scene_changed {
            // Specialised pipelines are made from the old sources: build them again.
            self.specialised.clear();
        }
        report
    }

    /// `module`'s pipelines again from `source`, by whoever owns them.
    fn rebuild(&mut self, module: Module, source: &ShaderSource) -> Result<(), String> {
        let mut creator = Creator::new(&self.device, &mut self.created);
        if let Module::Scene(kind) = module {
            self.pipelines.rebuild(&mut creator, kind, source);
            return Ok(());
        }
        for feature in self.features.all_mut() {
            if feature.modules().contains(&module) {
                return feature.rebuild(&mut creator, module, source);
            }
        }
        Ok(())
    }
}
