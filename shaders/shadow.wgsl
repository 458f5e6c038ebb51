// Shadow maps as the lit pass reads them (src/render/shadow/): group 2. After common.wgsl,
// before lighting.wgsl, whose `add_light` scales each light's diffuse and specular (never its
// ambient) by `shadow_visibility`. The bias rule is ShadowSettings' in src/scene/shadows.rs:
// lit ⇔ depth − (constant_bias + slope_bias · pcf_slope_scale(kernel) · min(tan θ, 10)) ≤ stored.

// One active light's part of the maps. 32 bytes, `ShadowLightUniform` in Rust.
struct ShadowLight {
    // xyz: where its views look from; w: their far distance.
    eye_far: vec4<f32>,
    first_layer: u32,
    // 1: casts this frame; 0: V = 1.
    casts: u32,
    // SHADOW_ORTHOGRAPHIC or SHADOW_PERSPECTIVE.
    projection: u32,
    _pad: u32,
}

struct Shadows {
    lights: array<ShadowLight, MAX_LIGHTS>,
    layers: array<mat4x4<f32>, MAX_SHADOW_LAYERS>,
    constant_bias: f32,
    slope_bias: f32,
    // PCF_*.
    kernel: u32,
    // 1: shadow maps are on this frame.
    enabled: u32,
    // One texel in texture coordinates.
    texel_size: f32,
    // 1: shadow_bounds holds each layer's depth bounds; 0: the adapter cannot write them
    // (WebGL2), so every lookup runs its kernel.
    early_out: u32,
    _pad0: u32,
    _pad1: u32,
}

@group(2) @binding(0) var<uniform> shadows: Shadows;
@group(2) @binding(1) var shadow_maps: texture_depth_2d_array;
// Linear: a tap is the bilinear weighting of its 2×2 texels' comparisons. Nearest: one texel's.
@group(2) @binding(2) var shadow_filtered: sampler_comparison;
@group(2) @binding(3) var shadow_nearest: sampler_comparison;
// Per SHADOW_TILE² tile of each layer, the least (r) and greatest (g) stored depth within
// SHADOW_REACH texels of the tile (shadow_bounds.wgsl): the soft kernels' early-out.
@group(2) @binding(4) var shadow_bounds: texture_2d_array<f32>;

// The cube face (+X −X +Y −Y +Z −Z) whose view sees direction d: its longest axis.
// `cube_face` in src/scene/light_view.rs.
fn cube_face(d: vec3<f32>) -> u32 {
    let a = abs(d);
    if a.x >= a.y && a.x >= a.z {
        return select(1u, 0u, d.x >= 0.0);
    }
    if a.y >= a.z {
        return select(3u, 2u, d.y >= 0.0);
    }
    return select(5u, 4u, d.z >= 0.0);
}

// Whether light i's visibility counts: the shadow term view averages over these lights.
fn light_casts(i: u32) -> bool {
    return shadows.enabled != 0u && shadows.lights[i].casts != 0u;
}

// One bilinear comparison tap at `texel` (map coordinates in texels: texel k spans [k, k+1)).
// The Level forms need no derivatives, so they work in non-uniform control flow and in the
// vertex stage (per-vertex models).
fn shadow_tap(texel: vec2<f32>, layer: u32, reference: f32) -> f32 {
    return textureSampleCompareLevel(shadow_maps, shadow_filtered, texel * shadows.texel_size, layer, reference);
}

// The hard kernel: the one texel under uv, compared: a bilinear tap at its centre weighs only
// that texel. Through the linear sampler, not `shadow_nearest`: GLSL (WebGL2) cannot sample one
// texture through two samplers in a shader.
fn shadow_hard(uv: vec2<f32>, layer: u32, reference: f32) -> f32 {
    return shadow_tap(floor(uv / shadows.texel_size) + 0.5, layer, reference);
}

// Castaño's PCF ("Shadow Mapping Summary", 2013; The Witness): the comparisons weighted by a
// 3- or 5-texel-wide kernel, per axis (1 2 1)/4 or (1 3 4 3 1)/12 over unit steps, as 2×2 or
// 3×3 bilinear taps whose places and weights make the four texels of each tap weigh what the
// kernel gives them. `base` is the centre of the texel left of (above) uv's nearest texel
// corner, `s` uv's offset from it in texels, in [0, 1). The CPU reference integrates the kernel
// over each texel instead (src/shading/shadow_filter.rs).
fn shadow_castano3(uv: vec2<f32>, layer: u32, reference: f32) -> f32 {
    let t = uv / shadows.texel_size;
    let corner = floor(t + 0.5);
    let s = t + 0.5 - corner;
    let base = corner - 0.5;
    let w0 = 3.0 - 2.0 * s;
    let w1 = 1.0 + 2.0 * s;
    let o0 = (2.0 - s) / w0 - 1.0;
    let o1 = s / w1 + 1.0;
    var sum = w0.x * w0.y * shadow_tap(base + vec2<f32>(o0.x, o0.y), layer, reference);
    sum += w1.x * w0.y * shadow_tap(base + vec2<f32>(o1.x, o0.y), layer, reference);
    sum += w0.x * w1.y * shadow_tap(base + vec2<f32>(o0.x, o1.y), layer, reference);
    sum += w1.x * w1.y * shadow_tap(base + vec2<f32>(o1.x, o1.y), layer, reference);
    return sum / 16.0;
}

// One row of the 5×5 filter's 3×3 taps: at x offsets `o` with weights `w`, at y offset `y`.
fn shadow_castano5_row(base: vec2<f32>, o: vec3<f32>, w: vec3<f32>, y: f32, layer: u32, reference: f32) -> f32 {
    return w.x * shadow_tap(base + vec2<f32>(o.x, y), layer, reference)
        + w.y * shadow_tap(base + vec2<f32>(o.y, y), layer, reference)
        + w.z * shadow_tap(base + vec2<f32>(o.z, y), layer, reference);
}

fn shadow_castano5(uv: vec2<f32>, layer: u32, reference: f32) -> f32 {
    let t = uv / shadows.texel_size;
    let corner = floor(t + 0.5);
    let s = t + 0.5 - corner;
    let base = corner - 0.5;
    let w0 = 4.0 - 3.0 * s;
    let w2 = 1.0 + 3.0 * s;
    let o0 = (3.0 - 2.0 * s) / w0 - 2.0;
    let o1 = (3.0 + s) / 7.0;
    let o2 = s / w2 + 2.0;
    let ox = vec3<f32>(o0.x, o1.x, o2.x);
    let wx = vec3<f32>(w0.x, 7.0, w2.x);
    var sum = w0.y * shadow_castano5_row(base, ox, wx, o0.y, layer, reference);
    sum += 7.0 * shadow_castano5_row(base, ox, wx, o1.y, layer, reference);
    sum += w2.y * shadow_castano5_row(base, ox, wx, o2.y, layer, reference);
    return sum / 144.0;
}

// 16 points of a Poisson disc of radius 1; scaled to POISSON_RADIUS texels. `POISSON_DISC` in
// src/shading/shadow_filter.rs.
const POISSON_DISC = array<vec2<f32>, 16>(
    vec2<f32>(-0.94201624, -0.39906216), vec2<f32>(0.94558609, -0.76890725),
    vec2<f32>(-0.09418410, -0.92938870), vec2<f32>(0.34495938, 0.29387760),
    vec2<f32>(-0.91588581, 0.45771432), vec2<f32>(-0.81544232, -0.87912464),
    vec2<f32>(-0.38277543, 0.27676845), vec2<f32>(0.97484398, 0.75648379),
    vec2<f32>(0.44323325, -0.97511554), vec2<f32>(0.53742981, -0.47373420),
    vec2<f32>(-0.26496911, -0.41893023), vec2<f32>(0.79197514, 0.19090188),
    vec2<f32>(-0.24188840, 0.99706507), vec2<f32>(-0.81409955, 0.91437590),
    vec2<f32>(0.19984126, 0.78641367), vec2<f32>(0.14383161, -0.14100790),
);
const POISSON_RADIUS: f32 = 2.5;

// The mean of 16 bilinear taps on the disc, written out (on llvmpipe a little faster than the
// loop: docs/performance.md, "Comparison-sampled PCF").
fn shadow_poisson(uv: vec2<f32>, layer: u32, reference: f32) -> f32 {
    let t = uv / shadows.texel_size;
    var sum = 0.0;
    sum += shadow_tap(t + POISSON_DISC[0] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[1] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[2] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[3] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[4] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[5] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[6] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[7] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[8] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[9] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[10] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[11] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[12] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[13] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[14] * POISSON_RADIUS, layer, reference);
    sum += shadow_tap(t + POISSON_DISC[15] * POISSON_RADIUS, layer, reference);
    return sum / 16.0;
}

// How much more slope bias a kernel needs than hard: 1 + 2h for a kernel of half-width h texels,
// whose weighted texels' centres lie up to h + ½ away against hard's ½, so a lit plane passes
// all of them (`slope_scale` in src/shading/shadow_filter.rs, which derives it). 3×3: h = 1.5;
// 5×5: 2.5; Poisson: POISSON_RADIUS × 0.99706507 (its farthest tap per axis) + ½.
fn pcf_slope_scale(kernel: u32) -> f32 {
    switch kernel {
        case PCF_HARD: {
            return 1.0;
        }
        case PCF_BOX3: {
            return 4.0;
        }
        case PCF_BOX5: {
            return 6.0;
        }
        default: {
            return 2.0 + 2.0 * POISSON_RADIUS * 0.99706507;
        }
    }
}

// Light i's visibility V ∈ [0, 1] at p (normal n, unit L towards the light l): 1 where shadows
// are off, the light does not cast or the object does not receive; 0 where N·L ≤ 0 (attached
// shadow); else the kernel's weighting of the biased comparisons. A point outside the light's
// map is lit.
fn shadow_visibility(i: u32, kind: u32, p: vec3<f32>, n: vec3<f32>, l: vec3<f32>) -> f32 {
    if !light_casts(i) || object.receives_shadows == 0u {
        return 1.0;
    }
    let cos_theta = dot(n, l);
    if cos_theta <= 0.0 {
        return 0.0;
    }
    let eye_far = shadows.lights[i].eye_far;
    var layer = shadows.lights[i].first_layer;
    if kind == LIGHT_POINT {
        layer += cube_face(p - eye_far.xyz);
    }
    let clip = shadows.layers[layer] * vec4<f32>(p, 1.0);
    if clip.w <= 0.0 {
        return 1.0;
    }
    let ndc = clip.xyz / clip.w;
    if abs(ndc.x) > 1.0 || abs(ndc.y) > 1.0 {
        return 1.0;
    }
    var depth = ndc.z;
    if kind != LIGHT_DIRECTIONAL {
        depth = distance(p, eye_far.xyz) / eye_far.w;
    }
    let tan_theta = min(sqrt(max(1.0 - cos_theta * cos_theta, 0.0)) / cos_theta, 10.0);
    let slope_bias = shadows.slope_bias * pcf_slope_scale(shadows.kernel);
    let reference = depth - (shadows.constant_bias + slope_bias * tan_theta);
    // Texture rows go down, NDC y goes up.
    let uv = vec2<f32>(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5);
    if shadows.kernel == PCF_HARD {
        return shadow_hard(uv, layer, reference);
    }
    // Every soft kernel weighs only texels within SHADOW_REACH of floor(uv / texel), all inside
    // its tile's bounds: at or below the least depth every comparison passes (V = 1 exactly),
    // above the greatest every one fails (V = 0); only the rest (penumbrae) run the kernel.
    // On llvmpipe the taps then run only for the 8-fragment groups that hold such a fragment:
    // code under a condition false for all of a group's lanes is skipped (docs/performance.md,
    // "PCF early-out").
    let tile = min(vec2<u32>(uv / shadows.texel_size) / SHADOW_TILE, textureDimensions(shadow_bounds) - vec2<u32>(1u));
    var bounds = textureLoad(shadow_bounds, tile, layer, 0).xy;
    if shadows.early_out == 0u {
        // No bounds on this adapter: decide nothing, run every kernel.
        bounds = vec2<f32>(-1.0, 2.0);
    }
    var visibility = select(0.0, 1.0, reference <= bounds.x);
    if reference > bounds.x && reference <= bounds.y {
        switch shadows.kernel {
            case PCF_BOX3: {
                visibility = shadow_castano3(uv, layer, reference);
            }
            case PCF_BOX5: {
                visibility = shadow_castano5(uv, layer, reference);
            }
            default: {
                visibility = shadow_poisson(uv, layer, reference);
            }
        }
    }
    return visibility;
}
