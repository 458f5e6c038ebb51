//! Checks of a mesh's geometry, in f64, shared by the mesh tests: its volume, winding, holes
//! and normals.
#![allow(dead_code)]

use std::collections::HashMap;
use std::f64::consts::PI;

use glam::{DVec3, Vec3};
use shadelab::scene::Mesh;

pub fn d(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

pub fn triangles(mesh: &Mesh) -> impl Iterator<Item = [DVec3; 3]> + '_ {
    mesh.triangles()
        .map(|t| [d(t[0].position), d(t[1].position), d(t[2].position)])
}

/// Σ a·(b×c)/6: the enclosed volume of a closed mesh, positive when its triangles wind
/// counter-clockwise seen from outside.
pub fn signed_volume(mesh: &Mesh) -> f64 {
    triangles(mesh)
        .map(|[a, b, c]| a.dot(b.cross(c)) / 6.0)
        .sum()
}

/// How many times the surface winds around `q` (1 inside a closed outward mesh, 0 outside),
/// from the triangles' solid angles (Van Oosterom & Strackee). Meaningful near any patch of an
/// oriented surface, closed or not: it drops by one on crossing the surface along its outward
/// side.
pub fn winding_number(mesh: &Mesh, q: DVec3) -> f64 {
    let total: f64 = triangles(mesh)
        .map(|[a, b, c]| {
            let (a, b, c) = (a - q, b - q, c - q);
            let (la, lb, lc) = (a.length(), b.length(), c.length());
            let num = a.dot(b.cross(c));
            let den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
            2.0 * num.atan2(den)
        })
        .sum();
    total / (4.0 * PI)
}

/// Groups positions closer than `tolerance` (seams and shared patch edges are evaluated twice,
/// and may differ in the last bit): the id of each position's group.
pub fn weld(positions: &[DVec3], tolerance: f64) -> Vec<usize> {
    let cell = |p: DVec3| (p / (tolerance * 4.0)).floor().as_i64vec3();
    let mut grid: HashMap<glam::I64Vec3, Vec<usize>> = HashMap::new();
    let mut reps: Vec<DVec3> = Vec::new();
    positions
        .iter()
        .map(|&p| {
            let c = cell(p);
            let mut found = None;
            'search: for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        let key = c + glam::I64Vec3::new(dx, dy, dz);
                        for &r in grid.get(&key).into_iter().flatten() {
                            if reps[r].distance(p) < tolerance {
                                found = Some(r);
                                break 'search;
                            }
                        }
                    }
                }
            }
            found.unwrap_or_else(|| {
                reps.push(p);
                grid.entry(c).or_default().push(reps.len() - 1);
                reps.len() - 1
            })
        })
        .collect()
}

/// Directed edges between welded positions: how often each is used.
pub fn directed_edges(mesh: &Mesh) -> HashMap<(usize, usize), usize> {
    let positions: Vec<DVec3> = mesh.vertices.iter().map(|v| d(v.position)).collect();
    let id = weld(&positions, 1e-5);
    let mut edges = HashMap::new();
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| id[t[k] as usize]);
        for (from, to) in [(a, b), (b, c), (c, a)] {
            if from != to {
                *edges.entry((from, to)).or_insert(0) += 1;
            }
        }
    }
    edges
}

/// Neighbouring triangles traverse their shared edge in opposite directions: no directed edge
/// is used twice.
pub fn assert_consistently_wound(name: &str, mesh: &Mesh) {
    let edges = directed_edges(mesh);
    let twice = edges.values().filter(|&&n| n > 1).count();
    assert_eq!(
        twice, 0,
        "{name}: {twice} edges wound the same way by two triangles"
    );
}

/// Every edge has a partner going the other way: no holes.
pub fn assert_closed(name: &str, mesh: &Mesh) {
    let edges = directed_edges(mesh);
    let open = edges
        .keys()
        .filter(|&&(a, b)| !edges.contains_key(&(b, a)))
        .count();
    assert_eq!(open, 0, "{name}: {open} edges on a hole");
}

/// The share of non-degenerate triangles with a vertex normal on the wrong side of the face.
pub fn normals_against_winding(mesh: &Mesh) -> f64 {
    let (mut bad, mut total) = (0usize, 0usize);
    for [a, b, c] in mesh.triangles() {
        let face = (d(b.position) - d(a.position)).cross(d(c.position) - d(a.position));
        if face.length() < 1e-12 {
            continue;
        }
        total += 1;
        if [a, b, c].iter().any(|v| face.dot(d(v.normal)) <= 0.0) {
            bad += 1;
        }
    }
    bad as f64 / total.max(1) as f64
}

/// At the centre of a sample of triangles, the point a little way against the interpolated
/// normal is inside the surface (winding number about 1) and, for a closed mesh, the point a
/// little way along it outside (about 0). The teapot is not closed and its handle and spout
/// reach into its body, so there the outside point may be inside another part (winding number
/// 1, or 2 within both), but never at −1 as in a part turned inside out.
pub fn assert_normals_point_out(name: &str, mesh: &Mesh, samples: usize, closed: bool) {
    let count = mesh.triangle_count();
    let step = (count / samples).max(1);
    let mut wrong = Vec::new();
    for (k, [a, b, c]) in mesh.triangles().enumerate().step_by(step) {
        let centre = (d(a.position) + d(b.position) + d(c.position)) / 3.0;
        let normal = (d(a.normal) + d(b.normal) + d(c.normal)).normalize_or_zero();
        let eps = 1e-4;
        let inside = winding_number(mesh, centre - normal * eps);
        let outside = winding_number(mesh, centre + normal * eps);
        let out_ok = if closed {
            outside < 0.5
        } else {
            outside > -0.5
        };
        if !(inside > 0.5 && out_ok) {
            wrong.push((k, inside, outside));
        }
    }
    assert!(
        wrong.is_empty(),
        "{name}: normals point inward at (triangle, winding inside, outside) {wrong:?}"
    );
}

pub fn bounds(mesh: &Mesh) -> (Vec3, Vec3) {
    mesh.vertices.iter().fold(
        (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
        |(lo, hi), v| (lo.min(v.position), hi.max(v.position)),
    )
}

pub fn assert_unit_normals(name: &str, mesh: &Mesh) {
    for v in &mesh.vertices {
        assert!(
            (v.normal.length() - 1.0).abs() < 1e-4,
            "{name}: normal {} is not unit length",
            v.normal
        );
    }
}
