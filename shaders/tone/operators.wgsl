// Tone-mapping operators, the same curves as src/shading/tone (its files say where each comes
// from): linear Rec.709 radiance (exposure already applied) to linear 0..1. `op` is a TONE_* id
// from the prelude; `white` is extended Reinhard's white point. WGSL's mat3x3 constructor takes
// columns, as GLSL's and glam's do.

// Reinhard et al. 2002, eq. 4, per channel.
fn tone_reinhard(x: vec3<f32>, white: f32) -> vec3<f32> {
    return clamp(x * (1.0 + x / (white * white)) / (1.0 + x), vec3<f32>(0.0), vec3<f32>(1.0));
}

// Narkowicz 2015.
fn tone_aces_narkowicz(x: vec3<f32>) -> vec3<f32> {
    let mapped = x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14);
    return clamp(mapped, vec3<f32>(0.0), vec3<f32>(1.0));
}

// Stephen Hill's fit (BakingLab ACES.hlsl): matrices transposed from its HLSL rows.
fn tone_aces_hill(x: vec3<f32>) -> vec3<f32> {
    let input = mat3x3<f32>(
        vec3<f32>(0.59719, 0.07600, 0.02840),
        vec3<f32>(0.35458, 0.90834, 0.13383),
        vec3<f32>(0.04823, 0.01566, 0.83777),
    );
    let output = mat3x3<f32>(
        vec3<f32>(1.60475, -0.10208, -0.00327),
        vec3<f32>(-0.53108, 1.10813, -0.07276),
        vec3<f32>(-0.07367, -0.00605, 1.07602),
    );
    let v = input * x;
    let a = v * (v + 0.0245786) - 0.000090537;
    let b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return clamp(output * (a / b), vec3<f32>(0.0), vec3<f32>(1.0));
}

// AgX as three.js has it, with Filament's punchy look when `punchy`.
fn tone_agx(x: vec3<f32>, punchy: bool) -> vec3<f32> {
    let srgb_to_rec2020 = mat3x3<f32>(
        vec3<f32>(0.6274, 0.0691, 0.0164),
        vec3<f32>(0.3293, 0.9195, 0.0880),
        vec3<f32>(0.0433, 0.0113, 0.8956),
    );
    let rec2020_to_srgb = mat3x3<f32>(
        vec3<f32>(1.6605, -0.1246, -0.0182),
        vec3<f32>(-0.5876, 1.1329, -0.1006),
        vec3<f32>(-0.0728, -0.0083, 1.1187),
    );
    let inset = mat3x3<f32>(
        vec3<f32>(0.856627153315983, 0.137318972929847, 0.11189821299995),
        vec3<f32>(0.0951212405381588, 0.761241990602591, 0.0767994186031903),
        vec3<f32>(0.0482516061458583, 0.101439036467562, 0.811302368396859),
    );
    let outset = mat3x3<f32>(
        vec3<f32>(1.1271005818144368, -0.1413297634984383, -0.14132976349843826),
        vec3<f32>(-0.11060664309660323, 1.157823702216272, -0.11060664309660294),
        vec3<f32>(-0.016493938717834573, -0.016493938717834257, 1.2519364065950405),
    );
    let min_ev = -12.47393;
    let max_ev = 4.026069;
    let v = inset * (srgb_to_rec2020 * x);
    let e = clamp((log2(max(v, vec3<f32>(1e-10))) - min_ev) / (max_ev - min_ev), vec3<f32>(0.0), vec3<f32>(1.0));
    // Wrensch's 6th-order fit of the default-contrast sigmoid.
    let e2 = e * e;
    let e4 = e2 * e2;
    var s = 15.5 * e4 * e2 - 40.14 * e4 * e + 31.96 * e4 - 6.868 * e2 * e + 0.4298 * e2 + 0.1191 * e - 0.00232;
    if punchy {
        let luma = dot(s, vec3<f32>(0.2126, 0.7152, 0.0722));
        // pow of a negative is undefined: the sigmoid dips to -0.0023 at the bottom.
        s = luma + 1.4 * (pow(max(s, vec3<f32>(0.0)), vec3<f32>(1.35)) - luma);
    }
    let linear = pow(max(outset * s, vec3<f32>(0.0)), vec3<f32>(2.2));
    return clamp(rec2020_to_srgb * linear, vec3<f32>(0.0), vec3<f32>(1.0));
}

// Khronos PBR Neutral (KhronosGroup/ToneMapping pbrNeutral.glsl).
fn tone_pbr_neutral(x: vec3<f32>) -> vec3<f32> {
    let start_compression = 0.8 - 0.04;
    let desaturation = 0.15;
    let m = min(x.r, min(x.g, x.b));
    let offset = select(0.04, m - 6.25 * m * m, m < 0.08);
    let c = x - offset;
    let peak = max(c.r, max(c.g, c.b));
    if peak < start_compression {
        return clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    }
    let d = 1.0 - start_compression;
    let new_peak = 1.0 - d * d / (peak + d - start_compression);
    let g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return clamp(mix(c * (new_peak / peak), vec3<f32>(new_peak), g), vec3<f32>(0.0), vec3<f32>(1.0));
}

fn tone_map(op: u32, radiance: vec3<f32>, white: f32) -> vec3<f32> {
    // No operator defines negative input; the CPU's `apply` takes it as 0 too.
    let x = max(radiance, vec3<f32>(0.0));
    switch op {
        case TONE_REINHARD: {
            return tone_reinhard(x, white);
        }
        case TONE_ACES_NARKOWICZ: {
            return tone_aces_narkowicz(x);
        }
        case TONE_ACES_HILL: {
            return tone_aces_hill(x);
        }
        case TONE_AGX: {
            return tone_agx(x, false);
        }
        case TONE_AGX_PUNCHY: {
            return tone_agx(x, true);
        }
        case TONE_PBR_NEUTRAL: {
            return tone_pbr_neutral(x);
        }
        default: {
            // TONE_CLIP
            return min(x, vec3<f32>(1.0));
        }
    }
}
