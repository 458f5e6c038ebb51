use std::collections::HashMap;

use glam::Vec3;

use super::{Mesh, MeshVertex};

/// A sphere of radius 0.5 made by splitting each triangle of an icosahedron into four,
/// `detail` times, and pushing the new vertices out onto the sphere: `20·4^detail` triangles
/// of nearly equal size, `10·4^detail + 2` shared vertices, smooth normals and no poles.
pub fn icosphere(detail: u32) -> Mesh {
    // The 12 vertices of an icosahedron are the corners of three golden rectangles.
    let t = (1.0 + 5.0_f32.sqrt()) / 2.0;
    let mut points: Vec<Vec3> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .into_iter()
    .map(|(x, y, z)| Vec3::new(x, y, z).normalize())
    .collect();
    // Counter-clockwise seen from outside.
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..detail {
        // Each edge's midpoint is made once and shared by the two triangles beside it.
        let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
        let mut midpoint = |a: u32, b: u32, points: &mut Vec<Vec3>| {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let m = (points[a as usize] + points[b as usize]).normalize();
                points.push(m);
                points.len() as u32 - 1
            })
        };
        let mut finer = Vec::with_capacity(faces.len() * 4);
        for [a, b, c] in faces {
            let ab = midpoint(a, b, &mut points);
            let bc = midpoint(b, c, &mut points);
            let ca = midpoint(c, a, &mut points);
            finer.extend_from_slice(&[[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = finer;
    }
    Mesh {
        vertices: points
            .into_iter()
            .map(|normal| MeshVertex {
                position: normal * 0.5,
                normal,
            })
            .collect(),
        indices: faces.into_iter().flatten().collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_follow_the_subdivision() {
        // An icosahedron has 12 vertices and 20 faces; each split adds one vertex per edge
        // (30, 120, 480, … edges) and turns every face into four.
        let expected = [(12, 20), (42, 80), (162, 320), (642, 1280)];
        for (detail, (v, t)) in expected.into_iter().enumerate() {
            let mesh = icosphere(detail as u32);
            assert_eq!(mesh.vertices.len(), v, "detail {detail}");
            assert_eq!(mesh.triangle_count(), t, "detail {detail}");
        }
    }

    #[test]
    fn lies_on_the_sphere_and_faces_out() {
        let mesh = icosphere(2);
        for v in &mesh.vertices {
            assert!((v.position.length() - 0.5).abs() < 1e-6);
            assert!((v.normal - v.position * 2.0).length() < 1e-5);
        }
        for [a, b, c] in mesh.triangles() {
            let face = (b.position - a.position).cross(c.position - a.position);
            assert!(face.dot(a.position) > 0.0, "triangle faces inward");
        }
    }
}
