//! Drawing a radiosity solution (shaders/radiosity.wgsl): the patch mesh with B per vertex
//! (Gouraud) or per patch (flat), or its emission + indirect light added over a lit pass.
//!
//! The mesh's buffers are made once per [`PatchMesh::revision`]; a new solution on the same
//! mesh only rewrites the values. The pipelines are built in the prepare of the first frame
//! that draws a radiosity mode (most renderers never draw one).
//!
//! A [`Feature`]: in the radiosity-only and patch views it draws the patch mesh in the scene
//! pass instead of the lit objects ([`Stage::Scene`]); in direct + indirect it adds the
//! indirect light over the lit pass in a post-pass ([`Stage::Post`]).

mod pipelines;

use glam::Vec3;

pub(crate) use pipelines::ViewPipelines;

use crate::radiosity::{PatchMesh, RadiosityFrame, Solution};
use crate::render::core::Creator;
use crate::render::core::scene_target::SceneFormat;
use crate::render::core::stage::Stage;
use crate::render::core::target::PassOps;
use crate::render::draw_mode::DrawMode;
use crate::render::error::RenderError;
use crate::render::frame::{Feature, FeaturePass, Objects, Prepare, View, draw_mesh};
use crate::render::shaders::{Module, ShaderSource, embedded_source};
use crate::render::timing::SpanRecorder;

struct PatchBuffers {
    revision: u64,
    positions: wgpu::Buffer,
    indices: wgpu::Buffer,
    values: wgpu::Buffer,
    vertex_count: u32,
    triangle_count: u32,
    scratch: Vec<[f32; 3]>,
}

const VALUE_SIZE: u64 = std::mem::size_of::<[f32; 3]>() as u64;

/// The solution the radiosity modes show, and the pipelines that draw it.
pub(crate) struct RadiosityDraw {
    buffers: Option<PatchBuffers>,
    shown: bool,
    /// The radiosity module's source: embedded, or the last good one live editing gave.
    source: ShaderSource,
    /// Built in the prepare of the first frame that draws a radiosity mode, with the layouts
    /// they were built with (for live editing's rebuild).
    pipelines: Option<(ViewPipelines, Layouts)>,
}

/// The frame group's layout, the scene pipelines' layout and the scene target's format.
type Layouts = (wgpu::BindGroupLayout, wgpu::PipelineLayout, SceneFormat);

impl Default for RadiosityDraw {
    fn default() -> Self {
        Self {
            buffers: None,
            shown: false,
            source: embedded_source(Module::Radiosity),
            pipelines: None,
        }
    }
}

/// Whether `mode` draws something of a radiosity solution.
fn draws_radiosity(mode: DrawMode) -> bool {
    matches!(
        mode,
        DrawMode::RadiositySolution | DrawMode::RadiosityPatches | DrawMode::LitPlusIndirect(_)
    )
}

impl RadiosityDraw {
    /// Takes `frame`'s solution: the mesh's buffers are made only for a mesh revision not
    /// uploaded yet; otherwise only the values are rewritten. A solution that does not fit its
    /// mesh is logged and not shown.
    pub fn set(&mut self, creator: &mut Creator<'_>, queue: &wgpu::Queue, frame: &RadiosityFrame) {
        let (mesh, solution) = (&*frame.mesh, &*frame.solution);
        let n = mesh.patches.len();
        if solution.revision != mesh.revision
            || solution.radiosity.len() != n
            || solution.indirect.len() != n
            || mesh.triangles.is_empty()
        {
            log::warn!(
                "radiosity solution of mesh {} ({} patches) does not fit mesh {} ({n} patches)",
                solution.revision,
                solution.radiosity.len(),
                mesh.revision
            );
            self.shown = false;
            return;
        }
        if self.buffers.as_ref().map(|b| b.revision) != Some(mesh.revision) {
            self.buffers = Some(PatchBuffers::new(creator, mesh));
        }
        if let Some(buffers) = &mut self.buffers {
            buffers.write_values(queue, mesh, solution);
            self.shown = true;
        }
    }

    /// Forgets the solution (the buffers are kept for the next one).
    pub fn clear(&mut self) {
        self.shown = false;
    }

    pub fn has_solution(&self) -> bool {
        self.shown
    }

    /// The solution's patch mesh, B per vertex (`smooth`) or per patch; false when there is no
    /// solution to draw.
    fn draw_solution(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipelines: &ViewPipelines,
        smooth: bool,
        view: &View<'_>,
    ) -> bool {
        let Some(b) = self.buffers.as_ref().filter(|_| self.shown) else {
            return false;
        };
        pass.set_pipeline(pipelines.solution(view.target.msaa));
        view.geometry.bind_frame(pass);
        let (v, flat) = (u64::from(b.vertex_count), 3 * u64::from(b.triangle_count));
        if smooth {
            pass.set_vertex_buffer(0, b.positions.slice(..v * VALUE_SIZE));
            pass.set_vertex_buffer(1, b.values.slice(..v * VALUE_SIZE));
            pass.set_index_buffer(b.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..flat as u32, 0, 0..1);
        } else {
            pass.set_vertex_buffer(0, b.positions.slice(v * VALUE_SIZE..));
            pass.set_vertex_buffer(1, b.values.slice(2 * v * VALUE_SIZE..));
            pass.draw(0..flat as u32, 0..1);
        }
        true
    }

    /// Without a solution the lit objects are drawn black: nothing is computed yet.
    fn draw_black(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipelines: &ViewPipelines,
        view: &View<'_>,
    ) {
        pass.set_pipeline(pipelines.black(view.target.msaa));
        for (draw, mesh) in view.geometry.draws(Objects::Lit) {
            view.geometry.bind_object(pass, draw);
            draw_mesh(pass, draw, mesh);
        }
    }
}

const PASSES: &[FeaturePass] = &[
    FeaturePass {
        name: "radiosity",
        stage: Stage::Scene,
    },
    FeaturePass {
        name: "indirect",
        stage: Stage::Post,
    },
];

impl Feature for RadiosityDraw {
    fn name(&self) -> &'static str {
        "radiosity views"
    }

    fn passes(&self) -> &'static [FeaturePass] {
        PASSES
    }

    fn modules(&self) -> &'static [Module] {
        &[Module::Radiosity]
    }

    /// The pipelines, the first time a frame draws a radiosity mode (most renderers never do).
    fn prepare(&mut self, frame: &mut Prepare<'_>) -> Result<(), RenderError> {
        if self.pipelines.is_none() && frame.plan.modes.iter().any(|&m| draws_radiosity(m)) {
            let layouts = (&frame.layouts.frame, frame.scene_layout);
            let format = frame.scene_format;
            let built = ViewPipelines::new(&mut frame.creator, layouts, &self.source, format);
            let layouts = (
                frame.layouts.frame.clone(),
                frame.scene_layout.clone(),
                format,
            );
            self.pipelines = Some((built, layouts));
        }
        Ok(())
    }

    fn replaces_lit_objects(&self, mode: DrawMode) -> bool {
        matches!(
            mode,
            DrawMode::RadiositySolution | DrawMode::RadiosityPatches
        )
    }

    fn draw_in_scene(&self, pass: &mut wgpu::RenderPass<'_>, view: &View<'_>) {
        let Some((pipelines, _)) = &self.pipelines else {
            return;
        };
        let smooth = match view.mode {
            DrawMode::RadiositySolution => true,
            DrawMode::RadiosityPatches => false,
            _ => return,
        };
        if !self.draw_solution(pass, pipelines, smooth, view) {
            self.draw_black(pass, pipelines, view);
        }
    }

    fn reads_scene_depth(&self, mode: DrawMode) -> bool {
        matches!(mode, DrawMode::LitPlusIndirect(_)) && self.shown
    }

    /// Direct + indirect: the solution's emission + indirect light added over the lit pass in
    /// the scene target (linear light, before the tone pass), depth-tested against it.
    fn record_post(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &View<'_>,
        spans: &mut SpanRecorder<'_>,
    ) {
        let (Some((pipelines, _)), Some(b)) = (&self.pipelines, &self.buffers) else {
            return;
        };
        if !self.reads_scene_depth(view.mode) {
            return;
        }
        let target = view.target;
        let ops = PassOps {
            colour: wgpu::LoadOp::Load,
            depth: wgpu::LoadOp::Load,
            // The tone pass after it maps only the pixels that hold a depth.
            keep_depth: true,
            srgb: false,
        };
        let timed = spans.pass("indirect");
        let label = "RadiosityDraw::indirect_pass";
        let depth = &target.depth_view;
        let mut pass = view.scene.begin_pass(encoder, label, ops, depth, timed);
        view.geometry.bind_frame(&mut pass);
        let v = u64::from(b.vertex_count) * VALUE_SIZE;
        pass.set_pipeline(pipelines.add(target.msaa));
        pass.set_vertex_buffer(0, b.positions.slice(..v));
        pass.set_vertex_buffer(1, b.values.slice(v..2 * v));
        pass.set_index_buffer(b.indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..3 * b.triangle_count, 0, 0..1);
    }

    fn rebuild(
        &mut self,
        creator: &mut Creator<'_>,
        _module: Module,
        source: &ShaderSource,
    ) -> Result<(), String> {
        self.source = source.clone();
        if let Some((pipelines, (frame, scene, format))) = &mut self.pipelines {
            *pipelines = ViewPipelines::new(creator, (frame, scene), source, *format);
        }
        Ok(())
    }
}

impl PatchBuffers {
    fn new(creator: &mut Creator<'_>, mesh: &PatchMesh) -> Self {
        use wgpu::util::BufferInitDescriptor;
        let mut positions: Vec<[f32; 3]> = mesh.vertices.iter().map(|v| v.to_array()).collect();
        for t in 0..mesh.triangles.len() {
            positions.extend(mesh.triangle(t).map(|p| p.to_array()));
        }
        let indices: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
        let (v, t) = (mesh.vertices.len(), mesh.triangles.len());
        let positions = creator.buffer_init(&BufferInitDescriptor {
            label: Some("RadiosityDraw::positions"),
            contents: bytemuck::cast_slice(&positions),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = creator.buffer_init(&BufferInitDescriptor {
            label: Some("RadiosityDraw::indices"),
            contents: bytemuck::cast_slice(&indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let values = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("RadiosityDraw::values"),
            size: (2 * v + 3 * t) as u64 * VALUE_SIZE,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            revision: mesh.revision,
            positions,
            indices,
            values,
            vertex_count: v as u32,
            triangle_count: t as u32,
            scratch: Vec::with_capacity(2 * v + 3 * t),
        }
    }

    fn write_values(&mut self, queue: &wgpu::Queue, mesh: &PatchMesh, solution: &Solution) {
        let extra: Vec<Vec3> = mesh
            .patches
            .iter()
            .zip(&solution.indirect)
            .map(|(p, indirect)| p.emission + *indirect)
            .collect();
        let values = &mut self.scratch;
        values.clear();
        values.extend(
            mesh.vertex_values(&solution.radiosity)
                .iter()
                .map(|b| b.to_array()),
        );
        values.extend(mesh.vertex_values(&extra).iter().map(|e| e.to_array()));
        for &patch in &mesh.triangle_patch {
            let b = solution.radiosity[patch as usize].to_array();
            values.extend([b, b, b]);
        }
        queue.write_buffer(&self.values, 0, bytemuck::cast_slice(values));
    }
}
