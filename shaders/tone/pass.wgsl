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
// The scene target: one sample a pixel (no MSAA, or resolved) …
@group(0) @binding(1) var scene_colour: texture_2d<f32>;
// … or its MSAA samples, each mapped and encoded, then averaged: the average the 8-bit
// target's resolve took of the encoded samples before (the `_samples` entry points).
@group(0) @binding(2) var scene_samples: texture_multisampled_2d<f32>;

// output.wgsl's encoding reads this; here it is the uniform, not a pipeline constant.
fn draw_output() -> u32 {
    return tone.output;
}

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(corner * 2.0 - vec2<f32>(1.0), 0.0, 1.0);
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
        let mapped = tone_map(tone.tone_operator, surface * tone.exposure, tone.white_point);
        c = encode_output(mapped).rgb;
    }
    return mix(tone.background, c, min(s.a, 1.0));
}

fn one_sample(at: vec4<f32>, light: bool) -> vec4<f32> {
    return vec4<f32>(shown(textureLoad(scene_colour, vec2<i32>(at.xy), 0), light), 1.0);
}

// Inside a surface every sample holds the same value: it is mapped once (on llvmpipe the
// encoding's pow per sample made the pass cost more than the scene's).
fn each_sample(at: vec4<f32>, light: bool) -> vec4<f32> {
    let p = vec2<i32>(at.xy);
    let n = min(textureNumSamples(scene_samples), 4u);
    var samples: array<vec4<f32>, 4>;
    var same = true;
    for (var i = 0u; i < n; i += 1u) {
        samples[i] = textureLoad(scene_samples, p, i32(i));
        same = same && all(samples[i] == samples[0]);
    }
    if same {
        return vec4<f32>(shown(samples[0], light), 1.0);
    }
    var sum = vec3<f32>(0.0);
    for (var i = 0u; i < n; i += 1u) {
        sum += shown(samples[i], light);
    }
    return vec4<f32>(sum / f32(n), 1.0);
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
