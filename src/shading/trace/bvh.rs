//! A bounding-volume hierarchy over a scene's world-space triangles: closest hits for the
//! reference's camera rays, any hits for its shadow and ambient-occlusion rays.
//!
//! Built once per reference renderer by median splits on the longest axis of the triangles'
//! centroids (simple, and good enough for scenes of up to a few hundred thousand triangles:
//! the queries cost a few dozen box tests instead of one test per triangle).

use glam::Vec3;

use crate::platform::runner::Budget;
use crate::scene::{EDGE_SLACK, Ray};

/// Triangles per leaf at most.
const LEAF_SIZE: usize = 4;

/// One triangle as the hierarchy stores it: its corners, and where it came from.
#[derive(Clone, Copy, Debug)]
pub struct BvhTriangle {
    /// Counter-clockwise seen from its front (a mirrored object's triangles already reversed).
    pub corners: [Vec3; 3],
    /// The object's index in the scene.
    pub object: u32,
    /// The triangle's index in its object's mesh.
    pub index: u32,
    /// Whether shadow rays stop at it (`Object::casts_shadows`).
    pub casts_shadows: bool,
}

impl BvhTriangle {
    fn centroid(&self) -> Vec3 {
        (self.corners[0] + self.corners[1] + self.corners[2]) / 3.0
    }

    /// Brute force compares hits in (object, index) order; ties go to the earlier one.
    fn order(&self) -> (u32, u32) {
        (self.object, self.index)
    }
}

/// Which triangles stop an any-hit ray.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Occluders {
    /// Every triangle (ambient occlusion).
    All,
    /// Only those of objects that cast shadows (shadow rays).
    ShadowCasters,
}

/// The nearest front-face hit of a ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub t: f32,
    pub object: usize,
    pub index: usize,
    /// Barycentric weights of the hit, as [`Ray::hit_triangle`] gives them.
    pub bary: Vec3,
}

#[derive(Clone, Copy, Debug)]
struct Node {
    min: Vec3,
    max: Vec3,
    /// Leaf: the first triangle; inner node: the first child (the second follows it).
    first: u32,
    /// Leaf: how many triangles; 0 for an inner node.
    count: u32,
}

#[derive(Debug, Default)]
pub struct Bvh {
    nodes: Vec<Node>,
    triangles: Vec<BvhTriangle>,
}

/// Triangles a split sorts per work unit of [`BvhBuild::advance`].
const TRIANGLES_PER_UNIT: usize = 2048;

/// A [`Bvh`] built a node at a time, for work in slices of a frame: the tree `Bvh::new`
/// builds, split in the same order.
pub struct BvhBuild {
    nodes: Vec<Node>,
    triangles: Vec<BvhTriangle>,
    /// Nodes still to split, the next on top.
    pending: Vec<usize>,
}

impl BvhBuild {
    /// The root, bounding every triangle (one pass over them); nothing split yet.
    pub fn new(triangles: Vec<BvhTriangle>) -> Self {
        let mut nodes = Vec::with_capacity(2 * triangles.len() / LEAF_SIZE + 1);
        let mut pending = Vec::new();
        if !triangles.is_empty() {
            nodes.push(leaf(&triangles, 0, triangles.len()));
            pending.push(0);
        }
        Self {
            nodes,
            triangles,
            pending,
        }
    }

    /// The box around everything, as [`Bvh::bounds`] will give it.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        self.nodes.first().map(|n| (n.min, n.max))
    }

    /// Splits nodes while `budget` has units left (a unit per [`TRIANGLES_PER_UNIT`]
    /// triangles sorted; one split is not cut, so the root's may spend several at once);
    /// whether the tree is complete.
    pub fn advance(&mut self, budget: &mut Budget) -> bool {
        let mut sorted = 0;
        while budget.left() {
            let Some(index) = self.pending.pop() else {
                break;
            };
            sorted += split_one(
                &mut self.nodes,
                &mut self.triangles,
                &mut self.pending,
                index,
            );
            // Spent a unit at a time, so the clock is read once a unit, not once a node.
            if sorted >= TRIANGLES_PER_UNIT {
                budget.spend((sorted / TRIANGLES_PER_UNIT) as u64);
                sorted %= TRIANGLES_PER_UNIT;
            }
        }
        if sorted > 0 {
            budget.spend(1);
        }
        self.pending.is_empty()
    }

    /// The tree, split to the end first.
    pub fn finish(mut self) -> Bvh {
        while let Some(index) = self.pending.pop() {
            split_one(
                &mut self.nodes,
                &mut self.triangles,
                &mut self.pending,
                index,
            );
        }
        Bvh {
            nodes: self.nodes,
            triangles: self.triangles,
        }
    }
}

impl Bvh {
    pub fn new(triangles: Vec<BvhTriangle>) -> Self {
        BvhBuild::new(triangles).finish()
    }

    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// The box around everything, `None` when empty.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        self.nodes.first().map(|n| (n.min, n.max))
    }

    /// The nearest front face the ray hits ([`Ray::hit_triangle`]: back faces are culled, as
    /// the rasteriser culls them). Exactly what testing every triangle in (object, index)
    /// order would find, ties included.
    pub fn closest_hit(&self, ray: &Ray) -> Option<Hit> {
        let inverse = ray.direction.recip();
        let mut best: Option<(f32, BvhTriangle, Vec3)> = None;
        // Nodes to visit with the distance at which the ray enters them, the nearer child
        // on top, so that near hits shrink the search early.
        let mut stack: Vec<(u32, f32)> = Vec::with_capacity(64);
        if let Some(root) = self.nodes.first()
            && let Some(entry) = slab_entry(root, ray.origin, inverse, f32::INFINITY)
        {
            stack.push((0, entry));
        }
        while let Some((i, entry)) = stack.pop() {
            let limit = best.as_ref().map_or(f32::INFINITY, |b| b.0);
            if entry > limit {
                continue;
            }
            let node = &self.nodes[i as usize];
            if node.count == 0 {
                let children = [node.first, node.first + 1].map(|c| {
                    slab_entry(&self.nodes[c as usize], ray.origin, inverse, limit)
                        .map(|entry| (c, entry))
                });
                match children {
                    [Some(a), Some(b)] if a.1 <= b.1 => stack.extend([b, a]),
                    [Some(a), Some(b)] => stack.extend([a, b]),
                    [Some(only), None] | [None, Some(only)] => stack.push(only),
                    [None, None] => {}
                }
                continue;
            }
            let range = node.first as usize..(node.first + node.count) as usize;
            for triangle in &self.triangles[range] {
                let [a, b, c] = triangle.corners;
                if let Some((t, bary)) = ray.hit_triangle(a, b, c) {
                    let better = best.as_ref().is_none_or(|(best_t, best_tri, _)| {
                        t < *best_t || (t == *best_t && triangle.order() < best_tri.order())
                    });
                    if better {
                        best = Some((t, *triangle, bary));
                    }
                }
            }
        }
        best.map(|(t, triangle, bary)| Hit {
            t,
            object: triangle.object as usize,
            index: triangle.index as usize,
            bary,
        })
    }

    /// Whether anything in `occluders` lies on the segment from `origin` along the unit vector
    /// `direction`, at a distance in (0, `max_t`). Both faces count: a closed object blocks
    /// light whichever of its faces a ray meets first.
    pub fn occluded(
        &self,
        origin: Vec3,
        direction: Vec3,
        max_t: f32,
        occluders: Occluders,
    ) -> bool {
        let inverse = direction.recip();
        let mut stack = Vec::with_capacity(64);
        if !self.nodes.is_empty() {
            stack.push(0u32);
        }
        while let Some(i) = stack.pop() {
            let node = &self.nodes[i as usize];
            if slab_entry(node, origin, inverse, max_t).is_none() {
                continue;
            }
            if node.count == 0 {
                stack.push(node.first);
                stack.push(node.first + 1);
                continue;
            }
            let range = node.first as usize..(node.first + node.count) as usize;
            let blocked = self.triangles[range].iter().any(|triangle| {
                (occluders == Occluders::All || triangle.casts_shadows)
                    && hit_either_face(origin, direction, &triangle.corners)
                        .is_some_and(|t| t < max_t)
            });
            if blocked {
                return true;
            }
        }
        false
    }
}

/// A leaf node holding `triangles[start..end]`.
fn leaf(triangles: &[BvhTriangle], start: usize, end: usize) -> Node {
    let (mut min, mut max) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
    for corner in triangles[start..end].iter().flat_map(|t| t.corners) {
        min = min.min(corner);
        max = max.max(corner);
    }
    // Padded so that rounding in the slab test never misses a triangle lying in a box face
    // (a flat floor's box has no thickness at all).
    let pad = 1e-5 * (max - min).max_element() + 1e-6;
    Node {
        min: min - Vec3::splat(pad),
        max: max + Vec3::splat(pad),
        first: start as u32,
        count: (end - start) as u32,
    }
}

/// Splits node `index` (a leaf) at the median centroid on its longest centroid axis, pushing
/// its children onto `pending` (an explicit stack: deep meshes must not overflow the thread's
/// stack), until leaves hold at most [`LEAF_SIZE`] triangles. Returns the triangles sorted.
fn split_one(
    nodes: &mut Vec<Node>,
    triangles: &mut [BvhTriangle],
    pending: &mut Vec<usize>,
    index: usize,
) -> usize {
    let node = nodes[index];
    let (start, count) = (node.first as usize, node.count as usize);
    if count <= LEAF_SIZE {
        return 0;
    }
    let slice = &mut triangles[start..start + count];
    let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
    for t in slice.iter() {
        lo = lo.min(t.centroid());
        hi = hi.max(t.centroid());
    }
    let extent = hi - lo;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    let mid = count / 2;
    slice.select_nth_unstable_by(mid, |a, b| {
        a.centroid()[axis].total_cmp(&b.centroid()[axis])
    });
    let first = nodes.len();
    nodes.push(leaf(triangles, start, start + mid));
    nodes.push(leaf(triangles, start + mid, start + count));
    nodes[index].first = first as u32;
    nodes[index].count = 0;
    pending.push(first);
    pending.push(first + 1);
    count
}

/// Where the ray enters the node's box (0 if it starts inside), if it meets the box at some
/// distance in [0, `limit`].
fn slab_entry(node: &Node, origin: Vec3, inverse: Vec3, limit: f32) -> Option<f32> {
    let t1 = (node.min - origin) * inverse;
    let t2 = (node.max - origin) * inverse;
    // A ray parallel to an axis whose origin lies in one of that slab's planes gives 0·∞ =
    // NaN there: it runs inside the slab's closed interval for every t, so that axis bounds
    // nothing. (Keeping the other bound instead, ±∞, would lose it: the centre row of an odd
    // height, level with the camera, fell through a sphere's equator.)
    let (mut near, mut far) = (f32::NEG_INFINITY, f32::INFINITY);
    for (a, b) in t1.to_array().into_iter().zip(t2.to_array()) {
        if !(a.is_nan() || b.is_nan()) {
            near = near.max(a.min(b));
            far = far.min(a.max(b));
        }
    }
    let near = near.max(0.0);
    (far >= near && near <= limit).then_some(near)
}

/// Möller–Trumbore without culling: the distance to the triangle, if in front of the origin.
fn hit_either_face(origin: Vec3, direction: Vec3, [a, b, c]: &[Vec3; 3]) -> Option<f32> {
    let (e1, e2) = (*b - *a, *c - *a);
    let p = direction.cross(e2);
    let det = e1.dot(p);
    if det.abs() <= 1e-12 {
        return None;
    }
    let inv = 1.0 / det;
    let s = origin - *a;
    let u = s.dot(p) * inv;
    if !(-EDGE_SLACK..=1.0 + EDGE_SLACK).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = direction.dot(q) * inv;
    if v < -EDGE_SLACK || u + v > 1.0 + EDGE_SLACK {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > 0.0).then_some(t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::MeshKind;

    // Seeded, so the test rays are the same every run.
    use super::super::SplitMix as Rng;

    /// A uniform point in the cube of half-side `half` about the origin.
    fn in_box(rng: &mut Rng, half: f32) -> Vec3 {
        Vec3::new(rng.next(), rng.next(), rng.next()) * 2.0 * half - Vec3::splat(half)
    }

    fn teapot() -> Vec<BvhTriangle> {
        triangles_of(MeshKind::Teapot { level: 6 })
    }

    /// `mesh`'s triangles as one shadow-casting object's.
    fn triangles_of(mesh: MeshKind) -> Vec<BvhTriangle> {
        mesh.generate()
            .triangles()
            .enumerate()
            .map(|(index, t)| BvhTriangle {
                corners: t.map(|v| v.position),
                object: 0,
                index: index as u32,
                casts_shadows: true,
            })
            .collect()
    }

    /// Every triangle in order, the way the reference looked for hits before the hierarchy.
    fn brute_force(triangles: &[BvhTriangle], ray: &Ray) -> Option<(f32, usize, Vec3)> {
        let mut best: Option<(f32, usize, Vec3)> = None;
        for t in triangles {
            let [a, b, c] = t.corners;
            if let Some((d, bary)) = ray.hit_triangle(a, b, c)
                && best.is_none_or(|b| d < b.0)
            {
                best = Some((d, t.index as usize, bary));
            }
        }
        best
    }

    /// A ray level with a box's face, parallel to it (the centre row of an odd-height view
    /// whose camera is level with a sphere's equator): inside the slab, so it is not lost.
    #[test]
    fn a_ray_in_a_boxs_face_plane_still_enters_it() {
        let bvh = Bvh::new(triangles_of(MeshKind::Sphere {
            segments: 64,
            rings: 32,
        }));
        let mut missed = Vec::new();
        for i in 0..=40 {
            let x = -0.4 + 0.02 * i as f32;
            // Exactly level with the equator (y = 0 at the origin and along the ray).
            let ray = Ray {
                origin: Vec3::new(0.0, 0.0, 3.0),
                direction: (Vec3::new(x, 0.0, 0.0) - Vec3::new(0.0, 0.0, 3.0)).normalize(),
            };
            if bvh.closest_hit(&ray).is_none() {
                missed.push(x);
            }
        }
        assert!(
            missed.is_empty(),
            "level rays at x = {missed:?} missed the sphere"
        );
    }

    #[test]
    fn closest_hit_equals_brute_force_on_random_rays_over_the_teapot() {
        let triangles = teapot();
        let bvh = Bvh::new(triangles.clone());
        let mut rng = Rng(12);
        let mut hits = 0;
        for _ in 0..3000 {
            // From a box around the teapot towards a point near it: most rays hit, some miss.
            let origin = in_box(&mut rng, 3.0);
            let target = in_box(&mut rng, 0.8);
            let ray = Ray {
                origin,
                direction: (target - origin).normalize(),
            };
            let want = brute_force(&triangles, &ray);
            let got = bvh.closest_hit(&ray).map(|h| (h.t, h.index, h.bary));
            assert_eq!(got, want, "ray {ray:?}");
            hits += usize::from(want.is_some());
        }
        assert!(
            hits > 300,
            "only {hits} of 3000 rays hit: the test says little"
        );
    }

    #[test]
    fn any_hit_agrees_with_brute_force_and_honours_casters() {
        let mut triangles = teapot();
        let bvh = Bvh::new(triangles.clone());
        let mut rng = Rng(7);
        let mut blocked = 0;
        for _ in 0..2000 {
            let origin = in_box(&mut rng, 2.0);
            let direction = (in_box(&mut rng, 1.0) - origin).normalize_or(Vec3::X);
            let max_t = 4.0 * rng.next();
            let want = triangles
                .iter()
                .any(|t| hit_either_face(origin, direction, &t.corners).is_some_and(|d| d < max_t));
            let got = bvh.occluded(origin, direction, max_t, Occluders::ShadowCasters);
            assert_eq!(got, want, "{origin} {direction} {max_t}");
            blocked += usize::from(want);
        }
        assert!(blocked > 80, "only {blocked} of 2000 rays blocked");
        // A teapot that casts no shadow blocks no shadow ray, but still every AO ray.
        for t in &mut triangles {
            t.casts_shadows = false;
        }
        let bvh = Bvh::new(triangles);
        let (origin, direction) = (Vec3::new(0.0, 0.2, 3.0), Vec3::NEG_Z);
        assert!(!bvh.occluded(origin, direction, 10.0, Occluders::ShadowCasters));
        assert!(bvh.occluded(origin, direction, 10.0, Occluders::All));
        // Nothing is hit beyond max_t, or behind the origin.
        assert!(!bvh.occluded(origin, direction, 0.5, Occluders::All));
        assert!(!bvh.occluded(origin, -direction, 10.0, Occluders::All));
    }

    /// Built in slices of a unit, the tree is the one built at once, node for node, and no
    /// slice but those splitting nodes of over a unit's triangles spends more than one.
    #[test]
    fn a_tree_built_in_slices_is_the_tree_built_at_once() {
        use crate::platform::runner::Limit;
        let triangles = teapot();
        let whole = Bvh::new(triangles.clone());
        let mut build = BvhBuild::new(triangles.clone());
        assert_eq!(build.bounds(), whole.bounds());
        let mut slices = 0;
        loop {
            let mut budget = Budget::new(Limit::Units(1));
            let complete = build.advance(&mut budget);
            // The root's split sorts every triangle; below it every split is under a unit's.
            let most = triangles.len().div_ceil(TRIANGLES_PER_UNIT) as u64;
            assert!(budget.spent() <= most, "{} units", budget.spent());
            slices += 1;
            if complete {
                break;
            }
        }
        assert!(slices > 3, "{slices} slices");
        let sliced = build.finish();
        assert_eq!(format!("{:?}", sliced.nodes), format!("{:?}", whole.nodes));
        assert_eq!(
            format!("{:?}", sliced.triangles),
            format!("{:?}", whole.triangles)
        );
    }
}
