//! Reinhard, Stark, Shirley and Ferwerda 2002, "Photographic Tone Reproduction for Digital
//! Images", eq. 4: L (1 + L / L_white²) / (1 + L). The paper maps luminance and scales the
//! colour by it; here, as in real-time renderers, it maps each channel (so a bright colour
//! goes to white rather than out of gamut), with L_white the settings' white point.

use glam::Vec3;

/// Extended Reinhard per channel: `white` maps to 1, anything above it clamps.
pub fn extended(x: Vec3, white: f32) -> Vec3 {
    let mapped = x * (Vec3::ONE + x / (white * white)) / (Vec3::ONE + x);
    mapped.clamp(Vec3::ZERO, Vec3::ONE)
}
