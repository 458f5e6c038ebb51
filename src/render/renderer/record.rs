//! Recording one view of the prepared frame, stage by stage: each feature's pre-passes (once
//! per prepared frame), the scene pass into the scene target (linear radiance) — the objects,
//! with the features' groups bound, then the features' scene-stage draws — and each feature's
//! post-passes, the tone pass last, which writes the view's target.

use super::Renderer;
use super::features::COUNT;
use crate::render::core::stage::Stage;
use crate::render::core::target::PassOps;
use crate::render::core::target::RenderTarget;
use crate::render::draw_mode::DrawMode;
use crate::render::frame::{Objects, View, runs_in};
use crate::render::timing::{SCENE_SPAN, SpanRecorder};
use crate::shading::Evaluation;

/// Which features recorded their pre-passes in one view (by `Features::all` index).
pub(super) type PreRecorded = [bool; COUNT];

impl Renderer {
    /// Records `mode` into `target`, each pass timed by name through `spans` (a recorder that
    /// times nothing for an unmeasured view); returns the features whose pre-passes this view
    /// recorded. Creates nothing.
    pub(super) fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        mode: DrawMode,
        target: &RenderTarget,
        spans: &mut SpanRecorder<'_>,
    ) -> PreRecorded {
        let size = [target.width, target.height];
        if size != self.frame.size {
            log::warn!(
                "a {}×{} view of a frame prepared for {}×{}: its size-dependent effects are off",
                size[0],
                size[1],
                self.frame.size[0],
                self.frame.size[1]
            );
        }
        let Some(scene) = self.features.tone.scene_target(size, target.msaa) else {
            // No scene target of this size (never prepared, or refused): nothing can be drawn.
            log::warn!("no scene target for this view: it is cleared to the background");
            target.clear(encoder, self.background);
            return [false; COUNT];
        };
        let view = View {
            target,
            scene,
            mode,
            geometry: &self.geometry,
        };
        let features = self.features.all();
        let mut recorded = [false; COUNT];
        for (i, feature) in features.iter().enumerate() {
            if runs_in(*feature, Stage::Pre) && !self.frame.pre_recorded[i] {
                recorded[i] = feature.record_pre(encoder, &view, spans);
            }
        }
        self.record_scene_pass(encoder, &view, spans);
        for feature in features {
            if runs_in(feature, Stage::Post) {
                feature.record_post(encoder, &view, spans);
            }
        }
        recorded
    }

    /// The scene pass: cleared to the background, every object with its pass's pipeline (the
    /// lit ones with the mode's model), then what the features draw in it.
    fn record_scene_pass(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &View<'_>,
        spans: &mut SpanRecorder<'_>,
    ) {
        let features = self.features.all();
        let mode = view.mode;
        // Alpha 0 marks the background: the tone pass writes the background colour there
        // (a display value, never tone mapped) and mixes it in at MSAA edges.
        let clear = wgpu::Color::TRANSPARENT;
        let ops = PassOps {
            colour: wgpu::LoadOp::Clear(clear),
            depth: wgpu::LoadOp::Clear(1.0),
            keep_depth: features
                .iter()
                .any(|f| runs_in(*f, Stage::Post) && f.reads_scene_depth(mode)),
            srgb: false,
        };
        let timestamps = spans.pass(SCENE_SPAN);
        let statistics = spans.statistics();
        let target = view.target;
        let depth = &target.depth_view;
        let label = "Renderer::scene_pass";
        let mut pass = view
            .scene
            .begin_pass(encoder, label, ops, depth, timestamps);
        if let Some(set) = statistics {
            pass.begin_pipeline_statistics_query(set, 0);
        }
        self.geometry.bind_frame(&mut pass);
        for feature in features {
            if let (Some((group, _)), Some(bind_group)) =
                (feature.scene_layout(), feature.scene_group(view.size()))
            {
                pass.set_bind_group(group.index(), bind_group, &[]);
            }
        }
        let replaced = features
            .iter()
            .any(|f| runs_in(*f, Stage::Scene) && f.replaces_lit_objects(mode));
        for (draw, mesh) in self.geometry.draws(Objects::All) {
            if draw.lit && replaced {
                continue;
            }
            let lit_model = mode.lit_model().filter(|_| draw.lit);
            let kind = lit_model.map_or(
                crate::render::core::PassKind::Unlit,
                crate::render::core::PassKind::Lit,
            );
            pass.set_pipeline(self.pipeline(kind, target.msaa));
            self.geometry.bind_object(&mut pass, draw);
            if lit_model.is_some_and(|m| m.evaluation() == Evaluation::PerFace) {
                crate::render::frame::draw_per_face(&mut pass, draw, mesh);
            } else {
                crate::render::frame::draw_mesh(&mut pass, draw, mesh);
            }
        }
        for feature in features {
            if runs_in(feature, Stage::Scene) {
                feature.draw_in_scene(&mut pass, view);
            }
        }
        if statistics.is_some() {
            pass.end_pipeline_statistics_query();
        }
    }
}
