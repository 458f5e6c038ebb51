//! Where Cook–Torrance's split sum looks the prefiltered chain up: not at R = reflect(−V, N)
//! but at the GGX lobe's dominant direction, between R and N.
//!
//! Why: the prefiltered chain is made assuming N = V = R, a lobe symmetric about R. The true
//! lobe D·G·F·(N·L) leans towards N, the more the rougher it is: the horizon cuts it and
//! N·L and G weigh the directions near N up (the "off-specular peak"). At α = 1 it is nearly a
//! cosine lobe about N. Lagarde and de Rousiers fitted where it points ("Moving Frostbite to
//! PBR", 2014, p. 69, `getSpecularDominantDir`): `lerp(N, R, s·(√s + α))`, s = 1 − α.
//! docs/environments.md gives its measured effect against the Monte Carlo integral (the lobby
//! at α 1: 4.3 → 1.5/255).
//!
//! The shader's copy is `specular_dominant_direction` in shaders/environment_light.wgsl.

use glam::Vec3;

/// How far from N towards R the dominant direction lies at GGX α: 1 at the mirror, 0 at α 1.
pub fn dominant_direction_weight(alpha: f32) -> f32 {
    let smooth = (1.0 - alpha).clamp(0.0, 1.0);
    smooth * (smooth.sqrt() + alpha)
}

/// The unit direction the split sum reads the prefiltered chain at, for unit `n` and `r`.
pub fn specular_dominant_direction(n: Vec3, r: Vec3, alpha: f32) -> Vec3 {
    n.lerp(r, dominant_direction_weight(alpha)).normalize_or(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mirror_reads_at_r_and_the_roughest_lobe_at_n() {
        let n = Vec3::Y;
        let r = Vec3::new(0.8, 0.6, 0.0);
        assert!(specular_dominant_direction(n, r, 0.0).abs_diff_eq(r, 1e-6));
        assert!(specular_dominant_direction(n, r, 1.0).abs_diff_eq(n, 1e-6));
    }

    #[test]
    fn the_weight_is_the_published_fit() {
        // Lagarde & de Rousiers' lerp factor s·(√s + α), s = 1 − α, worked by hand:
        // 0.7 · (0.836660 + 0.3) at α 0.3, 0.4 · (0.632456 + 0.6) at α 0.6,
        // 0.9 · (0.948683 + 0.1) at α 0.1.
        for (alpha, weight) in [(0.3, 0.795662), (0.6, 0.492982), (0.1, 0.943815)] {
            let got = dominant_direction_weight(alpha);
            assert!(
                (got - weight).abs() < 1e-5,
                "α {alpha}: {got}, published {weight}"
            );
        }
        // It falls from R to N as α rises.
        let weights: Vec<f32> = (0..=10)
            .map(|i| dominant_direction_weight(i as f32 / 10.0))
            .collect();
        assert!(weights.windows(2).all(|w| w[1] < w[0]), "{weights:?}");
    }

    #[test]
    fn the_direction_is_unit_and_between_n_and_r() {
        let n = Vec3::new(0.0, 0.0, 1.0);
        let r = Vec3::new(0.0, 0.9, 0.1).normalize();
        for alpha in [0.1, 0.3, 0.6, 0.9] {
            let d = specular_dominant_direction(n, r, alpha);
            assert!((d.length() - 1.0).abs() < 1e-5);
            let (to_n, to_r, whole) = (d.angle_between(n), d.angle_between(r), n.angle_between(r));
            assert!(
                (to_n + to_r - whole).abs() < 1e-4,
                "α {alpha}: off the arc from N to R"
            );
        }
    }
}
