// The tone-mapping pass (src/render/tone/): the last of a frame. Reads the scene target's
// linear radiance, applies the exposure and the operator (operators.wgsl) and the output
// encoding (output.wgsl), and writes the view's 8-bit target. A full-screen triangle.

struct ToneUniforms {
    // A TONE_* id.
    tone_operator: u32,
    // 2^EV, computed on the CPU as the reference computes it.
    exposure: f32,
    white_point: f32,
    // An OUTPUT_* id: what encode_output does.
    output: u32,
    // The background, a display value: written as is, as the scene pass's clear was before.
    background: vec3<f32>,
    _pad: u32,
}

@group(0) @binding(0) var<uniform> tone: ToneUniforms;
// The scene target: one sample a pixel (no MSAA, or resolved), read through a nearest
// sampler at the texel's centre (llvmpipe's sampling path took about half the time of its
// `textureLoad` on Rgba16Float at 1280×720, measured) …
@group(0) @binding(1) var scene_colour: texture_2d<f32>;
@group(0) @binding(3) var nearest: sampler;
// … or its MSAA samples, each mapped and encoded, then averaged: the average the 8-bit
// target's resolve took of the encoded samples before (the `_samples` entry points).
@group(0) @binding(2) var scene_samples: texture_multisampled_2d<f32>;

// Each light pipeline is built for one operator and output (src/render/tone/pipelines.rs puts
// the constants in these two bodies), so a software adapter runs one curve, not a branch per
// operator: SwiftShader, under a browser, took 110 ms a frame over every operator's code.
// The uniforms' copies are what the not-light pipeline and the tests read.
fn operator_id() -> u32 {
    return tone.tone_operator;
}

// output.wgsl's encoding reads this.
fn draw_output() -> u32 {
    return tone.output;
}

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    // At the far plane: without MSAA the pass tests `Greater` against the scene's depth, so
    // only pixels a surface covers run the shader (the background is the pass's clear).
    return vec4<f32>(corner * 2.0 - vec2<f32>(1.0), 1.0, 1.0);
}

// The scene pass clears to alpha 0 and every surface writes alpha 1, so alpha is the share
// of the sample something covers (0 or 1 per sample; resolved, in between at an edge). The
// surfaces' mean radiance is rgb / alpha; it is mapped, then mixed with the background by
// that share.
fn shown(s: vec4<f32>, light: bool) -> vec3<f32> {
    if s.a <= 0.0 {
        return tone.background;
    }
    let surface = s.rgb / s.a;
    var c = clamp(surface, vec3<f32>(0.0), vec3<f32>(1.0));
    if light {
        // A constant in a light pipeline: only one of the two is compiled.
        if operator_id() == TONE_FALSE_COLOUR {
            c = false_colour(surface * tone.exposure);
        } else {
            let mapped = tone_map(operator_id(), surface * tone.exposure, tone.white_point);
            c = encode_output(mapped).rgb;
        }
    }
    return mix(tone.background, c, min(s.a, 1.0));
}

fn one_sample(at: vec4<f32>, light: bool) -> vec4<f32> {
    // `at.xy` is the pixel's centre, so the nearest texel is this pixel's.
    let uv = at.xy / vec2<f32>(textureDimensions(scene_colour));
    return vec4<f32>(shown(textureSampleLevel(scene_colour, nearest, uv, 0.0), light), 1.0);
}

// Inside a surface every sample holds the same value: it is mapped once (on llvmpipe the
// encoding's pow per sample made the pass cost more than the scene's).
fn each_sample(at: vec4<f32>, light: bool) -> vec4<f32> {
    // MSAA is 4× or off (target::Msaa), so four loads, unrolled: a local array indexed in a
    // loop lives in memory on llvmpipe.
    let p = vec2<i32>(at.xy);
    let s0 = textureLoad(scene_samples, p, 0);
    let s1 = textureLoad(scene_samples, p, 1);
    let s2 = textureLoad(scene_samples, p, 2);
    let s3 = textureLoad(scene_samples, p, 3);
    if all(s1 == s0) && all(s2 == s0) && all(s3 == s0) {
        return vec4<f32>(shown(s0, light), 1.0);
    }
    let sum = shown(s0, light) + shown(s1, light) + shown(s2, light) + shown(s3, light);
    return vec4<f32>(sum * 0.25, 1.0);
}

// Light: exposure, the operator, the output encoding.
@fragment
fn fs_main(@builtin(position) at: vec4<f32>) -> @location(0) vec4<f32> {
    return one_sample(at, true);
}

// What is not light (the normals, shadow and AO term views): as is, clamped, never exposed
// or encoded.
@fragment
fn fs_direct(@builtin(position) at: vec4<f32>) -> @location(0) vec4<f32> {
    return one_sample(at, false);
}

@fragment
fn fs_main_samples(@builtin(position) at: vec4<f32>) -> @location(0) vec4<f32> {
    return each_sample(at, true);
}

@fragment
fn fs_direct_samples(@builtin(position) at: vec4<f32>) -> @location(0) vec4<f32> {
    return each_sample(at, false);
}
