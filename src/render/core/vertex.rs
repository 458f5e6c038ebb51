//! The vertex format every pipeline reads, and the two buffers built from a mesh.

use bytemuck::{Pod, Zeroable};

use crate::scene::Mesh;

/// `face_center` is the triangle's centroid in per-face buffers (Flat) and the position itself
/// in indexed buffers, so one layout serves every model.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct GpuVertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub face_center: [f32; 3],
}

impl GpuVertex {
    pub const LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<GpuVertex>() as wgpu::BufferAddress,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x3],
    };
}

/// Shared vertices for indexed drawing (smooth and per-vertex models).
pub fn indexed_vertices(mesh: &Mesh) -> Vec<GpuVertex> {
    mesh.vertices
        .iter()
        .map(|v| GpuVertex {
            position: v.position.into(),
            normal: v.normal.into(),
            face_center: v.position.into(),
        })
        .collect()
}

/// Three vertices of its own per triangle, carrying the face normal and centroid (Flat).
pub fn per_face_vertices(mesh: &Mesh) -> Vec<GpuVertex> {
    let mut out = Vec::with_capacity(mesh.indices.len());
    for [a, b, c] in mesh.triangles() {
        let centre = (a.position + b.position + c.position) / 3.0;
        let mut normal = (b.position - a.position)
            .cross(c.position - a.position)
            .normalize_or_zero();
        if normal.dot(a.normal) < 0.0 {
            normal = -normal;
        }
        for v in [a, b, c] {
            out.push(GpuVertex {
                position: v.position.into(),
                normal: normal.into(),
                face_center: centre.into(),
            });
        }
    }
    out
}
