//! The scene cut into patches: each triangle of an object's mesh, or each quad of a subdivided
//! face (two triangles of a grid, coplanar), split again N×N by the object's
//! `patch_subdivision`. Everything is in world space.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};

use glam::{Mat3, Vec3};

use super::{MAX_PATCHES, RadiosityError};
use crate::scene::{Mesh, Object, Scene};

/// A triangle patch's unused fourth corner.
pub const NO_CORNER: u32 = u32::MAX;

/// One patch: a flat triangle or quad with one radiosity.
#[derive(Clone, Debug, PartialEq)]
pub struct Patch {
    /// Index of the object in `Scene::objects`.
    pub object: usize,
    pub centre: Vec3,
    /// Unit normal, on the side the mesh's normals face: the side that emits and receives.
    pub normal: Vec3,
    pub area: f32,
    /// The material's diffuse colour: the share of arriving light reflected, per channel.
    pub reflectance: Vec3,
    /// The material's emission: radiosity given off on its own.
    pub emission: Vec3,
    /// Corner indices into [`PatchMesh::vertices`], counter-clockwise seen from the normal's
    /// side; a triangle's fourth is [`NO_CORNER`].
    pub corners: [u32; 4],
}

impl Patch {
    pub fn is_quad(&self) -> bool {
        self.corners[3] != NO_CORNER
    }
}

/// The patches of a scene, with the vertices they share (within one object and one smooth
/// surface: a cube's faces keep their own vertices, so a crease stays sharp) and the
/// triangles that draw them.
#[derive(Clone, Debug, Default)]
pub struct PatchMesh {
    pub patches: Vec<Patch>,
    /// World positions.
    pub vertices: Vec<Vec3>,
    /// World unit normals (from the mesh's normals): what the views light with.
    pub normals: Vec<Vec3>,
    /// Counter-clockwise vertex triples, two per quad patch and one per triangle patch.
    pub triangles: Vec<[u32; 3]>,
    /// The patch each triangle belongs to.
    pub triangle_patch: Vec<u32>,
    /// Different for every mesh built, so the renderer knows when to rebuild its buffers.
    pub revision: u64,
}

static REVISION: AtomicU64 = AtomicU64::new(1);

/// A [`PatchMesh`] cut an object at a time, for work in slices of a frame: the mesh
/// [`PatchMesh::from_scene`] cuts, in the same order.
pub struct PatchBuild {
    meshes: Vec<Mesh>,
    out: PatchMesh,
    /// The next object to cut.
    next: usize,
}

impl PatchBuild {
    /// Generates every object's mesh and checks the scene's patch count; nothing cut yet.
    pub fn new(scene: &Scene) -> Result<Self, RadiosityError> {
        let mut meshes = Vec::with_capacity(scene.objects.len());
        let mut count = 0usize;
        for (index, object) in scene.objects.iter().enumerate() {
            let mesh = object
                .mesh
                .try_generate()
                .map_err(|e| RadiosityError::Mesh {
                    index,
                    name: object.name.clone(),
                    message: e.to_string(),
                })?;
            let n = object.patch_subdivision.max(1) as usize;
            count = count.saturating_add(faces(&mesh).len().saturating_mul(n * n));
            meshes.push(mesh);
        }
        // Counted over every object, so that the message gives the scene's whole count.
        if count > MAX_PATCHES {
            return Err(RadiosityError::TooManyPatches { count });
        }
        Ok(Self {
            meshes,
            out: PatchMesh {
                revision: REVISION.fetch_add(1, Ordering::Relaxed),
                ..PatchMesh::default()
            },
            next: 0,
        })
    }

    /// Cuts the next object of `scene` (the scene `new` was given); whether all are cut.
    pub fn advance(&mut self, scene: &Scene) -> bool {
        if let (Some(object), Some(mesh)) =
            (scene.objects.get(self.next), self.meshes.get(self.next))
        {
            self.out.add_object(self.next, object, mesh);
            self.next += 1;
        }
        self.next >= self.meshes.len()
    }

    pub fn finish(self) -> PatchMesh {
        self.out
    }
}

impl PatchMesh {
    /// Cuts every object of `scene` into patches. Refuses a scene that would have more than
    /// [`MAX_PATCHES`] (counted before anything is built), and an object whose mesh cannot be
    /// made (an OBJ file gone missing). Checking that the scene can be solved (an emitter,
    /// reflectances below 1) is [`super::Solver::new`]'s job.
    pub fn from_scene(scene: &Scene) -> Result<Self, RadiosityError> {
        let mut build = PatchBuild::new(scene)?;
        while !build.advance(scene) {}
        Ok(build.finish())
    }

    /// Per-vertex values from per-patch ones: at each vertex the area-weighted mean of the
    /// patches that have it as a corner.
    pub fn vertex_values(&self, per_patch: &[Vec3]) -> Vec<Vec3> {
        let mut sum = vec![Vec3::ZERO; self.vertices.len()];
        let mut weight = vec![0.0f32; self.vertices.len()];
        for (patch, value) in self.patches.iter().zip(per_patch) {
            for &c in patch.corners.iter().filter(|&&c| c != NO_CORNER) {
                sum[c as usize] += *value * patch.area;
                weight[c as usize] += patch.area;
            }
        }
        sum.iter()
            .zip(&weight)
            .map(|(s, &w)| if w > 0.0 { *s / w } else { Vec3::ZERO })
            .collect()
    }

    /// The world positions of triangle `t`'s corners.
    pub fn triangle(&self, t: usize) -> [Vec3; 3] {
        self.triangles[t].map(|v| self.vertices[v as usize])
    }

    fn add_object(&mut self, index: usize, object: &Object, mesh: &Mesh) {
        let model = object.transform.matrix();
        let normal_matrix: Mat3 = object.transform.normal_matrix();
        let n = object.patch_subdivision.max(1);
        let mut shared: HashMap<([i64; 3], [i64; 3]), u32> = HashMap::new();
        for face in faces(mesh) {
            let corners: Vec<(Vec3, Vec3)> = face
                .iter()
                .map(|&i| {
                    let v = mesh.vertices[i as usize];
                    (
                        model.transform_point3(v.position),
                        (normal_matrix * v.normal).normalize_or_zero(),
                    )
                })
                .collect();
            let mut vertex = |p: Vec3, normal: Vec3| -> u32 {
                let key = (quantise(p, 1e5), quantise(normal, 1e3));
                *shared.entry(key).or_insert_with(|| {
                    self.vertices.push(p);
                    self.normals.push(normal);
                    (self.vertices.len() - 1) as u32
                })
            };
            let mut cells: Vec<[u32; 4]> = Vec::new();
            if let [a, b, c, d] = corners[..] {
                // Bilinear grid over a→b (s) and a→d (t).
                let at = |s: f32, t: f32| {
                    let lerp = |p: (Vec3, Vec3), q: (Vec3, Vec3), k: f32| {
                        (p.0.lerp(q.0, k), p.1.lerp(q.1, k))
                    };
                    let (p, m) = lerp(lerp(a, b, s), lerp(d, c, s), t);
                    (p, m.normalize_or_zero())
                };
                let mut grid = Vec::with_capacity(((n + 1) * (n + 1)) as usize);
                for j in 0..=n {
                    for i in 0..=n {
                        let (p, m) = at(i as f32 / n as f32, j as f32 / n as f32);
                        grid.push(vertex(p, m));
                    }
                }
                let row = (n + 1) as usize;
                for j in 0..n as usize {
                    for i in 0..n as usize {
                        let v = j * row + i;
                        cells.push([grid[v], grid[v + 1], grid[v + row + 1], grid[v + row]]);
                    }
                }
            } else if let [a, b, c] = corners[..] {
                // Barycentric grid: (i, j) is a + (b − a)·i/n + (c − a)·j/n, i + j ≤ n.
                let mut ids = HashMap::new();
                for j in 0..=n {
                    for i in 0..=(n - j) {
                        let (s, t) = (i as f32 / n as f32, j as f32 / n as f32);
                        let p = a.0 + (b.0 - a.0) * s + (c.0 - a.0) * t;
                        let m = (a.1 * (1.0 - s - t) + b.1 * s + c.1 * t).normalize_or_zero();
                        ids.insert((i, j), vertex(p, m));
                    }
                }
                for j in 0..n {
                    for i in 0..(n - j) {
                        cells.push([ids[&(i, j)], ids[&(i + 1, j)], ids[&(i, j + 1)], NO_CORNER]);
                        if i + j + 1 < n {
                            cells.push([
                                ids[&(i + 1, j)],
                                ids[&(i + 1, j + 1)],
                                ids[&(i, j + 1)],
                                NO_CORNER,
                            ]);
                        }
                    }
                }
            }
            for corners in cells {
                self.add_patch(index, object, corners);
            }
        }
    }

    fn add_patch(&mut self, object_index: usize, object: &Object, corners: [u32; 4]) {
        let p = |i: u32| self.vertices[i as usize];
        let tris_of = |c: [u32; 4]| -> Vec<[u32; 3]> {
            if c[3] == NO_CORNER {
                vec![[c[0], c[1], c[2]]]
            } else {
                vec![[c[0], c[1], c[2]], [c[0], c[2], c[3]]]
            }
        };
        let mut area_vector = Vec3::ZERO;
        let mut centre = Vec3::ZERO;
        for t in tris_of(corners) {
            let cross = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
            area_vector += cross * 0.5;
            centre += (p(t[0]) + p(t[1]) + p(t[2])) / 3.0 * cross.length() * 0.5;
        }
        let area = area_vector.length();
        if area.is_nan() || area <= 1e-12 {
            return; // A degenerate triangle carries no light.
        }
        // Winding flips under a mirroring transform; the mesh's normals say which side faces out.
        let shading: Vec3 = corners
            .iter()
            .filter(|&&c| c != NO_CORNER)
            .map(|&c| self.normals[c as usize])
            .sum();
        let mut normal = area_vector / area;
        let mut corners = corners;
        if normal.dot(shading) < 0.0 {
            normal = -normal;
            // Reversed, so that the corners (and the triangles made from them) run
            // counter-clockwise seen from the normal's side, as documented.
            if corners[3] == NO_CORNER {
                corners.swap(1, 2);
            } else {
                corners.swap(1, 3);
            }
        }
        let tris = tris_of(corners);
        let id = self.patches.len() as u32;
        for t in tris {
            self.triangles.push(t);
            self.triangle_patch.push(id);
        }
        self.patches.push(Patch {
            object: object_index,
            centre: centre / area,
            normal,
            area,
            reflectance: object.material.diffuse,
            emission: object.material.emission,
            corners,
        });
    }
}

/// The mesh's faces as vertex-index lists: quads where two consecutive triangles are `a b c`
/// and `a c d` of one flat grid cell (as the cube and plane generators write them), triangles
/// otherwise.
fn faces(mesh: &Mesh) -> Vec<Vec<u32>> {
    let tris: Vec<&[u32]> = mesh.indices.chunks_exact(3).collect();
    let normal = |t: &[u32]| {
        let p = |i: u32| mesh.vertices[i as usize].position;
        (p(t[1]) - p(t[0]))
            .cross(p(t[2]) - p(t[0]))
            .normalize_or_zero()
    };
    let mut faces = Vec::with_capacity(tris.len());
    let mut k = 0;
    while k < tris.len() {
        let t = tris[k];
        if let Some(u) = tris.get(k + 1)
            && u[0] == t[0]
            && u[1] == t[2]
            && normal(t).dot(normal(u)) > 0.9999
        {
            faces.push(vec![t[0], t[1], t[2], u[2]]);
            k += 2;
        } else {
            faces.push(t.to_vec());
            k += 1;
        }
    }
    faces
}

fn quantise(v: Vec3, scale: f32) -> [i64; 3] {
    (v * scale).round().as_i64vec3().to_array()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{MeshKind, Transform};

    fn scene_of(objects: Vec<Object>) -> Scene {
        Scene {
            objects,
            ..Scene::default()
        }
    }

    #[test]
    fn a_cube_face_is_one_quad_patch_split_n_by_n() {
        let scene = scene_of(vec![Object {
            mesh: MeshKind::Cube { subdivisions: 1 },
            patch_subdivision: 3,
            transform: Transform {
                scale: Vec3::splat(2.0),
                ..Transform::default()
            },
            ..Object::default()
        }]);
        let mesh = PatchMesh::from_scene(&scene).expect("patches");
        assert_eq!(mesh.patches.len(), 6 * 9);
        assert!(mesh.patches.iter().all(Patch::is_quad));
        let total: f32 = mesh.patches.iter().map(|p| p.area).sum();
        assert!(
            (total - 24.0).abs() < 1e-4,
            "a 2-unit cube's area is 24, got {total}"
        );
        for p in &mesh.patches {
            // Outward: the normal points away from the cube's centre.
            assert!(p.normal.dot(p.centre) > 0.0, "{p:?}");
            assert!((p.area - 4.0 / 9.0).abs() < 1e-5);
        }
        // 6 faces of 4×4 vertices, not shared across the creases.
        assert_eq!(mesh.vertices.len(), 6 * 16);
        assert_eq!(mesh.triangles.len(), 2 * mesh.patches.len());
    }

    /// A mirroring transform reverses the triangles' winding; the patches still face the way the
    /// mesh's normals do (outwards), and their triangles are wound to match.
    #[test]
    fn a_mirrored_cube_still_faces_outwards() {
        let scene = scene_of(vec![Object {
            transform: Transform {
                scale: Vec3::new(-1.0, 1.0, 1.0),
                ..Transform::default()
            },
            ..Object::default()
        }]);
        let mesh = PatchMesh::from_scene(&scene).expect("patches");
        for p in &mesh.patches {
            assert!(p.normal.dot(p.centre) > 0.0, "{p:?}");
        }
        for (t, &patch) in mesh.triangles.iter().zip(&mesh.triangle_patch) {
            let [a, b, c] = t.map(|v| mesh.vertices[v as usize]);
            let n = (b - a).cross(c - a);
            assert!(n.dot(mesh.patches[patch as usize].normal) > 0.0);
        }
        // The corners too run counter-clockwise seen from the normal's side.
        for p in &mesh.patches {
            let [a, b, c, d] = p.corners.map(|v| mesh.vertices[v as usize]);
            assert!((b - a).cross(c - a).dot(p.normal) > 0.0, "{p:?}");
            assert!((c - a).cross(d - a).dot(p.normal) > 0.0, "{p:?}");
        }
    }

    #[test]
    fn triangles_split_into_n_squared_and_smooth_surfaces_share_vertices() {
        let scene = scene_of(vec![Object {
            mesh: MeshKind::Icosphere { detail: 0 },
            patch_subdivision: 2,
            ..Object::default()
        }]);
        let mesh = PatchMesh::from_scene(&scene).expect("patches");
        assert_eq!(mesh.patches.len(), 20 * 4);
        assert!(mesh.patches.iter().all(|p| !p.is_quad()));
        // 12 corners + 30 edge midpoints, each shared by the faces around it.
        assert_eq!(mesh.vertices.len(), 42);
    }

    #[test]
    fn vertex_values_are_area_weighted_means() {
        let scene = scene_of(vec![Object {
            mesh: MeshKind::Plane { subdivisions: 1 },
            patch_subdivision: 2,
            ..Object::default()
        }]);
        let mesh = PatchMesh::from_scene(&scene).expect("patches");
        assert_eq!(mesh.patches.len(), 4);
        let values: Vec<Vec3> = (0..4).map(|i| Vec3::splat(i as f32)).collect();
        let at = mesh.vertex_values(&values);
        let centre = mesh
            .vertices
            .iter()
            .position(|v| v.length() < 1e-6)
            .expect("the plane's centre is a vertex");
        assert!(
            (at[centre].x - 1.5).abs() < 1e-6,
            "mean of 0..4 at the centre"
        );
    }

    #[test]
    fn too_many_patches_are_refused_before_they_are_built() {
        let scene = scene_of(vec![Object {
            mesh: MeshKind::Cube { subdivisions: 64 },
            patch_subdivision: 8,
            ..Object::default()
        }]);
        assert!(matches!(
            PatchMesh::from_scene(&scene),
            Err(RadiosityError::TooManyPatches { count }) if count == 6 * 64 * 64 * 64
        ));
    }
}
