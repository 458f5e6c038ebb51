//! The scene's CPU memory budget: the vertices and triangles of all its meshes together, counted
//! from the mesh parameters before anything is built. Each mesh is capped on its own (segments,
//! levels, OBJ limits); this caps their sum, since 256 objects of legal meshes can ask for tens
//! of GB.

use super::Scene;
use super::mesh::MeshSize;

/// The most vertices a scene's meshes may have together: one sphere of the largest size
/// (2049² ≈ 4.2 M) and more besides, or a flat-shaded OBJ at its 2 M-triangle cap (6 M).
pub const MAX_SCENE_VERTICES: u64 = 6_000_000;
/// The most triangles a scene's meshes may have together.
pub const MAX_SCENE_TRIANGLES: u64 = 12_000_000;
/// What a vertex costs while the scene is drawn (the meshes, their GPU buffers — host memory on
/// a software adapter — and the upload's copies), measured in docs/performance.md: for the
/// estimate in the budget's message only.
pub const BYTES_PER_VERTEX: u64 = 600;

impl Scene {
    /// The meshes' total against the budget, from their parameters (an OBJ file counts when a
    /// scene file is loaded, not here): for an edit in the window, which must not take the
    /// scene over what a file could hold.
    pub fn check_mesh_budget(&self) -> Result<(), String> {
        check(self, &[]).map_err(|(field, why)| format!("{field}: {why}"))
    }
}

/// The objects of one mesh kind (all spheres, all teapots, …) and what they need together.
struct Contributor {
    kind: &'static str,
    count: usize,
    largest: Option<(MeshSize, String)>,
    size: MeshSize,
}

/// Checks the meshes' total against the budget, as (field, why). `obj_sizes` are the sizes of
/// the OBJ files read so far, by object index; objects of other OBJ files count nothing yet.
pub(super) fn check(
    scene: &Scene,
    obj_sizes: &[(usize, MeshSize)],
) -> Result<(), (String, String)> {
    let mut contributors: Vec<Contributor> = Vec::new();
    let mut total = MeshSize::default();
    for (index, object) in scene.objects.iter().enumerate() {
        let size = match object.mesh.estimated_size() {
            Some(size) => size,
            None => match obj_sizes.iter().find(|(i, _)| *i == index) {
                Some((_, size)) => *size,
                None => continue,
            },
        };
        total = total + size;
        let kind = object.mesh.family();
        let at = match contributors.iter().position(|c| c.kind == kind) {
            Some(at) => at,
            None => {
                contributors.push(Contributor {
                    kind,
                    count: 0,
                    largest: None,
                    size: MeshSize::default(),
                });
                contributors.len() - 1
            }
        };
        let c = &mut contributors[at];
        c.count += 1;
        c.size = c.size + size;
        if c.largest
            .as_ref()
            .is_none_or(|(l, _)| size.vertices > l.vertices)
        {
            c.largest = Some((size, object.mesh.describe()));
        }
    }
    let over_vertices = total.vertices > MAX_SCENE_VERTICES;
    if !over_vertices && total.triangles <= MAX_SCENE_TRIANGLES {
        return Ok(());
    }
    let measure = |s: MeshSize| {
        if over_vertices {
            s.vertices
        } else {
            s.triangles
        }
    };
    let Some(biggest) = contributors.iter().max_by_key(|c| measure(c.size)) else {
        return Ok(());
    };
    let (what, budget) = if over_vertices {
        ("vertices", MAX_SCENE_VERTICES)
    } else {
        ("triangles", MAX_SCENE_TRIANGLES)
    };
    let objects = if biggest.count == 1 {
        format!("1 {}", biggest.kind)
    } else {
        format!("{} {}s", biggest.count, biggest.kind)
    };
    let largest = match &biggest.largest {
        Some((_, describe)) if biggest.count > 1 => format!(" (the largest {describe})"),
        Some((_, describe)) => format!(" ({describe})"),
        None => String::new(),
    };
    let share = if measure(biggest.size) == measure(total) {
        String::new()
    } else {
        format!(" of the scene's {}", millions(measure(total)))
    };
    Err((
        "objects".into(),
        format!(
            "{objects}{largest} {} {} {what}{share} (≈ {:.1} GiB to draw); the scene budget \
             is {} {what}; {}",
            if biggest.count == 1 { "needs" } else { "need" },
            millions(measure(biggest.size)),
            gib(biggest.size.vertices),
            millions(budget),
            advice(biggest.kind),
        ),
    ))
}

fn millions(n: u64) -> String {
    format!("{:.1} M", n as f64 / 1e6)
}

fn gib(vertices: u64) -> f64 {
    (vertices.saturating_mul(BYTES_PER_VERTEX)) as f64 / (1u64 << 30) as f64
}

fn advice(kind: &str) -> &'static str {
    match kind {
        "cube" | "plane" => "lower their subdivisions",
        "sphere" | "torus" => "lower segments/rings",
        "icosphere" => "lower their detail",
        "cylinder" => "lower their segments",
        "teapot" => "lower their level",
        _ => "use smaller OBJ files or fewer of them",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{MeshKind, Object};

    fn scene_of(meshes: impl IntoIterator<Item = MeshKind>) -> Scene {
        Scene {
            objects: meshes
                .into_iter()
                .map(|mesh| Object {
                    mesh,
                    ..Object::default()
                })
                .collect(),
            ..Scene::default()
        }
    }

    #[test]
    fn the_issues_spheres_are_refused_naming_them() {
        let scene = scene_of((0..4).map(|i| MeshKind::Sphere {
            segments: 2048,
            rings: 2048 - i,
        }));
        let (field, message) = check(&scene, &[]).expect_err("over the budget");
        assert_eq!(field, "objects");
        // 2049 × (2049 + 2048 + 2047 + 2046) vertices.
        assert!(
            message.starts_with("4 spheres (the largest sphere 2048×2048) need 16.8 M vertices"),
            "{message}"
        );
        assert!(
            message.contains("the scene budget is 6.0 M vertices; lower segments/rings"),
            "{message}"
        );
    }

    #[test]
    fn sixteen_large_teapots_are_refused() {
        let scene = scene_of((113..=128).map(|level| MeshKind::Teapot { level }));
        let (_, message) = check(&scene, &[]).expect_err("over the budget");
        assert!(
            message.starts_with("16 teapots (the largest teapot 128×128) need"),
            "{message}"
        );
        assert!(message.ends_with("lower their level"), "{message}");
    }

    #[test]
    fn one_mesh_of_each_largest_kind_fits() {
        let largest = [
            MeshKind::Sphere {
                segments: 2048,
                rings: 2048,
            },
            MeshKind::Teapot { level: 128 },
            MeshKind::Cube { subdivisions: 256 },
            MeshKind::Icosphere { detail: 8 },
        ];
        for kind in largest {
            assert_eq!(check(&scene_of([kind.clone()]), &[]), Ok(()), "{kind:?}");
        }
    }

    #[test]
    fn obj_sizes_count_once_read() {
        let scene = scene_of([MeshKind::Obj {
            path: "big.obj".into(),
            smooth: false,
        }]);
        assert_eq!(check(&scene, &[]), Ok(()));
        let huge = MeshSize {
            vertices: 3,
            triangles: MAX_SCENE_TRIANGLES + 1,
        };
        let (_, message) = check(&scene, &[(0, huge)]).expect_err("over");
        assert!(
            message.starts_with("1 OBJ file (big.obj (flat)) needs 12.0 M triangles"),
            "{message}"
        );
    }
}
