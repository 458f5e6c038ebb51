use glam::Vec3;

use super::Mesh;

/// A unit cube centred at the origin. Each face is an `n`×`n` grid whose vertices all carry the
/// face's normal, so `n = 1` gives the 24-vertex cube on which Gouraud shading misses highlights.
pub fn cube(n: u32) -> Mesh {
    // (normal, u, v) with u × v = normal, so the grid's triangles face outward.
    let faces = [
        (Vec3::Z, Vec3::X, Vec3::Y),
        (Vec3::NEG_Z, Vec3::NEG_X, Vec3::Y),
        (Vec3::X, Vec3::NEG_Z, Vec3::Y),
        (Vec3::NEG_X, Vec3::Z, Vec3::Y),
        (Vec3::Y, Vec3::X, Vec3::NEG_Z),
        (Vec3::NEG_Y, Vec3::X, Vec3::Z),
    ];
    let mut mesh = Mesh::default();
    for (normal, u, v) in faces {
        let origin = 0.5 * (normal - u - v);
        mesh.push_grid(origin, u, v, normal, n);
    }
    mesh
}
