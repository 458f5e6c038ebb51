// The AO pre-pass: each lit object's view-space normal (xyz) and linear view depth (w), and the
// depth alone (for SSAO's samples: a quarter of the bytes, so the samples around a pixel stay
// in the cache), at SSAO's own resolution: drawn straight at half size at half resolution (its
// viewport is half the target's, so pixel i's centre is target position step·(i + ½)), with
// its own depth buffer. Composed after the prelude, common.wgsl (objects, transforms) and
// shared.wgsl. Cleared to 0: w = 0 is "no surface".

@group(2) @binding(0) var<uniform> ao_params: AoParams;

struct PrepassVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) view_position: vec3<f32>,
    @location(1) view_normal: vec3<f32>,
}

struct PrepassTargets {
    @location(0) normal_depth: vec4<f32>,
    @location(1) depth: f32,
}

@vertex
fn vs_main(in: VertexInput) -> PrepassVaryings {
    let world = to_world(in.position);
    let view_position = (ao_params.view * vec4<f32>(world, 1.0)).xyz;
    let view_normal = (ao_params.view * vec4<f32>(normal_to_world(in.normal), 0.0)).xyz;
    return PrepassVaryings(to_clip(world), view_position, view_normal);
}

@fragment
fn fs_main(in: PrepassVaryings) -> PrepassTargets {
    let depth = -in.view_position.z;
    return PrepassTargets(vec4<f32>(normalize(in.view_normal), depth), depth);
}
