//! Each operator against its own published reference at fixed inputs. The expected values were
//! produced outside this crate, by running the references (not this code) under node 20 in a
//! throwaway script, in f64, printed to 9 digits:
//!
//! - Narkowicz: the `ACESFilm` HLSL of knarkowicz.wordpress.com/2016/01/06, transcribed;
//! - Hill: `ACESFitted` of TheRealMJP/BakingLab `BakingLab/ACES.hlsl` (HLSL `mul(M, v)` with
//!   the rows as written), transcribed;
//! - AgX: three.js `src/renderers/shaders/ShaderChunk/tonemapping_pars_fragment.glsl.js`,
//!   `AgXToneMapping` with exposure 1 (GLSL `mat3(a, b, c)` has columns a, b, c), transcribed;
//! - AgX punchy: the same with google/filament `ToneMapper.cpp`'s `agxLook` (PUNCHY) between
//!   the sigmoid and the outset, `pow` taken of max(s, 0) (see `agx.rs`);
//! - PBR Neutral: the `pbrNeutral` function cut verbatim out of KhronosGroup/ToneMapping
//!   `PBR_Neutral/lut-writer.mjs` (the JS that writes the reference LUT) and called;
//! - Reinhard: exact fractions of the paper's equation 4, worked by hand.
//!
//! The tolerance, 1e-4, is f32 against f64 through a log2 and a 2.2 power, with margin.

use glam::Vec3;

use super::{apply, exposure_scale, grey_curve, tone_map};
use crate::scene::{ToneOperator, ToneSettings, WHITE_POINT_RANGE};

const TOLERANCE: f32 = 1e-4;

fn check(operator: ToneOperator, table: &[([f64; 3], [f64; 3])]) {
    for (input, expected) in table {
        let x = Vec3::new(input[0] as f32, input[1] as f32, input[2] as f32);
        let want = Vec3::new(expected[0] as f32, expected[1] as f32, expected[2] as f32);
        let got = apply(operator, x, 4.0);
        assert!(
            (got - want).abs().max_element() <= TOLERANCE,
            "{operator:?} at {x}: {got}, the reference gives {want}"
        );
    }
}

#[test]
fn narkowicz_matches_the_published_curve() {
    check(ToneOperator::AcesNarkowicz, &NARKOWICZ);
}

#[test]
fn hill_matches_bakinglab_aces_hlsl() {
    check(ToneOperator::AcesHill, &HILL);
}

#[test]
fn agx_matches_three_js() {
    check(ToneOperator::Agx, &AGX);
}

#[test]
fn agx_punchy_matches_three_js_with_filaments_look() {
    check(ToneOperator::AgxPunchy, &AGX_PUNCHY);
}

#[test]
fn pbr_neutral_matches_the_khronos_lut_writer() {
    check(ToneOperator::PbrNeutral, &PBR_NEUTRAL);
}

#[test]
fn reinhard_extended_matches_the_papers_equation() {
    // L (1 + L / W²) / (1 + L): at W = 4, L = 1 gives 17/32, L = 3 gives 57/64, L = W gives 1.
    let cases = [
        (1.0, 4.0, 17.0 / 32.0),
        (3.0, 4.0, 57.0 / 64.0),
        (4.0, 4.0, 1.0),
    ];
    // At W = 2, L = 1 gives 5/8; above the white point it clamps.
    let more = [(1.0, 2.0, 5.0 / 8.0), (9.0, 2.0, 1.0), (0.0, 2.0, 0.0)];
    for (l, white, want) in cases.into_iter().chain(more) {
        let got = apply(ToneOperator::Reinhard, Vec3::splat(l), white);
        assert!(
            (got - Vec3::splat(want)).abs().max_element() <= 1e-6,
            "Reinhard at L = {l}, W = {white}: {got}, expected {want}"
        );
    }
}

#[test]
fn each_stop_of_exposure_doubles_linear_radiance() {
    // Clip below 1 shows the scale itself: every stop doubles, every stop down halves.
    let mut settings = ToneSettings::default();
    let radiance = Vec3::new(0.01, 0.02, 0.03);
    for ev in -4..=4 {
        settings.exposure_ev = ev as f32;
        let got = tone_map(&settings, radiance);
        let want = radiance * 2f32.powi(ev);
        assert!(
            (got - want).abs().max_element() <= 1e-7,
            "{ev} EV: {got}, expected {want}"
        );
    }
    assert_eq!(exposure_scale(1.0), 2.0);
    assert_eq!(exposure_scale(-3.0), 0.125);
    // And every operator sees the exposed radiance: a stop up equals twice the input.
    for operator in ToneOperator::ALL {
        let settings = ToneSettings {
            operator,
            exposure_ev: 1.0,
            white_point: 4.0,
        };
        let x = Vec3::new(0.3, 0.6, 0.9);
        assert_eq!(
            tone_map(&settings, x),
            apply(operator, 2.0 * x, 4.0),
            "{operator:?}"
        );
    }
}

#[test]
fn every_operator_is_monotonic_maps_black_to_black_and_stays_in_range() {
    // 2.1e-7: AgX punchy's black (its look lifts the sigmoid's −0.0023 dip; see agx.rs).
    const BLACK: f32 = 3e-7;
    let tints = [
        Vec3::ONE,
        Vec3::new(1.0, 0.5, 0.1),
        Vec3::new(0.05, 0.2, 1.0),
        Vec3::new(0.9, 0.1, 0.6),
    ];
    for operator in ToneOperator::ALL {
        for white in [*WHITE_POINT_RANGE.start(), 4.0, *WHITE_POINT_RANGE.end()] {
            let black = apply(operator, Vec3::ZERO, white);
            assert!(
                black.max_element() <= BLACK && black.min_element() >= 0.0,
                "{operator:?} maps 0 to {black}"
            );
            for tint in tints {
                let mut last = Vec3::ZERO;
                // −20 .. +12 stops around 1, in eighths of a stop.
                for step in -160..=96 {
                    let x = tint * (step as f32 / 8.0).exp2();
                    let y = apply(operator, x, white);
                    assert!(
                        y.min_element() >= 0.0 && y.max_element() <= 1.0,
                        "{operator:?} at {x}: {y} leaves 0..=1"
                    );
                    if tint == Vec3::ONE {
                        // The tone curve itself never falls (AgX punchy's black excepted,
                        // by its 2e-7).
                        assert!(
                            y.cmpge(last - Vec3::splat(BLACK)).all(),
                            "{operator:?} falls at {x}: {y} after {last}"
                        );
                    }
                    last = y;
                }
            }
        }
        assert!(
            grey_curve(operator, 1e4, 4.0) > 0.98,
            "{operator:?} reaches white"
        );
    }
}

const NARKOWICZ: [([f64; 3], [f64; 3]); 11] = [
    (
        [0.00000000, 0.00000000, 0.00000000],
        [0.00000000, 0.00000000, 0.00000000],
    ),
    (
        [0.0100000000, 0.0100000000, 0.0100000000],
        [0.00377027979, 0.00377027979, 0.00377027979],
    ),
    (
        [0.180000000, 0.180000000, 0.180000000],
        [0.266898920, 0.266898920, 0.266898920],
    ),
    (
        [0.500000000, 0.500000000, 0.500000000],
        [0.616306954, 0.616306954, 0.616306954],
    ),
    (
        [1.00000000, 1.00000000, 1.00000000],
        [0.803797468, 0.803797468, 0.803797468],
    ),
    (
        [2.00000000, 2.00000000, 2.00000000],
        [0.914855072, 0.914855072, 0.914855072],
    ),
    (
        [4.00000000, 4.00000000, 4.00000000],
        [0.973417110, 0.973417110, 0.973417110],
    ),
    (
        [16.0000000, 16.0000000, 16.0000000],
        [1.00000000, 1.00000000, 1.00000000],
    ),
    (
        [1.00000000, 0.500000000, 0.100000000],
        [0.803797468, 0.616306954, 0.125839678],
    ),
    (
        [0.0500000000, 0.200000000, 2.50000000],
        [0.0442830699, 0.299549550, 0.938104449],
    ),
    (
        [8.00000000, 1.00000000, 0.250000000],
        [1.00000000, 0.803797468, 0.374110953],
    ),
];
const HILL: [([f64; 3], [f64; 3]); 11] = [
    (
        [0.00000000, 0.00000000, 0.00000000],
        [0.00000000, 0.00000000, 0.00000000],
    ),
    (
        [0.0100000000, 0.0100000000, 0.0100000000],
        [0.00105253464, 0.00105253464, 0.00105252412],
    ),
    (
        [0.180000000, 0.180000000, 0.180000000],
        [0.105591247, 0.105591247, 0.105590191],
    ),
    (
        [0.500000000, 0.500000000, 0.500000000],
        [0.374308314, 0.374308314, 0.374304571],
    ),
    (
        [1.00000000, 1.00000000, 1.00000000],
        [0.619115427, 0.619115427, 0.619109236],
    ),
    (
        [2.00000000, 2.00000000, 2.00000000],
        [0.803561783, 0.803561783, 0.803553747],
    ),
    (
        [4.00000000, 4.00000000, 4.00000000],
        [0.909013768, 0.909013768, 0.909004678],
    ),
    (
        [16.0000000, 16.0000000, 16.0000000],
        [0.989935310, 0.989935310, 0.989925411],
    ),
    (
        [1.00000000, 0.500000000, 0.100000000],
        [0.638870682, 0.383867046, 0.0822000536],
    ),
    (
        [0.0500000000, 0.200000000, 2.50000000],
        [0.0910683056, 0.141411594, 0.866377501],
    ),
    (
        [8.00000000, 1.00000000, 0.250000000],
        [1.00000000, 0.723188351, 0.396549746],
    ),
];
const AGX: [([f64; 3], [f64; 3]); 11] = [
    (
        [0.00000000, 0.00000000, 0.00000000],
        [0.00000000, 0.00000000, 0.00000000],
    ),
    (
        [0.0100000000, 0.0100000000, 0.0100000000],
        [0.00599623969, 0.00599414242, 0.00599464483],
    ),
    (
        [0.180000000, 0.180000000, 0.180000000],
        [0.214548629, 0.214502356, 0.214499165],
    ),
    (
        [0.500000000, 0.500000000, 0.500000000],
        [0.425196517, 0.425120130, 0.425102537],
    ),
    (
        [1.00000000, 1.00000000, 1.00000000],
        [0.590229442, 0.590136120, 0.590102344],
    ),
    (
        [2.00000000, 2.00000000, 2.00000000],
        [0.743395378, 0.743292057, 0.743239054],
    ),
    (
        [4.00000000, 4.00000000, 4.00000000],
        [0.861016360, 0.860910236, 0.860838881],
    ),
    (
        [16.0000000, 16.0000000, 16.0000000],
        [0.995212115, 0.995098495, 0.995009365],
    ),
    (
        [1.00000000, 0.500000000, 0.100000000],
        [0.614156552, 0.419010486, 0.208579302],
    ),
    (
        [0.0500000000, 0.200000000, 2.50000000],
        [0.210978133, 0.398766494, 0.907735175],
    ),
    (
        [8.00000000, 1.00000000, 0.250000000],
        [1.00000000, 0.693148762, 0.537146135],
    ),
];
const AGX_PUNCHY: [([f64; 3], [f64; 3]); 11] = [
    (
        [0.00000000, 0.00000000, 0.00000000],
        [2.13132154e-7, 2.13110843e-7, 2.13089532e-7],
    ),
    (
        [0.0100000000, 0.0100000000, 0.0100000000],
        [0.000215106202, 0.000214880547, 0.000215009246],
    ),
    (
        [0.180000000, 0.180000000, 0.180000000],
        [0.0966399145, 0.0966064857, 0.0966143090],
    ),
    (
        [0.500000000, 0.500000000, 0.500000000],
        [0.276181918, 0.276110150, 0.276115021],
    ),
    (
        [1.00000000, 1.00000000, 1.00000000],
        [0.453758891, 0.453661868, 0.453654501],
    ),
    (
        [2.00000000, 2.00000000, 2.00000000],
        [0.641931038, 0.641818609, 0.641789918],
    ),
    (
        [4.00000000, 4.00000000, 4.00000000],
        [0.799824472, 0.799708988, 0.799655141],
    ),
    (
        [16.0000000, 16.0000000, 16.0000000],
        [0.992829457, 0.992703574, 0.992623880],
    ),
    (
        [1.00000000, 0.500000000, 0.100000000],
        [0.530797709, 0.261151458, 0.0403142357],
    ),
    (
        [0.0500000000, 0.200000000, 2.50000000],
        [0.0191580241, 0.249776632, 1.00000000],
    ),
    (
        [8.00000000, 1.00000000, 0.250000000],
        [1.00000000, 0.552203284, 0.323503730],
    ),
];
const PBR_NEUTRAL: [([f64; 3], [f64; 3]); 11] = [
    (
        [0.00000000, 0.00000000, 0.00000000],
        [0.00000000, 0.00000000, 0.00000000],
    ),
    (
        [0.0100000000, 0.0100000000, 0.0100000000],
        [0.000625000000, 0.000625000000, 0.000625000000],
    ),
    (
        [0.180000000, 0.180000000, 0.180000000],
        [0.140000000, 0.140000000, 0.140000000],
    ),
    (
        [0.500000000, 0.500000000, 0.500000000],
        [0.460000000, 0.460000000, 0.460000000],
    ),
    (
        [1.00000000, 1.00000000, 1.00000000],
        [0.869090909, 0.869090909, 0.869090909],
    ),
    (
        [2.00000000, 2.00000000, 2.00000000],
        [0.960000000, 0.960000000, 0.960000000],
    ),
    (
        [4.00000000, 4.00000000, 4.00000000],
        [0.983255814, 0.983255814, 0.983255814],
    ),
    (
        [16.0000000, 16.0000000, 16.0000000],
        [0.996269430, 0.996269430, 0.996269430],
    ),
    (
        [1.00000000, 0.500000000, 0.100000000],
        [0.869090909, 0.422528876, 0.0652792499],
    ),
    (
        [0.0500000000, 0.200000000, 2.50000000],
        [0.182795825, 0.231016190, 0.970395117],
    ),
    (
        [8.00000000, 1.00000000, 0.250000000],
        [0.992258065, 0.565597950, 0.519884366],
    ),
];
