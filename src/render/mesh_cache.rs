//! GPU buffers for the meshes a scene uses, made when a mesh first appears (a scene edit),
//! never per frame, and bounded in number.

use std::collections::HashMap;

use super::core::Creator;
use super::core::vertex::{indexed_vertices, per_face_vertices};
use crate::render::error::RenderError;
use crate::scene::MeshKind;

/// Meshes kept beyond those the current scene uses, so switching detail back and forth is cheap.
pub const MAX_CACHED_MESHES: usize = 32;

/// One mesh in both forms the pipelines draw.
pub struct GpuMesh {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
    /// Three vertices per triangle with face normals and centroids, for Flat.
    pub per_face: wgpu::Buffer,
    pub per_face_count: u32,
}

#[derive(Default)]
pub struct MeshCache {
    meshes: HashMap<MeshKind, GpuMesh>,
    /// Meshes too large for this device, with why, so they are not generated again each frame.
    refused: HashMap<MeshKind, RenderError>,
    /// How many GPU buffers were ever created here: stays put while the scene's meshes do. The
    /// same buffers are counted in the renderer's [`super::ResourceCounts`].
    pub buffers_created: u64,
}

impl MeshCache {
    /// Makes sure every kind in `wanted` has buffers, then trims the cache to its bound,
    /// dropping meshes not in `wanted` first.
    /// A mesh larger than the device's buffers is refused with an error before it reaches wgpu.
    pub(crate) fn ensure(
        &mut self,
        creator: &mut Creator<'_>,
        wanted: &[MeshKind],
    ) -> Result<(), RenderError> {
        let mut problem = None;
        for kind in wanted {
            if let Some(refusal) = self.refused.get(kind) {
                problem.get_or_insert_with(|| refusal.clone());
                continue;
            }
            if !self.meshes.contains_key(kind) {
                let before = creator.counts.buffers;
                match upload(creator, kind) {
                    Ok(mesh) => {
                        self.buffers_created += creator.counts.buffers - before;
                        self.meshes.insert(kind.clone(), mesh);
                    }
                    Err(refusal) => {
                        if self.refused.len() >= MAX_CACHED_MESHES {
                            self.refused.clear();
                        }
                        self.refused.insert(kind.clone(), refusal.clone());
                        problem.get_or_insert(refusal);
                    }
                }
            }
        }
        if self.meshes.len() > MAX_CACHED_MESHES {
            self.meshes.retain(|kind, _| wanted.contains(kind));
        }
        problem.map_or(Ok(()), Err)
    }

    /// The buffers for `kind`; none for an empty mesh (an OBJ file that failed to load), which
    /// wgpu cannot bind.
    pub fn get(&self, kind: &MeshKind) -> Option<&GpuMesh> {
        self.meshes.get(kind).filter(|m| m.index_count > 0)
    }
}

fn upload(creator: &mut Creator<'_>, kind: &MeshKind) -> Result<GpuMesh, RenderError> {
    let mesh = kind.generate();
    let label = kind.describe();
    // The per-face buffer is the largest: three vertices of its own per triangle.
    let bytes = (mesh.indices.len() * std::mem::size_of::<super::GpuVertex>()) as u64;
    let max = creator.device.limits().max_buffer_size;
    if bytes > max {
        return Err(RenderError::MeshTooLarge {
            mesh: label,
            bytes,
            max,
        });
    }
    let mut buffer = |what: &str, contents: &[u8], usage| {
        creator.buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&format!("GpuMesh::{what}({label})")),
            contents,
            usage,
        })
    };
    let vertices = indexed_vertices(&mesh);
    let per_face = per_face_vertices(&mesh);
    Ok(GpuMesh {
        vertices: buffer(
            "vertices",
            bytemuck::cast_slice(&vertices),
            wgpu::BufferUsages::VERTEX,
        ),
        indices: buffer(
            "indices",
            bytemuck::cast_slice(&mesh.indices),
            wgpu::BufferUsages::INDEX,
        ),
        index_count: mesh.indices.len() as u32,
        per_face: buffer(
            "per_face",
            bytemuck::cast_slice(&per_face),
            wgpu::BufferUsages::VERTEX,
        ),
        per_face_count: per_face.len() as u32,
    })
}
