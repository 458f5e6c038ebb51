// Copies the renderer's offscreen image into the window's frame (egui's render pass). Standalone:
// not combined with common.wgsl. The offscreen image holds the values to display; when the
// window's format is an sRGB one the hardware encodes on write, so decode first.

struct Composite {
    // 1 when the destination format encodes to sRGB on write.
    target_is_srgb: u32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0) var source: texture_2d<f32>;
@group(0) @binding(1) var source_sampler: sampler;
@group(0) @binding(2) var<uniform> settings: Composite;

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

// One triangle that covers the viewport.
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> Varyings {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return Varyings(vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0), uv);
}

fn srgb_to_linear(x: f32) -> f32 {
    if x <= 0.04045 {
        return x / 12.92;
    }
    return pow((x + 0.055) / 1.055, 2.4);
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let c = textureSample(source, source_sampler, in.uv);
    if settings.target_is_srgb == 1u {
        return vec4<f32>(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b), 1.0);
    }
    return vec4<f32>(c.rgb, 1.0);
}
