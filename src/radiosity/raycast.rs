//! Form factors by ray casting: the CPU reference (after Wallace, Elmquist & Haines 1989).
//!
//! A shot from patch i needs F(i → j) for every j. It is found the way round that a ray caster
//! does well, F(j → i), from points on j to area i, and turned round by reciprocity:
//! F(i → j) = F(j → i) · A_j / A_i.
//!
//! - **From a point p to patch i**: shadow rays from p to `k × k` stratified points q on i
//!   (the centres of a k×k grid of cells, k² ≈ `samples`). Each ray is weighted by its
//!   cell's point-to-disc form factor `cosθ_p cosθ_q ΔA / (π r² + ΔA)` (Wallace et al.), so
//!   the weighted share of clear rays is the share of the view of i that is not blocked. That
//!   share times the exact unoccluded point-to-polygon factor (Lambert's contour integral,
//!   i clipped to p's hemisphere) is F(p → i). The exact factor, not the sum of the discs:
//!   the discs overestimate cells as close as they are wide (a wall–floor corner) by several
//!   percent, which a closed box's rows, summing to 1, show at once.
//! - **Over the receiving patch j**, F(j → i) is the area mean of F(p → i). First p is j's
//!   centre, and four more rays, from near j's corners to i's centre, say whether j sees all,
//!   none or part of i:
//!   - all of it: the mean of the exact unoccluded factor at k_j × k_j Gauss–Legendre points
//!     of j (no more rays), k_j ≈ [`RECEIVER_DENSITY`] · radius_j / distance, 1 to
//!     [`MAX_RECEIVER_GRID`]: F(p → i) varies fastest across j where j is near i, and one
//!     point there leaves rows' sums and reciprocity several percent out;
//!   - part of it (a shadow's edge crosses the pair): the mean over the even k×k cells of j,
//!     each traced as above. The same cells as j has as a shooter, so that a shadow's edge is
//!     resolved alike whichever way round the pair is computed;
//!   - none: 0.
//!
//! Only front sides exchange light: cosines ≤ 0 give nothing. Rays start and end moved off
//! the surfaces along their normals so that they do not hit the patches they join.

use std::sync::Arc;

use glam::{DVec3, Vec3};

use super::{FormFactors, NO_CORNER, Patch, PatchMesh, RadiosityError, RowPart};
use crate::platform::runner::Budget;
use crate::scene::FormFactorMethod;
use crate::shading::trace::{Bvh, BvhBuild, BvhTriangle, Occluders};

/// Gauss points per side on a receiver that sees all of the shooter: about this × its radius
/// over the distance between the centres. 12 keeps a closed box's row sums within 0.1%.
pub const RECEIVER_DENSITY: f32 = 12.0;
/// At most this many Gauss points per side (the rules tabulated here go to 6).
pub const MAX_RECEIVER_GRID: u32 = 6;

/// The CPU ray-cast [`FormFactors`] for one [`PatchMesh`]: a BVH of its triangles, built once.
pub struct RaycastFormFactors {
    mesh: Arc<PatchMesh>,
    /// Points per side of the grid on the shooter (k, with k² ≈ the samples asked for).
    grid: u32,
    bvh: Bvh,
    /// The BVH while it is built in parts ([`RaycastFormFactors::deferred`]); `bvh` is empty
    /// until it is done.
    build: Option<BvhBuild>,
    /// Each patch's radius: the farthest corner from its centre.
    radii: Vec<f32>,
    /// How far rays start off a surface.
    offset: f32,
    threads: usize,
    /// A row done in parts: its shooter and the next receiver.
    partial: Option<(usize, usize)>,
}

/// A point standing for a cell of a patch, with the cell's area.
#[derive(Clone, Copy, Debug)]
struct Sample {
    point: Vec3,
    area: f32,
}

impl RaycastFormFactors {
    /// `samples` (1..=256) is rounded to the nearest square k², at least 1: a k×k grid.
    pub fn new(mesh: Arc<PatchMesh>, samples: u32) -> Self {
        let mut source = Self::deferred(mesh, samples);
        source.finish_build();
        source
    }

    /// [`RaycastFormFactors::new`] with the BVH left to build: the first [`FormFactors::row`]
    /// builds it at once, [`FormFactors::row_part`] in parts (a page's frames). The same
    /// tree either way.
    pub fn deferred(mesh: Arc<PatchMesh>, samples: u32) -> Self {
        let triangles = (0..mesh.triangles.len())
            .map(|t| {
                let patch = mesh.triangle_patch[t];
                BvhTriangle {
                    corners: mesh.triangle(t),
                    object: mesh.patches[patch as usize].object as u32,
                    index: patch,
                    casts_shadows: true,
                }
            })
            .collect();
        let build = BvhBuild::new(triangles);
        // As the tracer's shadow rays: 1e-4 of the scene's size, far above f32 rounding at its
        // coordinates and far below any patch.
        let offset = build
            .bounds()
            .map_or(1e-4, |(min, max)| 1e-4 * (max - min).length())
            .max(1e-6);
        let radii = mesh
            .patches
            .iter()
            .map(|p| {
                corners(p, &mesh.vertices)
                    .iter()
                    .map(|c| c.distance(p.centre))
                    .fold(0.0, f32::max)
            })
            .collect();
        let threads = crate::platform::tasks::worker_threads();
        Self {
            grid: ((samples.max(1) as f32).sqrt().round() as u32).max(1),
            mesh,
            bvh: Bvh::default(),
            build: Some(build),
            radii,
            offset,
            threads,
            partial: None,
        }
    }

    /// The rays per receiving point actually cast: k².
    pub fn samples(&self) -> u32 {
        self.grid * self.grid
    }

    /// F(j → i) for receiver j: the area mean over j of F(p → i).
    fn receiver_to_shooter(&self, shot: &Shooter, j: usize, cells: &mut Vec<Sample>) -> f32 {
        let patches = &self.mesh.patches;
        let (pi, pj) = (&patches[shot.index], &patches[j]);
        // Wholly behind either plane: nothing is exchanged.
        let corners_j = corners(pj, &self.mesh.vertices);
        if corners_j
            .iter()
            .all(|c| pi.normal.dot(*c - pi.centre) <= 0.0)
            || shot
                .polygon
                .iter()
                .all(|c| pj.normal.dot(*c - pj.centre) <= 0.0)
        {
            return 0.0;
        }
        let (at_centre, mut seen) = self.point_to_shooter(shot, pj.centre, pj.normal);
        for c in &corners_j {
            let origin = c.lerp(pj.centre, 0.1) + pj.normal * self.offset;
            let to = pi.centre + pi.normal * self.offset - origin;
            let r = to.length();
            if r > 0.0 && pj.normal.dot(to) > 0.0 && pi.normal.dot(to) < 0.0 {
                if self.bvh.occluded(origin, to / r, r, Occluders::All) {
                    seen.blocked = true;
                } else {
                    seen.clear = true;
                }
            }
        }
        cells.clear();
        match (seen.clear, seen.blocked) {
            (false, _) => 0.0,
            (true, true) => {
                cells_of(pj, &self.mesh.vertices, self.grid, cells);
                let total: f32 = cells.iter().map(|c| c.area).sum();
                let sum: f32 = cells
                    .iter()
                    .map(|c| c.area * self.point_to_shooter(shot, c.point, pj.normal).0)
                    .sum();
                sum / total
            }
            (true, false) => {
                let distance = pi.centre.distance(pj.centre).max(1e-12);
                let k = ((RECEIVER_DENSITY * self.radii[j] / distance).ceil() as u32)
                    .clamp(1, MAX_RECEIVER_GRID);
                if k == 1 {
                    return at_centre;
                }
                gauss_points(pj, &self.mesh.vertices, k, cells);
                let total: f32 = cells.iter().map(|c| c.area).sum();
                let sum: f32 = cells
                    .iter()
                    .filter(|c| pi.normal.dot(c.point - pi.centre) > 0.0)
                    .map(|c| c.area * polygon_factor(c.point, pj.normal, &shot.polygon))
                    .sum();
                sum / total
            }
        }
    }

    /// F(dA at `p`, facing `normal` → the shooter), with visibility, and whether any of its
    /// rays were clear and any blocked.
    fn point_to_shooter(&self, shot: &Shooter, p: Vec3, normal: Vec3) -> (f32, Seen) {
        let pi = &self.mesh.patches[shot.index];
        let mut seen = Seen::default();
        if pi.normal.dot(p - pi.centre) <= 0.0 {
            return (0.0, seen);
        }
        let origin = p + normal * self.offset;
        let (mut weighted, mut clear) = (0.0f32, 0.0f32);
        for q in &shot.samples {
            let to = q.point + pi.normal * self.offset - origin;
            let r2 = to.length_squared();
            if r2.is_nan() || r2 <= 0.0 {
                continue;
            }
            let r = r2.sqrt();
            let d = to / r;
            let (cos_p, cos_q) = (normal.dot(d), -pi.normal.dot(d));
            if cos_p <= 0.0 || cos_q <= 0.0 {
                continue;
            }
            let w = cos_p * cos_q * q.area / (std::f32::consts::PI * r2 + q.area);
            weighted += w;
            if self.bvh.occluded(origin, d, r, Occluders::All) {
                seen.blocked = true;
            } else {
                seen.clear = true;
                clear += w;
            }
        }
        let f = if weighted > 0.0 && clear > 0.0 {
            polygon_factor(p, normal, &shot.polygon) * (clear / weighted)
        } else {
            0.0
        };
        (f, seen)
    }
}

/// Whether any of a point's rays to the shooter were clear, and any blocked.
#[derive(Clone, Copy, Debug, Default)]
struct Seen {
    clear: bool,
    blocked: bool,
}

/// What a shot needs of its shooter, made once per shot.
struct Shooter {
    index: usize,
    polygon: Vec<Vec3>,
    samples: Vec<Sample>,
}

impl FormFactors for RaycastFormFactors {
    fn row(&mut self, shooter: usize, out: &mut [f32]) -> Result<(), RadiosityError> {
        let n = self.check(shooter, out)?;
        self.finish_build();
        let shot = self.shooter(shooter);
        let area_i = self.mesh.patches[shooter].area;
        // Contiguous chunks, a few per thread, so that pairs in partial shadow (traced
        // cell by cell) spread over the threads.
        let chunk = n.div_ceil(self.threads.max(1) * 4).max(64);
        let this = &*self;
        let shot = &shot;
        let work = |start: usize, slice: &mut [f32]| {
            let mut cells = Vec::new();
            for (offset, value) in slice.iter_mut().enumerate() {
                let j = start + offset;
                if j != shooter {
                    let f_ji = this.receiver_to_shooter(shot, j, &mut cells);
                    *value = f_ji * this.mesh.patches[j].area / area_i;
                }
            }
        };
        if self.threads <= 1 || n <= chunk {
            work(0, out);
            return Ok(());
        }
        let chunks: Vec<(usize, &mut [f32])> = out
            .chunks_mut(chunk)
            .enumerate()
            .map(|(c, s)| (c * chunk, s))
            .collect();
        let chunks = std::sync::Mutex::new(chunks);
        std::thread::scope(|scope| {
            for _ in 0..self.threads {
                scope.spawn(|| {
                    loop {
                        let taken = chunks.lock().map(|mut c| c.pop()).unwrap_or(None);
                        let Some((start, slice)) = taken else { break };
                        work(start, slice);
                    }
                });
            }
        });
        Ok(())
    }

    /// The BVH's build first, then one unit per receiving patch, in order; the same values as [`FormFactors::row`] (each
    /// receiver's factor is computed alone, whichever thread or slice computes it).
    fn row_part(
        &mut self,
        shooter: usize,
        out: &mut [f32],
        budget: &mut Budget,
    ) -> Result<RowPart, RadiosityError> {
        let n = self.check(shooter, out)?;
        if let Some(build) = &mut self.build {
            if !build.advance(budget) {
                return Ok(RowPart::Partial);
            }
            self.finish_build();
        }
        let mut j = match self.partial {
            Some((s, next)) if s == shooter => next,
            _ => 0,
        };
        let shot = self.shooter(shooter);
        let area_i = self.mesh.patches[shooter].area;
        let mut cells = Vec::new();
        while j < n {
            if !budget.left() {
                self.partial = Some((shooter, j));
                return Ok(RowPart::Partial);
            }
            if j != shooter {
                let f_ji = self.receiver_to_shooter(&shot, j, &mut cells);
                out[j] = f_ji * self.mesh.patches[j].area / area_i;
            }
            budget.spend(1);
            j += 1;
        }
        self.partial = None;
        Ok(RowPart::Complete)
    }

    fn method(&self) -> FormFactorMethod {
        FormFactorMethod::Raycast
    }
}

impl RaycastFormFactors {
    fn finish_build(&mut self) {
        if let Some(build) = self.build.take() {
            self.bvh = build.finish();
        }
    }

    /// The patch count, or why `shooter` and `out` do not fit the mesh.
    fn check(&self, shooter: usize, out: &[f32]) -> Result<usize, RadiosityError> {
        let n = self.mesh.patches.len();
        if shooter >= n || out.len() != n {
            return Err(RadiosityError::FormFactors(format!(
                "asked for patch {shooter}'s row of {} form factors, but the mesh has {n} patches",
                out.len()
            )));
        }
        Ok(n)
    }

    /// What a shot from `shooter` needs (its cells: a few dozen points).
    fn shooter(&self, shooter: usize) -> Shooter {
        let pi = &self.mesh.patches[shooter];
        let mut samples = Vec::with_capacity(self.samples() as usize);
        cells_of(pi, &self.mesh.vertices, self.grid, &mut samples);
        Shooter {
            index: shooter,
            polygon: corners(pi, &self.mesh.vertices),
            samples,
        }
    }
}

/// A patch's corners in order.
fn corners(p: &Patch, vertices: &[Vec3]) -> Vec<Vec3> {
    p.corners
        .iter()
        .filter(|&&c| c != NO_CORNER)
        .map(|&c| vertices[c as usize])
        .collect()
}

/// The patch cut into a k×k grid of cells (bilinear for a quad, k² equal sub-triangles for a
/// triangle), each as its centre and area, pushed onto `out`.
fn cells_of(p: &Patch, vertices: &[Vec3], k: u32, out: &mut Vec<Sample>) {
    let c = corners(p, vertices);
    let kf = k as f32;
    if let [a, b, cc, d] = c[..] {
        let at = |s: f32, t: f32| a.lerp(b, s).lerp(d.lerp(cc, s), t);
        for v in 0..k {
            for u in 0..k {
                let (s0, t0) = (u as f32 / kf, v as f32 / kf);
                let (s1, t1) = ((u + 1) as f32 / kf, (v + 1) as f32 / kf);
                let (p00, p10, p11, p01) = (at(s0, t0), at(s1, t0), at(s1, t1), at(s0, t1));
                // A flat quad's area is half the cross product of its diagonals.
                let area = 0.5 * (p11 - p00).cross(p01 - p10).length();
                out.push(Sample {
                    point: at((s0 + s1) * 0.5, (t0 + t1) * 0.5),
                    area,
                });
            }
        }
    } else if let [a, b, cc] = c[..] {
        let area = p.area / (kf * kf);
        let at = |i: f32, j: f32| a + (b - a) * (i / kf) + (cc - a) * (j / kf);
        for j in 0..k {
            for i in 0..(k - j) {
                let (i, jf) = (i as f32, j as f32);
                out.push(Sample {
                    point: at(i + 1.0 / 3.0, jf + 1.0 / 3.0),
                    area,
                });
                if (i as u32) + j + 1 < k {
                    out.push(Sample {
                        point: at(i + 2.0 / 3.0, jf + 2.0 / 3.0),
                        area,
                    });
                }
            }
        }
    }
}

/// Gauss–Legendre nodes and weights on [0, 1], k = 1..=6 (Abramowitz & Stegun 25.4.30).
fn gauss_legendre(k: u32) -> &'static [(f64, f64)] {
    const G1: [(f64, f64); 1] = [(0.5, 1.0)];
    const G2: [(f64, f64); 2] = [(0.211_324_87, 0.5), (0.788_675_13, 0.5)];
    const G3: [(f64, f64); 3] = [
        (0.112_701_67, 0.277_777_78),
        (0.5, 0.444_444_44),
        (0.887_298_33, 0.277_777_78),
    ];
    const G4: [(f64, f64); 4] = [
        (0.069_431_844, 0.173_927_42),
        (0.330_009_48, 0.326_072_58),
        (0.669_990_52, 0.326_072_58),
        (0.930_568_16, 0.173_927_42),
    ];
    const G5: [(f64, f64); 5] = [
        (0.046_910_077, 0.118_463_44),
        (0.230_765_34, 0.239_314_34),
        (0.5, 0.284_444_44),
        (0.769_234_66, 0.239_314_34),
        (0.953_089_92, 0.118_463_44),
    ];
    const G6: [(f64, f64); 6] = [
        (0.033_765_243, 0.085_662_246),
        (0.169_395_31, 0.180_380_79),
        (0.380_690_41, 0.233_956_97),
        (0.619_309_59, 0.233_956_97),
        (0.830_604_69, 0.180_380_79),
        (0.966_234_76, 0.085_662_246),
    ];
    match k {
        0 | 1 => &G1,
        2 => &G2,
        3 => &G3,
        4 => &G4,
        5 => &G5,
        _ => &G6,
    }
}

/// Receiving points on a patch: for a quad the k×k Gauss–Legendre points of its bilinear map,
/// each weighted by its share of the area (exact for the smooth part of F(p → i), where
/// evenly spaced points leave an error of a few tenths of a percent in a row's sum); for a
/// triangle the k² equal sub-triangles' centres.
fn gauss_points(p: &Patch, vertices: &[Vec3], k: u32, out: &mut Vec<Sample>) {
    let c = corners(p, vertices);
    let [a, b, cc, d] = c[..] else {
        cells_of(p, vertices, k, out);
        return;
    };
    let nodes = gauss_legendre(k.min(6));
    for &(t, wt) in nodes {
        for &(s, ws) in nodes {
            let (s, t, ws, wt) = (s as f32, t as f32, ws as f32, wt as f32);
            let point = a.lerp(b, s).lerp(d.lerp(cc, s), t);
            // The map's area element at (s, t).
            let ds = (b - a).lerp(cc - d, t);
            let dt = d.lerp(cc, s) - a.lerp(b, s);
            out.push(Sample {
                point,
                area: ws * wt * ds.cross(dt).length(),
            });
        }
    }
}

/// The exact unoccluded form factor from a differential area at `p` facing `normal` to the flat
/// polygon `polygon`: Lambert's contour integral, (1/2π) Σ_edges θ_k (n · unit(g_k × g_k+1)),
/// with g the corners relative to p and θ_k the angle each edge subtends. The polygon is first
/// clipped to p's hemisphere (what lies behind p's plane gives nothing).
fn polygon_factor(p: Vec3, normal: Vec3, polygon: &[Vec3]) -> f32 {
    // f64: far away the edges' terms nearly cancel, leaving (size / distance)² of them.
    let (p, normal) = (p.as_dvec3(), normal.as_dvec3());
    let mut clipped: Vec<DVec3> = Vec::with_capacity(polygon.len() + 2);
    for (k, a) in polygon.iter().enumerate() {
        let (a, b) = (a.as_dvec3(), polygon[(k + 1) % polygon.len()].as_dvec3());
        let (da, db) = (normal.dot(a - p), normal.dot(b - p));
        if da >= 0.0 {
            clipped.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            clipped.push(a + (b - a) * (da / (da - db)));
        }
    }
    if clipped.len() < 3 {
        return 0.0;
    }
    let mut sum = 0.0f64;
    for (k, &a) in clipped.iter().enumerate() {
        let (ga, gb) = (a - p, clipped[(k + 1) % clipped.len()] - p);
        let cross = ga.cross(gb);
        let length = cross.length();
        if length > 0.0 {
            let theta = length.atan2(ga.dot(gb));
            sum += theta * normal.dot(cross / length);
        }
    }
    (sum / std::f64::consts::TAU).abs() as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point at height h under the centre of a 2a × 2a square: four corner rectangles of the
    /// catalogue's "element to parallel rectangle, normal through a corner",
    /// (1/2π)[X/√(1+X²) atan(Y/√(1+X²)) + Y/√(1+Y²) atan(X/√(1+Y²))] with X = Y = a/h, give
    /// (4/π)·s·atan(s), s = X/√(1+X²) (Howell, "A catalog of radiation heat transfer
    /// configuration factors", B-3).
    #[test]
    fn the_polygon_factor_matches_a_square_above_a_point() {
        for (a, h) in [(0.5f32, 0.3f32), (0.5, 2.0), (1.0, 0.05)] {
            let square = [
                Vec3::new(-a, h, -a),
                Vec3::new(a, h, -a),
                Vec3::new(a, h, a),
                Vec3::new(-a, h, a),
            ];
            let got = polygon_factor(Vec3::ZERO, Vec3::Y, &square);
            let x = a / h;
            let s = x / (1.0 + x * x).sqrt();
            let expected = 4.0 / std::f32::consts::PI * s * s.atan();
            assert!(
                (got - expected).abs() < 1e-4 * expected.max(1.0),
                "a {a}, h {h}: got {got}, expected {expected}"
            );
            // Tilted to face the square's edge: the half behind the point's plane is clipped.
            let tilted = polygon_factor(Vec3::ZERO, Vec3::X, &square);
            assert!(tilted > 0.0 && tilted < 0.5, "{tilted}");
        }
    }

    /// The cells and the Gauss points each cover their patch: their areas sum to its area.
    #[test]
    fn cells_and_gauss_points_cover_the_patch() {
        use crate::scene::{MeshKind, Object, Scene, Transform};
        for mesh_kind in [
            MeshKind::Plane { subdivisions: 1 },
            MeshKind::Icosphere { detail: 0 },
        ] {
            let scene = Scene {
                objects: vec![Object {
                    mesh: mesh_kind,
                    transform: Transform {
                        scale: Vec3::new(2.0, 1.0, 0.5),
                        ..Transform::default()
                    },
                    ..Object::default()
                }],
                ..Scene::default()
            };
            let mesh = PatchMesh::from_scene(&scene).expect("patches");
            let patch = &mesh.patches[0];
            for k in 1..=6 {
                let mut cells = Vec::new();
                cells_of(patch, &mesh.vertices, k, &mut cells);
                assert_eq!(cells.len(), (k * k) as usize);
                let mut gauss = Vec::new();
                gauss_points(patch, &mesh.vertices, k, &mut gauss);
                for set in [&cells, &gauss] {
                    let area: f32 = set.iter().map(|c| c.area).sum();
                    assert!(
                        (area - patch.area).abs() < 1e-5 * patch.area,
                        "k {k}: {area}"
                    );
                }
            }
        }
    }
}
