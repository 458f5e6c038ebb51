// Half-resolution SSAO's guide: every second texel of the pre-pass's normal and depth along each
// axis (the first of each 2×2 block, not a mean: a mean across an outline is a point on no
// surface), as normal and depth for SSAO, the blur and the upsample, and as depth alone for
// SSAO's samples (a quarter of the bytes, so the samples around a pixel stay in the cache).
// Composed after shared.wgsl.

@group(0) @binding(0) var<uniform> ao_params: AoParams;
@group(0) @binding(1) var normal_depth: texture_2d<f32>;

struct Guide {
    @location(0) normal_depth: vec4<f32>,
    @location(1) depth: f32,
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    return fullscreen_position(index);
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> Guide {
    let texel = textureLoad(normal_depth, vec2<i32>(frag.xy) * i32(ao_params.step), 0);
    return Guide(texel, texel.w);
}
