// Copies the renderer's offscreen images into the window's frame (egui's render pass), or into
// an offscreen image in tests. Standalone: not combined with common.wgsl. The images hold the
// values to display; when the destination format encodes to sRGB on write, decode first.
//
// Modes: one image; a split view (image A left of the divider, B right of it); or the
// difference |A − B| as a heat map, times a gain.

const MODE_SINGLE: u32 = 0u;
const MODE_SPLIT: u32 = 1u;
const MODE_DIFFERENCE: u32 = 2u;

struct Composite {
    // 1 when the destination format encodes to sRGB on write.
    target_is_srgb: u32,
    mode: u32,
    // Split position, 0..1 across the view.
    divider: f32,
    // Difference view: |A − B| × gain.
    gain: f32,
}

@group(0) @binding(0) var image_a: texture_2d<f32>;
@group(0) @binding(1) var nearest: sampler;
@group(0) @binding(2) var<uniform> settings: Composite;
@group(0) @binding(3) var image_b: texture_2d<f32>;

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

// Black → red → yellow → white as the difference grows.
fn heat(t: f32) -> vec3<f32> {
    let x = clamp(t, 0.0, 1.0) * 3.0;
    return clamp(vec3<f32>(x, x - 1.0, x - 2.0), vec3<f32>(0.0), vec3<f32>(1.0));
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let a = textureSample(image_a, nearest, in.uv).rgb;
    let b = textureSample(image_b, nearest, in.uv).rgb;
    var c = a;
    if settings.mode == MODE_SPLIT && in.uv.x >= settings.divider {
        c = b;
    } else if settings.mode == MODE_DIFFERENCE {
        let d = abs(a - b);
        c = heat(max(d.r, max(d.g, d.b)) * settings.gain);
    }
    if settings.target_is_srgb == 1u {
        return vec4<f32>(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b), 1.0);
    }
    return vec4<f32>(c, 1.0);
}
