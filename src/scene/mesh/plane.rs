use glam::Vec3;

use super::Mesh;

/// A 2×2 square in the XZ plane, centred at the origin and facing +Y, as an `n`×`n` grid.
pub fn plane(n: u32) -> Mesh {
    let (u, v) = (Vec3::X * 2.0, Vec3::NEG_Z * 2.0);
    let mut mesh = Mesh::default();
    mesh.push_grid(-0.5 * (u + v), u, v, Vec3::Y, n);
    mesh
}
