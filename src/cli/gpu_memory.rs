//! `--gpu-memory`: the budget a frame's GPU memory is checked against, for every command that
//! draws (the window, render, bench, radiosity).

use clap::Args;

use super::UsageError;
use crate::render::memory_budget::parse_bytes;
use crate::render::{GpuMemoryBudget, RenderError, Renderer, ViewPlan};
use crate::scene::Scene;

#[derive(Debug, Args, Clone, Default)]
pub struct GpuMemoryArg {
    /// The most GPU memory a frame may take (render targets, shadow maps, SSAO, meshes), e.g.
    /// 512MiB or 2GiB; a bare number counts MiB. Default: 1 GiB on a software adapter
    /// (llvmpipe), 4 GiB on a GPU. A scene over it is refused with what costs most.
    #[arg(long, value_name = "SIZE", value_parser = parse_gpu_memory)]
    pub gpu_memory: Option<u64>,
}

fn parse_gpu_memory(text: &str) -> Result<u64, String> {
    parse_bytes(text)
}

impl GpuMemoryArg {
    /// The chosen budget, if one was given (else the renderer keeps its adapter's default).
    pub fn budget(&self) -> Option<GpuMemoryBudget> {
        self.gpu_memory.map(GpuMemoryBudget::chosen)
    }

    /// The chosen budget, else `device`'s adapter's default.
    pub fn budget_for(&self, device: &wgpu::Device) -> GpuMemoryBudget {
        self.budget()
            .unwrap_or_else(|| GpuMemoryBudget::for_adapter(&device.adapter_info()))
    }

    /// Sets the budget on `renderer`, then checks `scene` in `view` against it: a frame over
    /// it is the user's to change (exit 2), refused before any target or map is made.
    pub fn check(
        &self,
        renderer: &mut Renderer,
        scene: &Scene,
        view: ViewPlan,
    ) -> Result<(), UsageError> {
        if let Some(budget) = self.budget() {
            renderer.set_memory_budget(budget);
        }
        renderer.check_memory(scene, view).map_err(refusal)
    }
}

/// A frame over the budget as the user's mistake; other render errors stay what they are.
pub fn refusal(error: RenderError) -> UsageError {
    UsageError(error.to_string())
}
