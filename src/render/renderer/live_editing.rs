//! Live shader editing on the renderer: rebuilding modules from edited files (the rebuild itself is `render/shader_reload.rs`).

use super::Renderer;

/// Live shader editing: see `shader_reload.rs`.
impl Renderer {
    /// A renderer whose modules come from `set`: built like [`Renderer::new`], then every
    /// module whose file in `set` differs from the embedded one is rebuilt from it. A module
    /// that fails keeps the embedded shader; the report says why.
    pub fn with_shaders(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        set: &crate::render::ShaderSet,
    ) -> (Self, crate::render::ShaderReload) {
        let mut renderer = Self::new(device, queue);
        let files = set.files_differing_from_embedded();
        let report = renderer.reload_shader_files(set, &files);
        (renderer, report)
    }

    /// Rebuilds the pipelines of every module that uses one of `files` (file names such as
    /// `phong.wgsl`; `common.wgsl` means all) from `set`. A module that fails to compile keeps
    /// its previous pipelines. Each rebuilt module creates one shader module and one pipeline
    /// per MSAA setting, replacing the old ones: [`Renderer::pipeline_count`] stays the same.
    pub fn reload_shader_files(
        &mut self,
        set: &crate::render::ShaderSet,
        files: &[String],
    ) -> crate::render::ShaderReload {
        let report = crate::render::shader_reload::rebuild_files(
            &self.device,
            &mut self.pipelines,
            &mut self.created,
            set,
            files,
        );
        if !report.reloaded.is_empty() {
            // Specialised pipelines are made from the old bodies: build them again.
            self.specialised.clear();
        }
        report
    }
}
