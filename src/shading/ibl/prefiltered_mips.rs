//! Where the prefiltered GGX chain keeps each roughness: mip m of a chain whose last mip is
//! `last` holds the lobe of α = (m / last)², so the mip is linear in √α (Filament's spacing,
//! its "perceptual roughness").
//!
//! Why not α = m / last: a lookup between two mips blends their images, which stands for the
//! lobe in between only where the two lobes are of similar width. Spaced linearly in α, the
//! first step goes from the mirror (mip 0, no lobe) to α = 0.2, so α = 0.1 drew half a sharp
//! mirror image and half a wide halo (docs/environments.md: 2–3.5/255 of its error against the
//! Monte Carlo integral on the studio). Spaced in √α, mip 1 is α = 0.04, and the steps widen
//! where a lobe's image changes least with α.
//!
//! The GPU's lookup (`env_prefiltered_at` in shaders/environment_light.wgsl) and its
//! preparation (`MapSizes::mip_alpha`), the sky's blur and the CPU's evaluation of the same
//! approximation all go through these two functions or their WGSL copy.

/// The GGX α that mip `mip` of a chain of `last + 1` mips is prefiltered at: (mip / last)².
pub fn prefiltered_mip_alpha(mip: u32, last: u32) -> f32 {
    let t = mip as f32 / last.max(1) as f32;
    t * t
}

/// The (fractional) mip that holds α, clamped to the chain: √α · last. A fractional mip blends
/// the two around it, as the GPU's trilinear lookup.
pub fn prefiltered_alpha_mip(alpha: f32, last: u32) -> f32 {
    alpha.clamp(0.0, 1.0).sqrt() * last as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_six_mips_hold_the_squares_of_fifths_and_the_lookup_inverts_them() {
        let alphas: Vec<f32> = (0..6).map(|m| prefiltered_mip_alpha(m, 5)).collect();
        let expected = [0.0, 0.04, 0.16, 0.36, 0.64, 1.0];
        for (got, want) in alphas.iter().zip(expected) {
            assert!((got - want).abs() < 1e-6, "{alphas:?}");
        }
        for m in 0..6 {
            let back = prefiltered_alpha_mip(prefiltered_mip_alpha(m, 5), 5);
            assert!(
                (back - m as f32).abs() < 1e-5,
                "mip {m} came back as {back}"
            );
        }
        // α 0.1, the sharpest example sphere, lies between α 0.04 and 0.16, not between the
        // mirror and α 0.2.
        let mip = prefiltered_alpha_mip(0.1, 5);
        assert!(mip > 1.0 && mip < 2.0, "{mip}");
        assert_eq!(prefiltered_alpha_mip(2.0, 5), 5.0);
        assert_eq!(prefiltered_alpha_mip(-1.0, 5), 0.0);
    }
}
