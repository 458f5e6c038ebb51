//! Irradiance from 9 spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001, "An
//! Efficient Representation for Irradiance Environment Maps"): the radiance is projected onto
//! the real SH basis up to band 2, and the clamped-cosine convolution scales band l by Â_l
//! (π, 2π/3, π/4), so `E(n) = Σ Â_l · L_lm · Y_lm(n)`. Exact for radiance of bands 0–2; a sun or
//! a studio light (high frequencies) rings: see docs/environments.md for how much.

use glam::{DVec3, Vec3};

use super::equirect::{rotate_y, texel_solid_angle};
use crate::scene::EnvironmentImage;
use crate::scene::environment::texel_direction;

/// The real SH basis's normalisation constants (R&H's table).
const C0: f32 = 0.282_095;
const C1: f32 = 0.488_603;
const C2: f32 = 1.092_548;
const C3: f32 = 0.315_392;
const C4: f32 = 0.546_274;

/// The real SH basis up to band 2 at unit direction `d`, in R&H's order:
/// Y00; Y1−1 (y), Y10 (z), Y11 (x); Y2−2 (xy), Y2−1 (yz), Y20 (3z²−1), Y21 (xz), Y22 (x²−y²).
/// The axes are the world's (Y up): which axis is "z" does not matter to the basis's
/// completeness, only that projection and evaluation agree.
pub fn sh9_basis(d: Vec3) -> [f32; 9] {
    let (x, y, z) = (d.x, d.y, d.z);
    [
        C0,
        C1 * y,
        C1 * z,
        C1 * x,
        C2 * x * y,
        C2 * y * z,
        C3 * (3.0 * z * z - 1.0),
        C2 * x * z,
        C4 * (x * x - y * y),
    ]
}

/// The convolution's factor for each coefficient's band: Â0 = π, Â1 = 2π/3, Â2 = π/4.
pub const BAND_FACTORS: [f32; 9] = {
    let (a0, a1, a2) = (
        std::f32::consts::PI,
        2.0 * std::f32::consts::PI / 3.0,
        std::f32::consts::PI / 4.0,
    );
    [a0, a1, a1, a1, a2, a2, a2, a2, a2]
};

/// An environment's radiance projected onto the 9 SH basis functions, per channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sh9 {
    pub coefficients: [Vec3; 9],
}

impl Sh9 {
    /// `L_lm = Σ_texels L · Y_lm(ω) · Ω`, ω the texel centre's direction turned by
    /// `rotation_deg` about +Y, Ω its exact solid angle; summed in f64.
    pub fn project(image: &EnvironmentImage, rotation_deg: f32) -> Self {
        let mut sums = [DVec3::ZERO; 9];
        for y in 0..image.height {
            let omega = texel_solid_angle(image.width, image.height, y);
            for x in 0..image.width {
                let d = rotate_y(
                    texel_direction(x, y, image.width, image.height),
                    rotation_deg,
                );
                let radiance = image.texel(x, y).as_dvec3() * omega;
                for (sum, basis) in sums.iter_mut().zip(sh9_basis(d)) {
                    *sum += radiance * f64::from(basis);
                }
            }
        }
        Self {
            coefficients: sums.map(|s| s.as_vec3()),
        }
    }

    /// The irradiance at unit normal `n`: `Σ Â_l · L_lm · Y_lm(n)`.
    pub fn irradiance(&self, n: Vec3) -> Vec3 {
        let basis = sh9_basis(n);
        (0..9)
            .map(|i| self.coefficients[i] * (BAND_FACTORS[i] * basis[i]))
            .sum()
    }

    /// The radiance the 9 coefficients represent at direction `d` (the band-limited
    /// environment itself, without the convolution).
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        let basis = sh9_basis(d);
        (0..9).map(|i| self.coefficients[i] * basis[i]).sum()
    }
}

#[cfg(test)]
#[path = "sh9_tests.rs"]
mod tests;
