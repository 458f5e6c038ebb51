//! The normalised cosine-power average of an environment image around a direction, by brute
//! force over every texel:
//!
//! `M_n(R) = Σ L·max(0, R·ω)^n·Ω / Σ max(0, R·ω)^n·Ω` (each texel's centre direction ω and
//! exact solid angle Ω), which tends to `(n+1)/(2π) ∫ L(ω) max(0, R·ω)^n dω`. What the GPU's
//! lobe cube (Phong and Blinn-Phong's environment) approximates.

use glam::{DVec3, Vec3};

use super::equirect::{rotate_y, texel_solid_angle};
use crate::scene::EnvironmentImage;
use crate::scene::environment::texel_direction;

/// The cos^`exponent` lobe's average radiance around unit world direction `r` of `image`
/// turned by `rotation_deg` about +Y (no horizon: the whole lobe, as the lobe cube holds it).
pub fn lobe_average_brute_force(
    image: &EnvironmentImage,
    rotation_deg: f32,
    r: Vec3,
    exponent: f32,
) -> Vec3 {
    let (sum, weight) = lobe_sums(image, rotation_deg, r, exponent);
    (sum / weight.max(f64::MIN_POSITIVE)).as_vec3()
}

/// `(Σ L·w·Ω, Σ w·Ω)` with w = max(0, R·ω)^n: the average's numerator and denominator (the
/// latter tends to 2π/(n+1)).
fn lobe_sums(image: &EnvironmentImage, rotation_deg: f32, r: Vec3, exponent: f32) -> (DVec3, f64) {
    // Turning the environment by θ is turning the direction by −θ in the image's frame.
    let r = rotate_y(r, -rotation_deg).as_dvec3();
    let n = f64::from(exponent);
    let (mut sum, mut weight) = (DVec3::ZERO, 0.0);
    for y in 0..image.height {
        let omega = texel_solid_angle(image.width, image.height, y);
        let (mut row, mut row_weight) = (DVec3::ZERO, 0.0);
        for x in 0..image.width {
            let cos = r.dot(texel_direction(x, y, image.width, image.height).as_dvec3());
            if cos > 0.0 {
                let w = cos.powf(n);
                row += image.texel(x, y).as_dvec3() * w;
                row_weight += w;
            }
        }
        sum += row * omega;
        weight += row_weight * omega;
    }
    (sum, weight)
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;
    use crate::shading::ibl::test_normals;

    /// The lobe cube's exponents (render::environment::lobe_exponent), written out.
    const EXPONENTS: [f32; 7] = [2048.0, 512.0, 128.0, 32.0, 8.0, 2.0, 0.5];

    /// An image whose texel at centre direction ω holds `f(ω)`.
    fn image_of(width: u32, f: impl Fn(Vec3) -> Vec3) -> EnvironmentImage {
        let height = width / 2;
        let texels = (0..height)
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .map(|(x, y)| f(texel_direction(x, y, width, height)))
            .collect();
        EnvironmentImage::new(width, height, texels).expect("a valid image")
    }

    #[test]
    fn a_uniform_environment_averages_to_one_and_the_lobe_integrates_to_its_normalisation() {
        // 2048×1024: the sharpest lobe (σ ≈ 1/√2048 ≈ 1.3°) spans 7 rows' spacing. At a pole
        // the sum over rows is a midpoint rule on θ·e^(−nθ²/2) from θ = 0, off by about
        // (h/σ)²/24: 0.33 % at 1024×512, 0.08 % here.
        let image = image_of(2048, |_| Vec3::ONE);
        for n in EXPONENTS {
            for r in [Vec3::Y, Vec3::new(0.3, -0.5, 0.81).normalize(), Vec3::NEG_Z] {
                let got = lobe_average_brute_force(&image, 30.0, r, n);
                assert!(
                    (got - Vec3::ONE).abs().max_element() < 1e-9,
                    "n {n} at {r}: {got}"
                );
                // The weights sum to ∫ cos^n over the hemisphere = 2π/(n+1), analytically.
                let (_, weight) = lobe_sums(&image, 30.0, r, n);
                let want = 2.0 * PI / (f64::from(n) + 1.0);
                assert!(
                    ((weight - want) / want).abs() < 1e-3,
                    "n {n} at {r}: Σ w Ω = {weight}, 2π/(n+1) = {want}"
                );
            }
        }
    }

    #[test]
    fn a_linear_environment_gives_the_analytic_lobe_average() {
        // L(ω) = 1 + a·ω per channel: ∫ ω cos^n θ over the hemisphere about R is 2π/(n+2)·R, so
        // M_n(R) = 1 + a·R·(n+1)/(n+2).
        let a = [
            Vec3::new(0.5, 0.2, -0.3),
            Vec3::new(-0.1, 0.6, 0.25),
            Vec3::new(0.3, -0.3, 0.7),
        ];
        let image = image_of(1024, |w| {
            Vec3::new(1.0 + a[0].dot(w), 1.0 + a[1].dot(w), 1.0 + a[2].dot(w))
        });
        let mut worst = 0.0f32;
        for n in EXPONENTS {
            for r in test_normals().into_iter().step_by(3) {
                let k = (n + 1.0) / (n + 2.0);
                let want = Vec3::new(
                    1.0 + k * a[0].dot(r),
                    1.0 + k * a[1].dot(r),
                    1.0 + k * a[2].dot(r),
                );
                let got = lobe_average_brute_force(&image, 0.0, r, n);
                let error = ((got - want).abs() / want).max_element();
                worst = worst.max(error);
                assert!(error < 1e-3, "n {n} at {r}: {got} against {want}");
            }
        }
        eprintln!("linear environment: worst {:.4} %", worst * 100.0);
    }

    #[test]
    fn rotation_turns_the_lobe_with_the_environment() {
        let a = Vec3::new(0.6, 0.0, 0.2);
        let image = image_of(256, |w| Vec3::splat(1.0 + a.dot(w)));
        // The environment turned by 90°: what the image shows at e appears at rotate_y(e, 90°).
        let r = Vec3::new(0.4, 0.3, -0.866).normalize();
        let turned = lobe_average_brute_force(&image, 90.0, rotate_y(r, 90.0), 32.0);
        let unturned = lobe_average_brute_force(&image, 0.0, r, 32.0);
        assert!(
            (turned - unturned).abs().max_element() < 1e-5,
            "{turned} {unturned}"
        );
    }
}
