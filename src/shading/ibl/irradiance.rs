//! The exact irradiance of an environment image at a normal, by brute force over every
//! texel: `E(n) = Σ L · max(0, n·ω) · Ω` (each texel's centre direction ω and exact solid
//! angle Ω). What SH9 and the GPU's convolved map approximate.

use glam::{DVec3, Vec3};

use super::equirect::{rotate_y, texel_solid_angle};
use crate::scene::EnvironmentImage;
use crate::scene::environment::texel_direction;

/// The irradiance at unit world normal `n` of `image` turned by `rotation_deg` about +Y.
pub fn irradiance_brute_force(image: &EnvironmentImage, rotation_deg: f32, n: Vec3) -> Vec3 {
    // Turning the environment by θ is turning the normal by −θ in the image's frame.
    let n = rotate_y(n, -rotation_deg).as_dvec3();
    let mut sum = DVec3::ZERO;
    for y in 0..image.height {
        let omega = texel_solid_angle(image.width, image.height, y);
        let mut row = DVec3::ZERO;
        for x in 0..image.width {
            let w = texel_direction(x, y, image.width, image.height).as_dvec3();
            let cos = n.dot(w);
            if cos > 0.0 {
                row += image.texel(x, y).as_dvec3() * cos;
            }
        }
        sum += row * omega;
    }
    sum.as_vec3()
}

/// How many [`test_normals`] there are.
pub const TEST_NORMALS: usize = 26;

/// The 26 normals the irradiance checks use: the 6 axes, the 12 edge and the 8 corner
/// directions of a cube, unit length.
pub fn test_normals() -> [Vec3; TEST_NORMALS] {
    let mut normals = [Vec3::ZERO; TEST_NORMALS];
    let mut k = 0;
    for x in -1..=1 {
        for y in -1..=1 {
            for z in -1..=1 {
                if (x, y, z) != (0, 0, 0) {
                    normals[k] = Vec3::new(x as f32, y as f32, z as f32).normalize();
                    k += 1;
                }
            }
        }
    }
    normals
}
