use std::f32::consts::TAU;

use glam::Vec3;

use super::{Mesh, MeshVertex};

/// A capped cylinder of radius 0.5 and height 1 along Y, centred at the origin, with
/// `segments` around. The side has smooth normals (its seam column is duplicated); each cap is a
/// fan with its own flat normal, so the rim has two vertices per point, one for each surface.
/// `4·segments + 4` vertices, `4·segments` triangles.
pub fn cylinder(segments: u32) -> Mesh {
    let around = |j: u32| {
        let theta = TAU * j as f32 / segments as f32;
        // Counter-clockwise about +Y as j grows (a right-handed turn takes X towards -Z).
        Vec3::new(theta.cos(), 0.0, -theta.sin())
    };
    let mut mesh = Mesh::default();
    // Side: a bottom and a top row of segments + 1 vertices.
    for y in [-0.5, 0.5] {
        for j in 0..=segments {
            let normal = around(j);
            mesh.vertices.push(MeshVertex {
                position: normal * 0.5 + Vec3::Y * y,
                normal,
            });
        }
    }
    let row = segments + 1;
    for j in 0..segments {
        let (a, b) = (j, j + 1);
        let (c, d) = (b + row, a + row);
        mesh.indices.extend_from_slice(&[a, b, c, a, c, d]);
    }
    // Caps: a centre and a ring each, all with the cap's normal.
    for (y, normal) in [(0.5, Vec3::Y), (-0.5, Vec3::NEG_Y)] {
        let centre = mesh.vertices.len() as u32;
        mesh.vertices.push(MeshVertex {
            position: Vec3::Y * y,
            normal,
        });
        for j in 0..segments {
            mesh.vertices.push(MeshVertex {
                position: around(j) * 0.5 + Vec3::Y * y,
                normal,
            });
        }
        for j in 0..segments {
            let a = centre + 1 + j;
            let b = centre + 1 + (j + 1) % segments;
            // The ring runs counter-clockwise seen from +Y: reverse it for the bottom cap.
            if y > 0.0 {
                mesh.indices.extend_from_slice(&[centre, a, b]);
            } else {
                mesh.indices.extend_from_slice(&[centre, b, a]);
            }
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_is_smooth_and_caps_are_flat() {
        let mesh = cylinder(8);
        // Side: two rows of 9; caps: a centre and 8 rim vertices each.
        assert_eq!(mesh.vertices.len(), 2 * 9 + 2 * 9);
        // Side: 8 quads; caps: 8 triangles each.
        assert_eq!(mesh.triangle_count(), 8 * 2 + 2 * 8);
        for v in &mesh.vertices[..18] {
            assert!(v.normal.y == 0.0 && (v.normal.length() - 1.0).abs() < 1e-6);
            let radial = Vec3::new(v.position.x, 0.0, v.position.z) * 2.0;
            assert!((radial - v.normal).length() < 1e-5);
        }
        for v in &mesh.vertices[18..] {
            assert_eq!(v.normal, Vec3::Y * v.position.y.signum());
        }
        for [a, b, c] in mesh.triangles() {
            let face = (b.position - a.position).cross(c.position - a.position);
            assert!(face.dot(a.normal) > 0.0, "triangle faces inward");
        }
    }
}
