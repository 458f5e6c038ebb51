// The value a pass writes to the 8-bit target. After common.wgsl; calls the draw part's
// `draw_output()`, so a module with this file ends with a draw part (see common.wgsl).

fn linear_to_srgb(x: f32) -> f32 {
    if x <= 0.0031308 {
        return 12.92 * x;
    }
    return 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

// The value written to the 8-bit target: clamped, and sRGB-encoded in linear mode.
fn encode_output(colour: vec3<f32>) -> vec4<f32> {
    let c = clamp(colour, vec3<f32>(0.0), vec3<f32>(1.0));
    if draw_output() == OUTPUT_LINEAR {
        return vec4<f32>(linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b), 1.0);
    }
    return vec4<f32>(c, 1.0);
}

