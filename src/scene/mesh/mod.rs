//! Meshes generated in code or loaded from OBJ files. Each generator returns triangles wound
//! counter-clockwise seen from outside, with unit normals, centred at the origin at about unit
//! size.

mod cube;
mod cylinder;
mod error;
mod icosphere;
mod obj;
mod plane;
mod size;
mod sphere;
mod teapot;
mod teapot_data;
mod torus;

use std::path::{Path, PathBuf};

use glam::Vec3;
use serde::{Deserialize, Serialize};

pub use cube::cube;
pub use cylinder::cylinder;
pub use error::MeshError;
pub use icosphere::icosphere;
pub use obj::{ObjLimits, check_obj_file, load_obj, load_obj_limited};
pub use plane::plane;
pub use size::MeshSize;
pub use sphere::uv_sphere;
pub use teapot::teapot;
pub use torus::{TORUS_MAJOR_RADIUS, TORUS_MINOR_RADIUS, torus};

/// Limits that keep generated meshes within what a GPU buffer holds comfortably.
pub const MAX_SUBDIVISIONS: u32 = 256;
/// Segments and rings of spheres, cylinders and tori.
pub const MIN_SPHERE_SEGMENTS: u32 = 3;
pub const MAX_SPHERE_SEGMENTS: u32 = 2048;
/// Icosphere detail: 20·4^8 ≈ 1.3 million triangles at most.
pub const MAX_ICOSPHERE_DETAIL: u32 = 8;
/// Teapot level: 32 patches of 128×128 quads ≈ 1 million triangles at most.
pub const MAX_TEAPOT_LEVEL: u32 = 128;

/// Which mesh an object uses, with its detail parameters. Not `Copy` (an OBJ path is owned);
/// every parameter is an integer, a flag or a path so that kinds can be compared and hashed
/// (the renderer caches GPU meshes by kind).
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum MeshKind {
    /// Unit cube centred at the origin; each face an N×N grid with that face's normal.
    /// `subdivisions: 1` is the thesis's cube (24 vertices).
    Cube { subdivisions: u32 },
    /// UV sphere of radius 0.5 with smooth normals.
    Sphere { segments: u32, rings: u32 },
    /// 2×2 square in the XZ plane facing +Y, as an N×N grid.
    Plane { subdivisions: u32 },
    /// Sphere of radius 0.5 from an icosahedron split `detail` times: 20·4^detail triangles of
    /// nearly equal size, smooth normals. `icosphere(detail: 3)`.
    Icosphere { detail: u32 },
    /// Capped cylinder of radius 0.5 and height 1 along Y: smooth side, flat caps.
    /// `cylinder(segments: 32)`.
    Cylinder { segments: u32 },
    /// Torus around Y, major radius 0.35, tube radius 0.15, smooth normals: `segments` around
    /// Y, `rings` around the tube. `torus(segments: 48, rings: 24)`.
    Torus { segments: u32, rings: u32 },
    /// The Utah teapot, Newell's 32 Bézier patches each as a `level`×`level` grid, spout along
    /// +X, longest side 1. `teapot(level: 8)`.
    Teapot { level: u32 },
    /// A Wavefront OBJ file, centred with its longest side 1. In a scene file a relative path is
    /// relative to the file's folder (made whole when the file is read). `smooth` (default true): the file's normals, or averaged ones where it
    /// has none; `false`: flat, one normal per triangle. `obj(path: "bunny.obj", smooth: true)`.
    Obj {
        path: PathBuf,
        #[serde(default = "yes")]
        smooth: bool,
    },
}

fn yes() -> bool {
    true
}

impl MeshKind {
    /// The mesh, with out-of-range detail clamped into range. An OBJ file that cannot be loaded
    /// gives an empty mesh (and a logged warning): callers that need to know why use
    /// [`MeshKind::try_generate`].
    pub fn generate(&self) -> Mesh {
        self.try_generate().unwrap_or_else(|error| {
            log::warn!("{error}");
            Mesh::default()
        })
    }

    /// The mesh, or why it cannot be made. Only [`MeshKind::Obj`] fails: a missing file, a file
    /// over [`ObjLimits::DEFAULT`] (checked before reading), one that is not an OBJ file, or one
    /// that does not parse.
    pub fn try_generate(&self) -> Result<Mesh, MeshError> {
        let segments = |n: u32| n.clamp(MIN_SPHERE_SEGMENTS, MAX_SPHERE_SEGMENTS);
        Ok(match self {
            MeshKind::Cube { subdivisions } => cube((*subdivisions).clamp(1, MAX_SUBDIVISIONS)),
            MeshKind::Sphere { segments: s, rings } => {
                uv_sphere(segments(*s), (*rings).clamp(2, MAX_SPHERE_SEGMENTS))
            }
            MeshKind::Plane { subdivisions } => plane((*subdivisions).clamp(1, MAX_SUBDIVISIONS)),
            MeshKind::Icosphere { detail } => icosphere((*detail).min(MAX_ICOSPHERE_DETAIL)),
            MeshKind::Cylinder { segments: s } => cylinder(segments(*s)),
            MeshKind::Torus { segments: s, rings } => torus(segments(*s), segments(*rings)),
            MeshKind::Teapot { level } => teapot((*level).clamp(1, MAX_TEAPOT_LEVEL)),
            MeshKind::Obj { path, smooth } => load_obj(path, *smooth)?,
        })
    }

    /// Why these parameters are out of range, if they are. For an OBJ file: that it exists and
    /// is within the size limit (its contents are only checked by [`MeshKind::try_generate`]).
    pub fn check(&self) -> Result<(), String> {
        let within = |name: &str, v: u32, lo: u32, hi: u32| {
            if (lo..=hi).contains(&v) {
                Ok(())
            } else {
                Err(format!("{name} is {v}, expected {lo}..={hi}"))
            }
        };
        let segments =
            |name: &str, v: u32| within(name, v, MIN_SPHERE_SEGMENTS, MAX_SPHERE_SEGMENTS);
        match self {
            MeshKind::Cube { subdivisions } | MeshKind::Plane { subdivisions } => {
                within("subdivisions", *subdivisions, 1, MAX_SUBDIVISIONS)
            }
            MeshKind::Sphere { segments: s, rings } => {
                segments("segments", *s)?;
                within("rings", *rings, 2, MAX_SPHERE_SEGMENTS)
            }
            MeshKind::Icosphere { detail } => within("detail", *detail, 0, MAX_ICOSPHERE_DETAIL),
            MeshKind::Cylinder { segments: s } => segments("segments", *s),
            MeshKind::Torus { segments: s, rings } => {
                segments("segments", *s)?;
                segments("rings", *rings)
            }
            MeshKind::Teapot { level } => within("level", *level, 1, MAX_TEAPOT_LEVEL),
            MeshKind::Obj { path, .. } => check_obj_file(path, &ObjLimits::DEFAULT)
                .map(|_| ())
                .map_err(|e| format!("path {e}")),
        }
    }

    /// What kind of mesh it is, without its parameters: "cube", "sphere", …, "OBJ file".
    pub fn family(&self) -> &'static str {
        match self {
            MeshKind::Cube { .. } => "cube",
            MeshKind::Sphere { .. } => "sphere",
            MeshKind::Plane { .. } => "plane",
            MeshKind::Icosphere { .. } => "icosphere",
            MeshKind::Cylinder { .. } => "cylinder",
            MeshKind::Torus { .. } => "torus",
            MeshKind::Teapot { .. } => "teapot",
            MeshKind::Obj { .. } => "OBJ file",
        }
    }

    /// Short human description, e.g. "cube 4×4".
    pub fn describe(&self) -> String {
        match self {
            MeshKind::Cube { subdivisions } => format!("cube {subdivisions}×{subdivisions}"),
            MeshKind::Sphere { segments, rings } => format!("sphere {segments}×{rings}"),
            MeshKind::Plane { subdivisions } => format!("plane {subdivisions}×{subdivisions}"),
            MeshKind::Icosphere { detail } => format!("icosphere detail {detail}"),
            MeshKind::Cylinder { segments } => format!("cylinder {segments}"),
            MeshKind::Torus { segments, rings } => format!("torus {segments}×{rings}"),
            MeshKind::Teapot { level } => format!("teapot {level}×{level}"),
            MeshKind::Obj { path, smooth } => format!(
                "{} ({})",
                file_name(path),
                if *smooth { "smooth" } else { "flat" }
            ),
        }
    }
}

/// The last component of `path`, or all of it.
fn file_name(path: &Path) -> String {
    path.file_name()
        .unwrap_or(path.as_os_str())
        .to_string_lossy()
        .into_owned()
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
