//! GPU buffers for the meshes a scene uses, made when a mesh first appears (a scene edit),
//! never per frame, and bounded in number.
//!
//! A mirrored object (`Transform::mirrors`) is drawn through index buffers of the same vertices
//! with every triangle reversed, made the first time a mirrored draw of the mesh appears. One
//! decision for every pass that draws objects (scene, shadow depth, SSAO pre-pass, wireframe,
//! radiosity views): their pipelines keep culling back faces, and `cull: front` still means
//! the faces turned away from the light. Flipping the pipelines' front face instead would
//! double every pipeline, specialised ones included.

use std::collections::HashMap;

use super::core::Creator;
use super::core::vertex::{indexed_vertices, per_face_vertices};
use crate::render::error::RenderError;
use crate::scene::{Mesh, MeshKind};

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
    vertex_count: u32,
    /// Reversed winding, for mirrored draws; made when the first one appears.
    pub mirrored: Option<MirroredIndices>,
}

/// A mesh's triangles reversed (`a b c` → `a c b`), over its own vertex buffers.
pub struct MirroredIndices {
    /// Into [`GpuMesh::vertices`], [`GpuMesh::index_count`] of them.
    pub indices: wgpu::Buffer,
    /// Into [`GpuMesh::per_face`], [`GpuMesh::per_face_count`] of them.
    pub per_face: wgpu::Buffer,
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
    /// Makes sure every kind in `wanted` has buffers, and every kind in `mirrored` (a subset)
    /// its reversed indices too, then trims the cache to its bound, dropping meshes not in
    /// `wanted` first.
    /// A mesh larger than the device's buffers is refused with an error before it reaches wgpu.
    pub(crate) fn ensure(
        &mut self,
        creator: &mut Creator<'_>,
        wanted: &[MeshKind],
        mirrored: &[MeshKind],
    ) -> Result<(), RenderError> {
        let mut problem = None;
        for kind in wanted {
            if let Some(refusal) = self.refused.get(kind) {
                problem.get_or_insert_with(|| refusal.clone());
                continue;
            }
            if !self.meshes.contains_key(kind) {
                let before = creator.counts.buffers;
                match upload(creator, kind, &kind.generate()) {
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
        for kind in mirrored {
            let Some(mesh) = self.meshes.get_mut(kind) else {
                continue;
            };
            if mesh.mirrored.is_some() || mesh.index_count == 0 {
                continue;
            }
            let before = creator.counts.buffers;
            let source = kind.generate();
            if mesh.matches(&source) {
                mesh.mirrored = Some(reverse(creator, kind, &source));
            } else {
                // The file changed since it was uploaded: both forms from the new mesh, or
                // refused as a new mesh would be (so it is not generated again each frame).
                match upload(creator, kind, &source) {
                    Ok(mut fresh) => {
                        fresh.mirrored = Some(reverse(creator, kind, &source));
                        *mesh = fresh;
                    }
                    Err(refusal) => {
                        self.meshes.remove(kind);
                        if self.refused.len() >= MAX_CACHED_MESHES {
                            self.refused.clear();
                        }
                        self.refused.insert(kind.clone(), refusal.clone());
                        problem.get_or_insert(refusal);
                    }
                }
            }
            self.buffers_created += creator.counts.buffers - before;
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

impl GpuMesh {
    /// Whether `mesh` is the one these buffers were made from (an OBJ file may have changed).
    fn matches(&self, mesh: &Mesh) -> bool {
        mesh.indices.len() == self.index_count as usize
            && mesh.vertices.len() == self.vertex_count as usize
    }
}

fn upload(creator: &mut Creator<'_>, kind: &MeshKind, mesh: &Mesh) -> Result<GpuMesh, RenderError> {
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
    let vertices = indexed_vertices(mesh);
    let per_face = per_face_vertices(mesh);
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
        vertex_count: mesh.vertices.len() as u32,
        mirrored: None,
    })
}

/// The reversed index buffers of `mesh` (smaller than the buffers [`upload`] checked).
fn reverse(creator: &mut Creator<'_>, kind: &MeshKind, mesh: &Mesh) -> MirroredIndices {
    let label = kind.describe();
    let smooth: Vec<u32> = (mesh.indices.chunks_exact(3))
        .flat_map(|t| [t[0], t[2], t[1]])
        .collect();
    // The per-face buffer holds triangle t's corners at 3t, 3t + 1, 3t + 2.
    let triangles = (mesh.indices.len() / 3) as u32;
    let per_face: Vec<u32> = (0..triangles)
        .flat_map(|t| [3 * t, 3 * t + 2, 3 * t + 1])
        .collect();
    let mut buffer = |what: &str, contents: &[u32]| {
        creator.buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(&format!("GpuMesh::{what}({label})")),
            contents: bytemuck::cast_slice(contents),
            usage: wgpu::BufferUsages::INDEX,
        })
    };
    MirroredIndices {
        indices: buffer("mirrored_indices", &smooth),
        per_face: buffer("mirrored_per_face", &per_face),
    }
}
