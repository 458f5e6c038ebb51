use std::f32::consts::TAU;

use glam::Vec3;

use super::{Mesh, MeshVertex};

/// Distance from the centre to the middle of the tube.
pub const TORUS_MAJOR_RADIUS: f32 = 0.35;
/// Radius of the tube: the torus spans 1.0 across and 0.3 high.
pub const TORUS_MINOR_RADIUS: f32 = 0.15;

/// A torus lying in the XZ plane around the Y axis, centred at the origin, with `segments`
/// around the Y axis and `rings` around the tube, and smooth normals. Both seams are
/// duplicated: `(segments + 1)·(rings + 1)` vertices, `2·segments·rings` triangles.
pub fn torus(segments: u32, rings: u32) -> Mesh {
    let (major, minor) = (TORUS_MAJOR_RADIUS, TORUS_MINOR_RADIUS);
    let mut mesh = Mesh::default();
    for i in 0..=rings {
        let phi = TAU * i as f32 / rings as f32;
        for j in 0..=segments {
            let theta = TAU * j as f32 / segments as f32;
            // Counter-clockwise about +Y as j grows; the tube circle turns from outward to up.
            let radial = Vec3::new(theta.cos(), 0.0, -theta.sin());
            let normal = radial * phi.cos() + Vec3::Y * phi.sin();
            mesh.vertices.push(MeshVertex {
                position: radial * major + normal * minor,
                normal,
            });
        }
    }
    let row = segments + 1;
    for i in 0..rings {
        for j in 0..segments {
            let a = i * row + j;
            let (b, c, d) = (a + 1, a + row + 1, a + row);
            mesh.indices.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tube_surrounds_the_core_circle() {
        let mesh = torus(12, 6);
        assert_eq!(mesh.vertices.len(), 13 * 7);
        assert_eq!(mesh.triangle_count(), 2 * 12 * 6);
        for v in &mesh.vertices {
            // The nearest point of the core circle is one tube radius away, along the normal.
            let flat = Vec3::new(v.position.x, 0.0, v.position.z);
            let core = flat.normalize() * TORUS_MAJOR_RADIUS;
            assert!((v.position - core - v.normal * TORUS_MINOR_RADIUS).length() < 1e-5);
            assert!((v.normal.length() - 1.0).abs() < 1e-5);
        }
        for [a, b, c] in mesh.triangles() {
            let face = (b.position - a.position).cross(c.position - a.position);
            assert!(face.dot(a.normal) > 0.0, "triangle faces inward");
        }
    }
}
