//! Drawing a radiosity solution (shaders/radiosity.wgsl): the patch mesh with B per vertex
//! (Gouraud) or per patch (flat), or its emission + indirect light added over a lit pass.
//!
//! The mesh's buffers are made once per [`PatchMesh::revision`]; a new solution on the same
//! mesh only rewrites the values. The pipelines are built the first time a radiosity mode is
//! drawn (most renderers never draw one), and counted apart like the AO's.

mod pipelines;

use std::sync::OnceLock;

use glam::Vec3;

pub(crate) use pipelines::ViewPipelines;

use super::resources::{Creator, ResourceCounts};
use super::target::Msaa;
use crate::radiosity::{PatchMesh, RadiosityFrame, Solution};

/// The uploaded patch mesh: positions (smooth vertices, then three per triangle), the
/// triangles' indices into the smooth ones, and the values drawn at each position.
struct PatchBuffers {
    revision: u64,
    positions: wgpu::Buffer,
    indices: wgpu::Buffer,
    /// Smooth B (V), smooth emission + indirect (V), then flat B (3 per triangle).
    values: wgpu::Buffer,
    vertex_count: u32,
    triangle_count: u32,
    /// Reused for every upload of values.
    scratch: Vec<[f32; 3]>,
}

const VALUE_SIZE: u64 = std::mem::size_of::<[f32; 3]>() as u64;

#[derive(Default)]
pub(crate) struct RadiosityDraw {
    buffers: Option<PatchBuffers>,
    /// Whether `buffers` holds a solution to draw (false after [`RadiosityDraw::clear`]).
    shown: bool,
    pipelines: OnceLock<(ViewPipelines, ResourceCounts)>,
}

impl RadiosityDraw {
    /// Uploads `frame`: new buffers when its mesh is not the uploaded one, else only the
    /// values. A solution that does not fit its mesh is refused (and nothing is shown).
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

    pub fn clear(&mut self) {
        self.shown = false;
    }

    pub fn has_solution(&self) -> bool {
        self.shown
    }

    /// The pipelines, built on first use with `layouts` (frame group alone; the renderer's).
    pub fn pipelines(
        &self,
        device: &wgpu::Device,
        layouts: (&wgpu::BindGroupLayout, &wgpu::PipelineLayout),
    ) -> &ViewPipelines {
        &self
            .pipelines
            .get_or_init(|| {
                let mut counts = ResourceCounts::default();
                let built = ViewPipelines::new(&mut Creator::new(device, &mut counts), layouts);
                (built, counts)
            })
            .0
    }

    /// Objects the pipelines' first use created (the renderer's counts do not hold them).
    pub fn created_while_recording(&self) -> ResourceCounts {
        self.pipelines.get().map(|(_, c)| *c).unwrap_or_default()
    }

    /// Draws the patch mesh in B, Gouraud (`smooth`) or flat; false with no solution set.
    /// Group 0 (the frame) must be bound.
    pub fn draw_solution(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipelines: &ViewPipelines,
        smooth: bool,
        msaa: Msaa,
    ) -> bool {
        let Some(b) = self.buffers.as_ref().filter(|_| self.shown) else {
            return false;
        };
        pass.set_pipeline(pipelines.solution(msaa));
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

    /// Adds emission + indirect per vertex over what the pass holds (its depth loaded).
    pub fn draw_indirect(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipelines: &ViewPipelines,
        msaa: Msaa,
        srgb: bool,
    ) {
        let Some(b) = self.buffers.as_ref().filter(|_| self.shown) else {
            return;
        };
        let v = u64::from(b.vertex_count) * VALUE_SIZE;
        pass.set_pipeline(pipelines.add(msaa, srgb));
        pass.set_vertex_buffer(0, b.positions.slice(..v));
        pass.set_vertex_buffer(1, b.values.slice(v..2 * v));
        pass.set_index_buffer(b.indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..3 * b.triangle_count, 0, 0..1);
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
