// Shared by the ambient-occlusion passes (pre-pass, SSAO, blur): their uniforms and the
// view-space geometry. All three work at SSAO's own resolution, `step` target pixels to one of
// their pixels along each axis (1: full resolution; 2: half, where the pre-pass is drawn at
// half size), and reconstruct positions at their pixels' centres in target pixels, so both
// resolutions run the same code. `AoUniforms` in src/render/ambient_occlusion/uniforms.rs.

struct AoParams {
    view: mat4x4<f32>,
    projection: mat4x4<f32>,
    radius: f32,
    samples: u32,
    blur: u32,
    // Target pixels per SSAO pixel along each axis: 1 (full resolution) or 2 (half).
    step: u32,
    // The target's size in pixels.
    target_size: vec2<f32>,
    _pad0: u32,
    _pad1: u32,
    // The view-space ray through a target pixel: xy = pixel · ray.xy + ray.zw at depth 1.
    ray: vec4<f32>,
    // xyz: a sample offset in the unit hemisphere around +z (the normal).
    kernel: array<vec4<f32>, 64>,
}

// The view-space point at `pixel` (target window coordinates) whose linear depth is `depth`,
// for the symmetric perspective the camera makes: x_ndc = P[0][0]·x / depth.
fn view_position(pixel: vec2<f32>, depth: f32) -> vec3<f32> {
    return vec3<f32>((pixel * ao_params.ray.xy + ao_params.ray.zw) * depth, -depth);
}

// The centre of an SSAO pixel in target pixels: where the pre-pass drew the depth it holds.
fn source_centre(pixel: vec2<i32>) -> vec2<f32> {
    return (vec2<f32>(pixel) + vec2<f32>(0.5)) * f32(ao_params.step);
}

// One triangle that covers the screen (vertices 0, 1, 2 → (−1,−1), (3,−1), (−1,3)).
fn fullscreen_position(index: u32) -> vec4<f32> {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(uv * 2.0 - vec2<f32>(1.0), 0.0, 1.0);
}
