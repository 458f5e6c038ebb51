use glam::Vec3;

use super::teapot_data::{TEAPOT_PATCHES, TEAPOT_POINTS};
use super::{Mesh, MeshVertex};

/// Control points of one bicubic patch, `[row][column]`, in shadelab's Y-up frame.
type Patch = [[Vec3; 4]; 4];

/// The Utah teapot, from Newell's 32 Bézier patches (see `teapot_data.rs` for the numbers' source),
/// each evaluated on a `level`×`level` grid of quads: `32·(level + 1)²` vertices and
/// `64·level² − 8·level` triangles (the lid's and bottom's 8 patches lose the `level` triangles
/// whose corners meet at their pole). Normals come from the patch derivatives. The spout points
/// along +X, the lid up +Y; the pot is scaled so its longest side is 1 and centred on its
/// bounding box, like the other built-in meshes.
///
/// Like the original it is not watertight: the spout's tip is open, a thin ring is open between
/// the lid and the rim, and the handle and spout end inside the body.
pub fn teapot(level: u32) -> Mesh {
    let n = level.max(1);
    let patches = patches();
    let (min, max) = bounds(&patches);
    let centre = (min + max) / 2.0;
    let scale = 1.0 / (max - min).max_element();
    let mut mesh = Mesh::default();
    for patch in &patches {
        push_patch(&mut mesh, patch, n);
    }
    for v in &mut mesh.vertices {
        v.position = (v.position - centre) * scale;
    }
    mesh
}

/// The patches with Z-up data turned to Y up: (x, y, z) → (x, z, −y), a rotation, so windings
/// and cross products keep their sense.
fn patches() -> Vec<Patch> {
    TEAPOT_PATCHES
        .iter()
        .map(|indices| {
            std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    let [x, y, z] = TEAPOT_POINTS[indices[4 * i + j] as usize];
                    Vec3::new(x, z, -y)
                })
            })
        })
        .collect()
}

/// Bounding box of the surface (not of the control points, which stick out further), from a
/// fixed fine sampling so that every level is centred and scaled alike (to within 1e-5).
fn bounds(patches: &[Patch]) -> (Vec3, Vec3) {
    const STEPS: u32 = 64;
    let (mut min, mut max) = (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN));
    for patch in patches {
        for i in 0..=STEPS {
            for j in 0..=STEPS {
                let (u, v) = (i as f32 / STEPS as f32, j as f32 / STEPS as f32);
                let (p, _, _) = evaluate(patch, u, v);
                min = min.min(p);
                max = max.max(p);
            }
        }
    }
    (min, max)
}

/// Cubic Bernstein weights at `t` and their derivatives.
fn bernstein(t: f32) -> ([f32; 4], [f32; 4]) {
    let s = 1.0 - t;
    (
        [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t],
        [
            -3.0 * s * s,
            3.0 * s * s - 6.0 * t * s,
            6.0 * t * s - 3.0 * t * t,
            3.0 * t * t,
        ],
    )
}

/// The point at (u, v) and the derivatives along u and v.
fn evaluate(patch: &Patch, u: f32, v: f32) -> (Vec3, Vec3, Vec3) {
    let (bu, du) = bernstein(u);
    let (bv, dv) = bernstein(v);
    let (mut p, mut pu, mut pv) = (Vec3::ZERO, Vec3::ZERO, Vec3::ZERO);
    for i in 0..4 {
        for j in 0..4 {
            let c = patch[i][j];
            p += c * (bu[i] * bv[j]);
            pu += c * (du[i] * bv[j]);
            pv += c * (bu[i] * dv[j]);
        }
    }
    (p, pu, pv)
}

/// Below this length (in data units, where the derivatives are 0.3 to 10 long) the cross product
/// of the derivatives gives no direction.
const DEGENERATE: f32 = 1e-4;

/// Outward unit normal at (u, v). The data's patches all have `∂P/∂v × ∂P/∂u` pointing out.
/// Where that vanishes (the poles at the lid's top and the base's centre, where a whole row of
/// control points is one point) the normal is taken a little way inside the patch instead, and
/// failing that along the vertical axis, away from the pot's middle.
fn normal(patch: &Patch, u: f32, v: f32, on_pole: bool) -> Vec3 {
    let (p, pu, pv) = evaluate(patch, u, v);
    let n = pv.cross(pu);
    if !on_pole && n.length() > DEGENERATE {
        return n.normalize();
    }
    const INSET: f32 = 1e-3;
    let (_, pu, pv) = evaluate(
        patch,
        u.clamp(INSET, 1.0 - INSET),
        v.clamp(INSET, 1.0 - INSET),
    );
    let n = pv.cross(pu);
    if n.length() > DEGENERATE {
        n.normalize()
    } else if p.y > 1.575 {
        Vec3::Y
    } else {
        Vec3::NEG_Y
    }
}

/// Appends one patch as an `n`×`n` grid, leaving out the triangles whose two corners lie on a
/// patch edge collapsed to a point.
fn push_patch(mesh: &mut Mesh, patch: &Patch, n: u32) {
    let same = |a: [Vec3; 4]| a.iter().all(|&p| p == a[0]);
    let column = |j: usize| std::array::from_fn(|i| patch[i][j]);
    // Which edges are one point: u = 0, u = 1, v = 0, v = 1.
    let collapsed = [
        same(patch[0]),
        same(patch[3]),
        same(column(0)),
        same(column(3)),
    ];
    let base = mesh.vertices.len() as u32;
    let step = 1.0 / n as f32;
    for i in 0..=n {
        for j in 0..=n {
            let (u, v) = (i as f32 * step, j as f32 * step);
            let pole = match (i, j) {
                (0, _) if collapsed[0] => Some(patch[0][0]),
                (i, _) if i == n && collapsed[1] => Some(patch[3][0]),
                (_, 0) if collapsed[2] => Some(patch[0][0]),
                (_, j) if j == n && collapsed[3] => Some(patch[0][3]),
                _ => None,
            };
            let (position, _, _) = evaluate(patch, u, v);
            mesh.vertices.push(MeshVertex {
                // Exactly the pole, so that its vertices coincide.
                position: pole.unwrap_or(position),
                normal: normal(patch, u, v, pole.is_some()),
            });
        }
    }
    let row = n + 1;
    for i in 0..n {
        for j in 0..n {
            let a = base + i * row + j;
            let (b, c, d) = (a + 1, a + row + 1, a + row);
            // (a, b, c) loses a side when a–b (u = 0) or b–c (v = 1) is a point.
            if !(i == 0 && collapsed[0] || j + 1 == n && collapsed[3]) {
                mesh.indices.extend_from_slice(&[a, b, c]);
            }
            // (a, c, d) loses a side when c–d (u = 1) or a–d (v = 0) is a point.
            if !(i + 1 == n && collapsed[1] || j == 0 && collapsed[2]) {
                mesh.indices.extend_from_slice(&[a, c, d]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_follow_the_level() {
        for level in [1, 2, 6] {
            let mesh = teapot(level);
            let per_patch = (level as usize + 1).pow(2);
            assert_eq!(mesh.vertices.len(), 32 * per_patch);
            // 32 patches of 2·level² triangles, less `level` at each of the 8 pole patches.
            let l = level as usize;
            assert_eq!(mesh.triangle_count(), 32 * 2 * l * l - 8 * l);
        }
    }

    #[test]
    fn data_is_mirror_symmetric() {
        // The teapot is symmetric about its XZ plane (y → −y in the data's Z-up frame), so every
        // control point's mirror image is also a control point: a check on the transcription.
        for (k, &[x, y, z]) in TEAPOT_POINTS.iter().enumerate() {
            let mirrored = TEAPOT_POINTS
                .iter()
                .any(|&[a, b, c]| a == x && b == -y && c == z);
            assert!(mirrored, "point {k} ({x}, {y}, {z}) has no mirror image");
        }
    }

    #[test]
    fn round_parts_are_quarter_circles() {
        // Rim, body, lid and bottom rows are quarter circles of radius r drawn with the usual
        // four control points: (r, 0), (r, 0.56r), (0.56r, r), (0, r) up to signs (0.5625 on
        // the knob).
        let round = (0..12).chain(20..32);
        for p in round {
            for row in TEAPOT_PATCHES[p].chunks(4) {
                let pts: Vec<[f32; 3]> = row.iter().map(|&i| TEAPOT_POINTS[i as usize]).collect();
                let r = pts
                    .iter()
                    .map(|q| q[0].abs().max(q[1].abs()))
                    .fold(0.0, f32::max);
                for q in &pts {
                    let (a, b) = (q[0].abs(), q[1].abs());
                    let (hi, lo) = (a.max(b), a.min(b));
                    assert!(
                        (hi - r).abs() < 1e-6 && (lo < 1e-6 || (lo / r - 0.56).abs() < 0.003),
                        "patch {p}: {q:?} is not on the quarter circle of radius {r}"
                    );
                    assert!(q[2] == pts[0][2], "patch {p}: a round row has one height");
                }
            }
        }
    }

    #[test]
    fn fits_the_unit_cube() {
        let mesh = teapot(8);
        let (mut min, mut max) = (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN));
        for v in &mesh.vertices {
            min = min.min(v.position);
            max = max.max(v.position);
            assert!((v.normal.length() - 1.0).abs() < 1e-5);
        }
        assert!(((max - min).max_element() - 1.0).abs() < 1e-3);
        assert!(((max + min) / 2.0).length() < 1e-3);
        // Handle to spout is the longest side, along X.
        assert_eq!((max - min).max_element(), (max - min).x);
    }

    #[test]
    fn poles_face_along_the_axis() {
        let mesh = teapot(4);
        let top = mesh
            .vertices
            .iter()
            .max_by(|a, b| a.position.y.total_cmp(&b.position.y));
        let bottom = mesh
            .vertices
            .iter()
            .min_by(|a, b| a.position.y.total_cmp(&b.position.y));
        assert!(top.is_some_and(|v| v.normal.dot(Vec3::Y) > 0.99));
        assert!(bottom.is_some_and(|v| v.normal.dot(Vec3::NEG_Y) > 0.99));
    }
}
