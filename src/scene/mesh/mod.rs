//! Meshes generated in code. Each generator returns triangles wound counter-clockwise seen from
//! outside, with unit normals.

mod cube;
mod plane;
mod sphere;

use glam::Vec3;
use serde::{Deserialize, Serialize};

pub use cube::cube;
pub use plane::plane;
pub use sphere::uv_sphere;

/// Limits that keep generated meshes within what a GPU buffer holds comfortably.
pub const MAX_SUBDIVISIONS: u32 = 256;
pub const MIN_SPHERE_SEGMENTS: u32 = 3;
pub const MAX_SPHERE_SEGMENTS: u32 = 2048;

/// Which mesh an object uses, with its detail parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MeshKind {
    /// Unit cube centred at the origin; each face an N×N grid with that face's normal.
    /// `subdivisions: 1` is the thesis's cube (24 vertices).
    Cube { subdivisions: u32 },
    /// UV sphere of radius 0.5 with smooth normals.
    Sphere { segments: u32, rings: u32 },
    /// 2×2 square in the XZ plane facing +Y, as an N×N grid.
    Plane { subdivisions: u32 },
}

impl MeshKind {
    pub fn generate(self) -> Mesh {
        match self {
            MeshKind::Cube { subdivisions } => cube(subdivisions.clamp(1, MAX_SUBDIVISIONS)),
            MeshKind::Sphere { segments, rings } => uv_sphere(
                segments.clamp(MIN_SPHERE_SEGMENTS, MAX_SPHERE_SEGMENTS),
                rings.clamp(2, MAX_SPHERE_SEGMENTS),
            ),
            MeshKind::Plane { subdivisions } => plane(subdivisions.clamp(1, MAX_SUBDIVISIONS)),
        }
    }

    /// Why these parameters are out of range, if they are.
    pub fn check(self) -> Result<(), String> {
        let within = |name: &str, v: u32, lo: u32, hi: u32| {
            if (lo..=hi).contains(&v) {
                Ok(())
            } else {
                Err(format!("{name} is {v}, expected {lo}..={hi}"))
            }
        };
        match self {
            MeshKind::Cube { subdivisions } | MeshKind::Plane { subdivisions } => {
                within("subdivisions", subdivisions, 1, MAX_SUBDIVISIONS)
            }
            MeshKind::Sphere { segments, rings } => {
                within(
                    "segments",
                    segments,
                    MIN_SPHERE_SEGMENTS,
                    MAX_SPHERE_SEGMENTS,
                )?;
                within("rings", rings, 2, MAX_SPHERE_SEGMENTS)
            }
        }
    }

    /// Short human description, e.g. "cube 4×4".
    pub fn describe(self) -> String {
        match self {
            MeshKind::Cube { subdivisions } => format!("cube {subdivisions}×{subdivisions}"),
            MeshKind::Sphere { segments, rings } => format!("sphere {segments}×{rings}"),
            MeshKind::Plane { subdivisions } => format!("plane {subdivisions}×{subdivisions}"),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshVertex {
    pub position: Vec3,
    pub normal: Vec3,
}

/// An indexed triangle list in object space.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub vertices: Vec<MeshVertex>,
    pub indices: Vec<u32>,
}

impl Mesh {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The triangles' vertices, three at a time.
    pub fn triangles(&self) -> impl Iterator<Item = [MeshVertex; 3]> + '_ {
        self.indices.chunks_exact(3).map(|t| {
            [
                self.vertices[t[0] as usize],
                self.vertices[t[1] as usize],
                self.vertices[t[2] as usize],
            ]
        })
    }

    /// Appends an (N+1)×(N+1) grid spanning `origin + s·u + t·v` for s, t in 0..1, all with
    /// `normal`; `u × v` must point along `normal` so the triangles face it.
    fn push_grid(&mut self, origin: Vec3, u: Vec3, v: Vec3, normal: Vec3, n: u32) {
        let base = self.vertices.len() as u32;
        let step = 1.0 / n as f32;
        for j in 0..=n {
            for i in 0..=n {
                let position = origin + u * (i as f32 * step) + v * (j as f32 * step);
                self.vertices.push(MeshVertex { position, normal });
            }
        }
        let row = n + 1;
        for j in 0..n {
            for i in 0..n {
                let a = base + j * row + i;
                let (b, c, d) = (a + 1, a + row + 1, a + row);
                self.indices.extend_from_slice(&[a, b, c, a, c, d]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every triangle's geometric normal agrees with its vertex normals (CCW from outside).
    fn assert_wound_outward(mesh: &Mesh) {
        for [a, b, c] in mesh.triangles() {
            let face = (b.position - a.position).cross(c.position - a.position);
            if face.length() < 1e-9 {
                continue;
            }
            for v in [a, b, c] {
                assert!(
                    face.dot(v.normal) > 0.0,
                    "triangle faces inward: {a:?} {b:?} {c:?}"
                );
            }
        }
    }

    #[test]
    fn thesis_cube_has_24_vertices_and_12_triangles() {
        let mesh = cube(1);
        assert_eq!(mesh.vertices.len(), 24);
        assert_eq!(mesh.triangle_count(), 12);
        assert_wound_outward(&mesh);
    }

    #[test]
    fn subdivided_cube_has_a_grid_per_face() {
        let mesh = cube(4);
        assert_eq!(mesh.vertices.len(), 6 * 5 * 5);
        assert_eq!(mesh.triangle_count(), 6 * 4 * 4 * 2);
        assert_wound_outward(&mesh);
        for v in &mesh.vertices {
            assert!((v.position.abs().max_element() - 0.5).abs() < 1e-6);
        }
    }

    #[test]
    fn sphere_is_round_and_smooth() {
        let mesh = uv_sphere(16, 8);
        assert_eq!(mesh.vertices.len(), 17 * 9);
        // Two caps of 16 triangles, 6 bands of 32.
        assert_eq!(mesh.triangle_count(), 16 * 2 + 6 * 32);
        assert_wound_outward(&mesh);
        for v in &mesh.vertices {
            assert!((v.position.length() - 0.5).abs() < 1e-6);
            assert!((v.normal - v.position * 2.0).length() < 1e-5);
        }
    }

    #[test]
    fn plane_faces_up() {
        let mesh = plane(2);
        assert_eq!(mesh.vertices.len(), 9);
        assert_eq!(mesh.triangle_count(), 8);
        assert_wound_outward(&mesh);
        assert!(mesh.vertices.iter().all(|v| v.normal == Vec3::Y));
    }

    #[test]
    fn out_of_range_detail_is_reported() {
        assert!(MeshKind::Cube { subdivisions: 0 }.check().is_err());
        assert!(
            MeshKind::Sphere {
                segments: 2,
                rings: 8
            }
            .check()
            .is_err()
        );
        assert!(MeshKind::Plane { subdivisions: 1 }.check().is_ok());
    }
}
