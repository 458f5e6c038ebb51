//! Khronos PBR Neutral (KhronosGroup/ToneMapping, `PBR_Neutral/pbrNeutral.glsl`, Emmett Lalish
//! 2024): below a peak of 0.76 a colour is kept as authored (less a small black offset), above
//! it the peak compresses towards 1 and the colour desaturates towards it. Linear Rec.709 in
//! and out.

use glam::Vec3;

const START_COMPRESSION: f32 = 0.8 - 0.04;
const DESATURATION: f32 = 0.15;

/// `PBRNeutralToneMapping`, clamped to 0..=1 as the reference's LUT writer clamps (a no-op
/// for non-negative input).
pub fn pbr_neutral(color: Vec3) -> Vec3 {
    let x = color.min_element();
    let offset = if x < 0.08 { x - 6.25 * x * x } else { 0.04 };
    let color = color - Vec3::splat(offset);
    let peak = color.max_element();
    if peak < START_COMPRESSION {
        return color.clamp(Vec3::ZERO, Vec3::ONE);
    }
    let d = 1.0 - START_COMPRESSION;
    let new_peak = 1.0 - d * d / (peak + d - START_COMPRESSION);
    let color = color * (new_peak / peak);
    let g = 1.0 - 1.0 / (DESATURATION * (peak - new_peak) + 1.0);
    color
        .lerp(Vec3::splat(new_peak), g)
        .clamp(Vec3::ZERO, Vec3::ONE)
}
