use super::*;

const KERNELS: [PcfKernel; 4] = PcfKernel::ALL;

/// Lookups at many subtexel places, away from the map's edges.
fn places() -> Vec<[f32; 2]> {
    let steps = [0.0, 0.1, 0.25, 0.5, 0.73, 0.999];
    let mut places = Vec::new();
    for &sx in &steps {
        for &sy in &steps {
            places.push([20.0 + sx, 31.0 + sy]);
        }
    }
    places
}

#[test]
fn every_kernel_integrates_a_constant_to_one() {
    for kernel in KERNELS {
        for at in places() {
            let sum: f32 = texel_weights(kernel, at).values().sum();
            assert!((sum - 1.0).abs() < 1e-5, "{kernel:?} at {at:?}: {sum}");
            let lit = visibility(kernel, at, 0.5, 64, |_, _| 1.0);
            let shadowed = visibility(kernel, at, 0.5, 64, |_, _| 0.0);
            assert!(
                (lit - 1.0).abs() < 1e-5 && shadowed == 0.0,
                "{kernel:?} at {at:?}"
            );
        }
    }
}

#[test]
fn the_kernels_reach_as_far_as_they_say() {
    let at = [20.5, 31.5];
    let span = |kernel| {
        let weights = texel_weights(kernel, at);
        let xs: Vec<i32> = weights.keys().map(|k| k[0]).collect();
        (xs.iter().min().copied(), xs.iter().max().copied())
    };
    // Centred on a texel's centre: 1, 3 and 5 texels (Poisson: within 2.5 + 0.5 texels).
    assert_eq!(span(PcfKernel::Hard), (Some(20), Some(20)));
    assert_eq!(span(PcfKernel::Box3), (Some(19), Some(21)));
    assert_eq!(span(PcfKernel::Box5), (Some(18), Some(22)));
    let (lo, hi) = span(PcfKernel::Poisson);
    assert!(lo >= Some(17) && hi <= Some(23), "{lo:?}..{hi:?}");
    // Off centre, 3×3 and 5×5 reach one texel further on the side they move towards.
    let weights = texel_weights(PcfKernel::Box5, [20.75, 31.5]);
    assert!(weights.keys().any(|k| k[0] == 23) && !weights.keys().any(|k| k[0] == 17));
}

/// A straight edge at texel column 16: the texels left of it hold an occluder (stored 0), the
/// rest the receiver's depth (stored 1), looked up with reference 0.5. The visibility at 16 + d
/// is the share of the kernel right of the edge: 1 − CDF(−d) of its f.
#[test]
fn a_straight_edge_gives_each_kernels_analytic_coverage() {
    let stored = |x: u32, _y: u32| if x < 16 { 0.0 } else { 1.0 };
    // (d, V) worked out by hand from f's steps.
    let cases: [(PcfKernel, &[(f32, f32)]); 3] = [
        (PcfKernel::Hard, &[(-0.25, 0.0), (0.0, 1.0), (0.25, 1.0)]),
        (
            // f = (1 2 1)/4 on [−1.5, 1.5).
            PcfKernel::Box3,
            &[
                (-1.5, 0.0),
                (-0.25, 3.0 / 8.0),
                (0.0, 0.5),
                (0.25, 5.0 / 8.0),
                (1.0, 7.0 / 8.0),
                (1.5, 1.0),
            ],
        ),
        (
            // f = (1 3 4 3 1)/12 on [−2.5, 2.5).
            PcfKernel::Box5,
            &[
                (-2.5, 0.0),
                (-1.0, 5.0 / 24.0),
                (0.0, 0.5),
                (0.25, 7.0 / 12.0),
                (2.0, 23.0 / 24.0),
                (2.5, 1.0),
            ],
        ),
    ];
    for (kernel, expected) in cases {
        for &(d, v) in expected {
            let got = visibility(kernel, [16.0 + d, 20.3], 0.5, 64, stored);
            assert!(
                (got - v).abs() < 1e-5,
                "{kernel:?} at d = {d}: {got}, expected {v}"
            );
        }
    }
    // Poisson: each tap is a unit square, so it sees the lit side over clamp(x + ½ − 16, 0, 1)
    // of its width, x its centre's column place.
    for d in [-2.0, -0.6, 0.0, 0.3, 1.7] {
        let expected: f32 = POISSON_DISC
            .iter()
            .map(|o| (16.0 + d + POISSON_RADIUS * o[0] + 0.5 - 16.0).clamp(0.0, 1.0))
            .sum::<f32>()
            / 16.0;
        let got = visibility(PcfKernel::Poisson, [16.0 + d, 20.3], 0.5, 64, stored);
        assert!(
            (got - expected).abs() < 1e-5,
            "Poisson at d = {d}: {got} vs {expected}"
        );
    }
}

/// Castaño's taps per axis for a lookup `s` ∈ [0, 1) texels right of a texel's centre: (the
/// tap's place from that centre in texels, its weight), as shader/shadow.wgsl places them.
fn castano_axis(kernel: PcfKernel, s: f32) -> Vec<(f32, f32)> {
    match kernel {
        PcfKernel::Box3 => vec![
            ((2.0 - s) / (3.0 - 2.0 * s) - 1.0, (3.0 - 2.0 * s) / 4.0),
            (s / (1.0 + 2.0 * s) + 1.0, (1.0 + 2.0 * s) / 4.0),
        ],
        PcfKernel::Box5 => vec![
            (
                (3.0 - 2.0 * s) / (4.0 - 3.0 * s) - 2.0,
                (4.0 - 3.0 * s) / 12.0,
            ),
            ((3.0 + s) / 7.0, 7.0 / 12.0),
            (s / (1.0 + 3.0 * s) + 2.0, (1.0 + 3.0 * s) / 12.0),
        ],
        _ => unreachable!("only 3×3 and 5×5 have Castaño's taps"),
    }
}

/// The bilinear weights a tap at texel-centre place `p` (texel i's centre at i + ½) gives.
fn bilinear(p: f32) -> [(i32, f32); 2] {
    let i = (p - 0.5).floor();
    let frac = p - 0.5 - i;
    [(i as i32, 1.0 - frac), (i as i32 + 1, frac)]
}

/// The derivation the shader relies on: Castaño's bilinear taps weigh each texel what the
/// kernel's integral over it is.
#[test]
fn castanos_bilinear_taps_weigh_each_texel_as_the_kernel_does() {
    for kernel in [PcfKernel::Box3, PcfKernel::Box5] {
        for at in places() {
            let mut taps: BTreeMap<[i32; 2], f32> = BTreeMap::new();
            let axes: Vec<(f32, Vec<(f32, f32)>)> = at
                .iter()
                .map(|&t| {
                    let corner = (t + 0.5).floor();
                    // The centre of the texel left of the nearest corner.
                    (corner - 0.5, castano_axis(kernel, t + 0.5 - corner))
                })
                .collect();
            let ((bx, xs), (by, ys)) = (&axes[0], &axes[1]);
            for &(oy, wy) in ys {
                for &(ox, wx) in xs {
                    for (i, fx) in bilinear(bx + ox) {
                        for (j, fy) in bilinear(by + oy) {
                            *taps.entry([i, j]).or_insert(0.0) += wx * wy * fx * fy;
                        }
                    }
                }
            }
            let kernel_weights = texel_weights(kernel, at);
            for (texel, &w) in &taps {
                let k = kernel_weights.get(texel).copied().unwrap_or(0.0);
                assert!(
                    (w - k).abs() < 1e-5,
                    "{kernel:?} at {at:?}, texel {texel:?}: taps {w}, kernel {k}"
                );
            }
            for (texel, &k) in &kernel_weights {
                assert!(
                    taps.contains_key(texel),
                    "{kernel:?}: {texel:?} ({k}) untapped"
                );
            }
        }
    }
}

#[test]
fn texels_beyond_the_map_are_its_edge() {
    // A 4² map, occluded in column 0 only: a lookup left of the map sees column 0 throughout.
    let stored = |x: u32, _y: u32| if x == 0 { 0.0 } else { 1.0 };
    for kernel in KERNELS {
        assert_eq!(
            visibility(kernel, [-3.0, 2.0], 0.5, 4, stored),
            0.0,
            "{kernel:?}"
        );
        let right = visibility(kernel, [7.0, 2.0], 0.5, 4, stored);
        assert!((right - 1.0).abs() < 1e-5, "{kernel:?}: {right}");
    }
}

#[test]
fn every_kernel_weighs_only_texels_within_its_reach() {
    // The PCF early-out trusts bounds over ±KERNEL_REACH texels about floor(at): a kernel that
    // weighed a texel beyond them could be decided wrongly. Lookups at many subtexel places,
    // the texel's edges and their float neighbours included.
    let reach = KERNEL_REACH as i32;
    let mut places: Vec<f32> = (0..64).map(|k| 10.0 + k as f32 / 64.0).collect();
    places.extend([10.0, f32::from_bits(11.0f32.to_bits() - 1), 10.5, 10.999]);
    for kernel in KERNELS {
        for &x in &places {
            for &y in &places {
                let home = [x.floor() as i32, y.floor() as i32];
                for [i, j] in texel_weights(kernel, [x, y]).into_keys() {
                    assert!(
                        (i - home[0]).abs() <= reach && (j - home[1]).abs() <= reach,
                        "{kernel:?} at ({x}, {y}) weighs texel ({i}, {j}), beyond ±{reach} of {home:?}"
                    );
                }
            }
        }
    }
}

/// `slope_scale`'s derivation, checked on the weights themselves: every texel a kernel weighs
/// has its centre within slope_scale/2 texels of the lookup per axis (hard: ½), and somewhere
/// one comes within 0.02 of that, so the scale is no larger than it needs to be.
#[test]
fn the_slope_scale_covers_every_weighted_texel_centre() {
    let steps: Vec<f32> = (0..100).map(|k| k as f32 / 100.0 + 0.005).collect();
    for kernel in KERNELS {
        let limit = slope_scale(kernel) / 2.0;
        let mut farthest = 0.0f32;
        for &sx in &steps {
            for &sy in &steps {
                let at = [20.0 + sx, 31.0 + sy];
                for [i, j] in texel_weights(kernel, at).into_keys() {
                    let dx = (i as f32 + 0.5 - at[0]).abs();
                    let dy = (j as f32 + 0.5 - at[1]).abs();
                    farthest = farthest.max(dx.max(dy));
                }
            }
        }
        assert!(
            farthest <= limit + 1e-4 && farthest > limit - 0.02,
            "{kernel:?}: texel centres reach {farthest}, the scale allows {limit}"
        );
    }
    assert_eq!(slope_scale(PcfKernel::Hard), 1.0);
}

#[test]
fn the_reference_depth_scales_only_the_slope_term() {
    // θ = 45°: tan θ = 1.
    let cos = std::f32::consts::FRAC_1_SQRT_2;
    let hard = reference_depth(PcfKernel::Hard, 0.002, 0.001, 0.5, cos);
    let box5 = reference_depth(PcfKernel::Box5, 0.002, 0.001, 0.5, cos);
    assert!((hard - (0.5 - 0.003)).abs() < 1e-6, "{hard}");
    assert!((box5 - (0.5 - 0.008)).abs() < 1e-6, "{box5}");
    // Grazing: tan θ stops at 10.
    let grazing = reference_depth(PcfKernel::Box3, 0.0, 0.001, 0.5, 1e-4);
    assert!((grazing - (0.5 - 0.04)).abs() < 1e-6, "{grazing}");
}
