// Shared by the ambient-occlusion passes (pre-pass, SSAO, blur): their uniforms and the
// view-space geometry. `AoUniforms` in src/render/ambient_occlusion/uniforms.rs.

struct AoParams {
    view: mat4x4<f32>,
    projection: mat4x4<f32>,
    radius: f32,
    samples: u32,
    blur: u32,
    _pad0: u32,
    // xyz: a sample offset in the unit hemisphere around +z (the normal).
    kernel: array<vec4<f32>, 64>,
}

// The view-space point at `pixel` (window coordinates) whose linear depth is `depth`, for
// the symmetric perspective the camera makes: x_ndc = P[0][0]·x / depth.
fn view_position(params: AoParams, size: vec2<f32>, pixel: vec2<f32>, depth: f32) -> vec3<f32> {
    let ndc = vec2<f32>(pixel.x / size.x * 2.0 - 1.0, 1.0 - pixel.y / size.y * 2.0);
    return vec3<f32>(
        ndc.x * depth / params.projection[0][0],
        ndc.y * depth / params.projection[1][1],
        -depth,
    );
}

// One triangle that covers the screen (vertices 0, 1, 2 → (−1,−1), (3,−1), (−1,3)).
fn fullscreen_position(index: u32) -> vec4<f32> {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(uv * 2.0 - vec2<f32>(1.0), 0.0, 1.0);
}
