//! The equirectangular mapping every environment image uses: image coordinates (u, v) in
//! 0..=1 (u to the right, v down) to a unit direction (Y up) and back.
//!
//! θ = v·π is the angle from +Y, φ = 2π·(u − ½) the longitude, and the direction is
//! `(sin θ sin φ, cos θ, −sin θ cos φ)`: the image's centre looks along −Z (where the default
//! camera looks), u = ¾ along +X, its left and right edges along +Z.

use std::f32::consts::{PI, TAU};

use glam::Vec3;

/// The unit direction at image coordinates (u, v).
pub fn equirect_direction(u: f32, v: f32) -> Vec3 {
    let (phi, theta) = ((u - 0.5) * TAU, v * PI);
    let (sin_t, cos_t) = theta.sin_cos();
    let (sin_p, cos_p) = phi.sin_cos();
    Vec3::new(sin_t * sin_p, cos_t, -sin_t * cos_p)
}

/// The image coordinates of a unit direction: u in 0..1 (wrapping), v in 0..=1.
pub fn equirect_uv(d: Vec3) -> (f32, f32) {
    let phi = d.x.atan2(-d.z);
    (phi / TAU + 0.5, d.y.clamp(-1.0, 1.0).acos() / PI)
}

/// The direction through the centre of texel (x, y) of a `width × height` image.
pub fn texel_direction(x: u32, y: u32, width: u32, height: u32) -> Vec3 {
    equirect_direction(
        (x as f32 + 0.5) / width as f32,
        (y as f32 + 0.5) / height as f32,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_axes_are_where_the_mapping_says() {
        let close = |a: Vec3, b: Vec3| (a - b).length() < 1e-6;
        assert!(close(equirect_direction(0.5, 0.5), Vec3::NEG_Z));
        assert!(close(equirect_direction(0.75, 0.5), Vec3::X));
        assert!(close(equirect_direction(0.25, 0.5), Vec3::NEG_X));
        assert!(close(equirect_direction(0.0, 0.5), Vec3::Z));
        assert!(close(equirect_direction(0.3, 0.0), Vec3::Y));
        assert!(close(equirect_direction(0.3, 1.0), Vec3::NEG_Y));
        for (u, v) in [(0.1, 0.2), (0.6, 0.7), (0.9, 0.45), (0.5, 0.99)] {
            let (u2, v2) = equirect_uv(equirect_direction(u, v));
            assert!((u - u2).abs() < 1e-5 && (v - v2).abs() < 1e-5, "{u} {v}");
        }
    }
}
