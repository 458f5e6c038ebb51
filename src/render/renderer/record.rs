//! Recording one scene pass: the shadow maps once per prepared frame, SSAO's passes for a lit
//! mode, the scene pass itself and, for direct + indirect, the indirect light added over it.

use std::sync::atomic::Ordering;

use super::{OBJECT_SLOT_SIZE, Renderer};
use crate::render::pipelines::PassKind;
use crate::render::target::PassOps;
use crate::render::timing::{SCENE_SPAN, SpanRecorder};
use crate::render::{DrawMode, RenderTarget};
use crate::scene::OutputMode;
use crate::shading::Evaluation;

impl Renderer {
    pub(super) fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        mode: DrawMode,
        target: &RenderTarget,
        spans: &mut SpanRecorder<'_>,
    ) {
        // The maps first, once per prepared frame: this scene pass and any later one read them.
        if !self.maps_recorded.swap(true, Ordering::Relaxed) {
            let casters = self.draws.iter().filter(|d| d.casts).filter_map(|d| {
                Some((self.meshes.get(&d.mesh)?, d.slot * OBJECT_SLOT_SIZE as u32))
            });
            self.shadows.encode(
                encoder,
                &self.frame_bind_group,
                &self.object_bind_group,
                casters,
                spans,
            );
        }
        let bg = self.background;
        let clear = wgpu::Color {
            r: f64::from(bg.x),
            g: f64::from(bg.y),
            b: f64::from(bg.z),
            a: 1.0,
        };
        // SSAO's passes come first, in the same encoder; the scene pass reads their result.
        let ao_group = match mode.lit_model() {
            Some(_) => self.ao.encode(&self.device, encoder, target, spans, |p| {
                self.draw_lit_geometry(p)
            }),
            None => None,
        };
        let ao_group = ao_group.unwrap_or_else(|| self.ao.off_group());
        // Radiosity modes draw the patch mesh in place of the lit objects; direct + indirect
        // adds the indirect light in a second pass, which reads this one's depth.
        let radiosity = match mode {
            DrawMode::RadiositySolution => Some(true),
            DrawMode::RadiosityPatches => Some(false),
            _ => None,
        };
        let indirect =
            matches!(mode, DrawMode::LitPlusIndirect(_)) && self.radiosity.has_solution();
        let views = (radiosity.is_some() || indirect).then(|| {
            let layouts = (&self.pipelines.frame_layout, self.pipelines.layout());
            self.radiosity.pipelines(&self.device, layouts)
        });
        let ops = PassOps {
            colour: wgpu::LoadOp::Clear(clear),
            depth: wgpu::LoadOp::Clear(1.0),
            keep_depth: indirect,
            srgb: false,
        };
        let timestamp_writes = spans.pass(SCENE_SPAN);
        let statistics = spans.statistics();
        let mut pass =
            target.begin_pass_with(encoder, "Renderer::scene_pass", ops, timestamp_writes);
        if let Some(set) = statistics {
            pass.begin_pipeline_statistics_query(set, 0);
        }
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        // Without a solution the lit objects are drawn black: nothing is computed yet.
        let mut black = None;
        if let (Some(smooth), Some(views)) = (radiosity, views)
            && !self
                .radiosity
                .draw_solution(&mut pass, views, smooth, target.msaa)
        {
            black = Some(views.black(target.msaa));
        }
        // After the patch pipelines (whose layout is group 0 alone): what the others read.
        pass.set_bind_group(2, self.shadows.bind_group(), &[]);
        pass.set_bind_group(3, &ao_group, &[]);
        for draw in &self.draws {
            let Some(mesh) = self.meshes.get(&draw.mesh) else {
                continue;
            };
            if draw.lit && radiosity.is_some() && black.is_none() {
                continue;
            }
            let lit_model = mode.lit_model().filter(|_| draw.lit);
            let kind = lit_model.map_or(PassKind::Unlit, PassKind::Lit);
            match black {
                Some(pipeline) if draw.lit => pass.set_pipeline(pipeline),
                _ => pass.set_pipeline(self.pipeline(kind, target.msaa)),
            }
            let offset = draw.slot * OBJECT_SLOT_SIZE as u32;
            pass.set_bind_group(1, &self.object_bind_group, &[offset]);
            if lit_model.is_some_and(|m| m.evaluation() == Evaluation::PerFace) {
                pass.set_vertex_buffer(0, mesh.per_face.slice(..));
                pass.draw(0..mesh.per_face_count, 0..1);
            } else {
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            }
        }
        if self.wireframe && mode.lit_model().is_some() {
            self.encode_wireframe(&mut pass, target);
        }
        if statistics.is_some() {
            pass.end_pipeline_statistics_query();
        }
        drop(pass);
        if let (true, Some(views)) = (indirect, views) {
            // Linear output is sRGB-encoded: added through the sRGB view, the sum is linear.
            let srgb = self.constants.output == OutputMode::Linear && target.srgb_views.is_some();
            let ops = PassOps {
                colour: wgpu::LoadOp::Load,
                depth: wgpu::LoadOp::Load,
                keep_depth: false,
                srgb,
            };
            let mut pass = target.begin_pass_with(encoder, "Renderer::indirect_pass", ops, None);
            pass.set_bind_group(0, &self.frame_bind_group, &[]);
            self.radiosity
                .draw_indirect(&mut pass, views, target.msaa, srgb);
        }
    }

    /// The lit objects with their smooth normals, for the AO pre-pass (whose pipeline is set).
    pub(super) fn draw_lit_geometry(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        for draw in self.draws.iter().filter(|d| d.lit) {
            let Some(mesh) = self.meshes.get(&draw.mesh) else {
                continue;
            };
            let offset = draw.slot * OBJECT_SLOT_SIZE as u32;
            pass.set_bind_group(1, &self.object_bind_group, &[offset]);
            pass.set_vertex_buffer(0, mesh.vertices.slice(..));
            pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..mesh.index_count, 0, 0..1);
        }
    }
}
