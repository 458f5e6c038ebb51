//! How large a generated mesh will be, from its parameters alone: the scene's memory budget is
//! checked with these counts before any mesh is built.

use super::{
    MAX_ICOSPHERE_DETAIL, MAX_SPHERE_SEGMENTS, MAX_SUBDIVISIONS, MAX_TEAPOT_LEVEL,
    MIN_SPHERE_SEGMENTS, MeshKind,
};

/// Vertices and triangles of one mesh.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MeshSize {
    pub vertices: u64,
    pub triangles: u64,
}

impl std::ops::Add for MeshSize {
    type Output = MeshSize;

    fn add(self, other: MeshSize) -> MeshSize {
        MeshSize {
            vertices: self.vertices.saturating_add(other.vertices),
            triangles: self.triangles.saturating_add(other.triangles),
        }
    }
}

impl MeshKind {
    /// The size [`MeshKind::try_generate`] would make, with the same clamping, computed from the
    /// parameters (a teapot's count is an upper bound: the triangles that collapse at its poles
    /// are left out). `None` for an OBJ file, whose size is only known once it is read.
    pub fn estimated_size(&self) -> Option<MeshSize> {
        let segments = |n: u32| u64::from(n.clamp(MIN_SPHERE_SEGMENTS, MAX_SPHERE_SEGMENTS));
        let size = |vertices: u64, triangles: u64| {
            Some(MeshSize {
                vertices,
                triangles,
            })
        };
        match self {
            MeshKind::Cube { subdivisions } => {
                let n = u64::from((*subdivisions).clamp(1, MAX_SUBDIVISIONS));
                size(6 * (n + 1) * (n + 1), 12 * n * n)
            }
            MeshKind::Plane { subdivisions } => {
                let n = u64::from((*subdivisions).clamp(1, MAX_SUBDIVISIONS));
                size((n + 1) * (n + 1), 2 * n * n)
            }
            MeshKind::Sphere { segments: s, rings } => {
                let (s, r) = (
                    segments(*s),
                    u64::from((*rings).clamp(2, MAX_SPHERE_SEGMENTS)),
                );
                // The poles' degenerate triangles are left out: 2·s per band but the two caps.
                size((s + 1) * (r + 1), 2 * s * (r - 1))
            }
            MeshKind::Icosphere { detail } => {
                let faces = 20 * 4u64.pow((*detail).min(MAX_ICOSPHERE_DETAIL));
                // Euler: V − E + F = 2 with E = 3F/2.
                size(faces / 2 + 2, faces)
            }
            MeshKind::Cylinder { segments: s } => {
                let s = segments(*s);
                size(4 * s + 4, 4 * s)
            }
            MeshKind::Torus { segments: s, rings } => {
                let (s, r) = (segments(*s), segments(*rings));
                size((s + 1) * (r + 1), 2 * s * r)
            }
            MeshKind::Teapot { level } => {
                let n = u64::from((*level).clamp(1, MAX_TEAPOT_LEVEL));
                size(32 * (n + 1) * (n + 1), 64 * n * n)
            }
            MeshKind::Obj { .. } => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The estimate against the mesh itself, over small and middling parameters of every kind.
    #[test]
    fn estimates_match_the_generated_meshes() {
        let mut kinds = Vec::new();
        for n in [1, 2, 3, 7, 16] {
            kinds.push(MeshKind::Cube { subdivisions: n });
            kinds.push(MeshKind::Plane { subdivisions: n });
            kinds.push(MeshKind::Teapot { level: n });
        }
        for (s, r) in [(3, 2), (4, 3), (16, 8), (33, 17)] {
            kinds.push(MeshKind::Sphere {
                segments: s,
                rings: r,
            });
            kinds.push(MeshKind::Torus {
                segments: s,
                rings: r.max(3),
            });
            kinds.push(MeshKind::Cylinder { segments: s });
        }
        for detail in 0..=4 {
            kinds.push(MeshKind::Icosphere { detail });
        }
        for kind in kinds {
            let mesh = kind.generate();
            let estimate = kind.estimated_size().expect("a generated kind");
            assert_eq!(estimate.vertices, mesh.vertices.len() as u64, "{kind:?}");
            if let MeshKind::Teapot { level } = kind {
                let actual = mesh.triangle_count() as u64;
                // An upper bound, within a row of n per collapsed edge (at most two a patch).
                assert!(estimate.triangles >= actual, "{kind:?}");
                assert!(
                    estimate.triangles - actual <= 64 * u64::from(level),
                    "{kind:?}"
                );
            } else {
                assert_eq!(estimate.triangles, mesh.triangle_count() as u64, "{kind:?}");
            }
        }
    }

    #[test]
    fn out_of_range_parameters_are_estimated_as_clamped() {
        let huge = MeshKind::Sphere {
            segments: u32::MAX,
            rings: u32::MAX,
        };
        let largest = MeshKind::Sphere {
            segments: MAX_SPHERE_SEGMENTS,
            rings: MAX_SPHERE_SEGMENTS,
        };
        assert_eq!(huge.estimated_size(), largest.estimated_size());
        assert_eq!(
            largest.estimated_size().map(|s| s.vertices),
            Some(2049 * 2049)
        );
    }
}
