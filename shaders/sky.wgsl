// The environment as the background (src/render/environment_light/sky.rs): a triangle over
// the whole view at the far plane, drawn in the scene pass after the objects with the depth
// test LessEqual, so only pixels no object covers run it. Each pixel looks along its view ray
// into the environment: the source cube at mip 0 (sharp), or the GGX-prefiltered chain at the
// blur's α. Linear radiance, times the intensity, turned as the lighting is.

struct Sky {
    inverse_view_proj: mat4x4<f32>,
    camera_position: vec4<f32>,
    // x, y: cos and sin of the rotation about +Y; z: the intensity; w: the prefiltered mip.
    turn: vec4<f32>,
    // x: 1 to read the sharp source cube, 0 the prefiltered chain; y, z, w: unused.
    sharp: vec4<f32>,
}

@group(0) @binding(0) var<uniform> sky: Sky;
@group(0) @binding(1) var sky_source: texture_cube<f32>;
@group(0) @binding(2) var sky_prefiltered: texture_cube<f32>;
@group(0) @binding(3) var sky_sampler: sampler;

struct SkyVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) ndc: vec2<f32>,
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> SkyVaryings {
    let xy = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u)) * 2.0 - vec2<f32>(1.0);
    return SkyVaryings(vec4<f32>(xy, 1.0, 1.0), xy);
}

@fragment
fn fs_main(in: SkyVaryings) -> @location(0) vec4<f32> {
    let far = sky.inverse_view_proj * vec4<f32>(in.ndc, 1.0, 1.0);
    let d = normalize(far.xyz / far.w - sky.camera_position.xyz);
    let c = sky.turn.x;
    let s = sky.turn.y;
    let turned = vec3<f32>(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
    var radiance: vec3<f32>;
    if sky.sharp.x > 0.5 {
        radiance = textureSampleLevel(sky_source, sky_sampler, turned, 0.0).rgb;
    } else {
        radiance = textureSampleLevel(sky_prefiltered, sky_sampler, turned, sky.turn.w).rgb;
    }
    return vec4<f32>(radiance * sky.turn.z, 1.0);
}
