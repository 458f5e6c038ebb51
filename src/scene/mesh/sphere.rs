use std::f32::consts::{PI, TAU};

use glam::Vec3;

use super::{Mesh, MeshVertex};

/// A UV sphere of radius 0.5 with `segments` around and `rings` from pole to pole, with smooth
/// normals. The seam column is duplicated; the degenerate triangles at the poles are left out.
pub fn uv_sphere(segments: u32, rings: u32) -> Mesh {
    let mut mesh = Mesh::default();
    for i in 0..=rings {
        let phi = PI * i as f32 / rings as f32;
        for j in 0..=segments {
            let theta = TAU * j as f32 / segments as f32;
            let normal = Vec3::new(phi.sin() * theta.cos(), phi.cos(), phi.sin() * theta.sin());
            mesh.vertices.push(MeshVertex {
                position: normal * 0.5,
                normal,
            });
        }
    }
    let row = segments + 1;
    for i in 0..rings {
        for j in 0..segments {
            let a = i * row + j;
            let (b, c, d) = (a + row, a + row + 1, a + 1);
            if i + 1 < rings {
                mesh.indices.extend_from_slice(&[a, c, b]);
            }
            if i > 0 {
                mesh.indices.extend_from_slice(&[a, d, c]);
            }
        }
    }
    mesh
}
