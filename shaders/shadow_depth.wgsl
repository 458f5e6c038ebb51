// The shadow maps' depth pass (src/render/shadow/depth_pass.rs): the scene's casting objects
// seen from one map layer. Stored depth is linear (src/scene/light_view.rs): the orthographic
// depth for a directional light, distance / far for spot and point lights, so a bias means
// the same distance at every depth; shadow.wgsl computes the same value to compare with.

struct ShadowLayer {
    view_proj: mat4x4<f32>,
    // xyz: where the view looks from; w: its far distance.
    eye_far: vec4<f32>,
    // SHADOW_ORTHOGRAPHIC or SHADOW_PERSPECTIVE.
    projection: u32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(2) @binding(0) var<uniform> shadow_layer: ShadowLayer;

struct DepthVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_position: vec3<f32>,
}

@vertex
fn vs_main(in: VertexInput) -> DepthVaryings {
    let world = to_world(in.position);
    return DepthVaryings(shadow_layer.view_proj * vec4<f32>(world, 1.0), world);
}

@fragment
fn fs_main(in: DepthVaryings) -> @builtin(frag_depth) f32 {
    if shadow_layer.projection == SHADOW_ORTHOGRAPHIC {
        // Orthographic z is already linear: 0 at near, 1 at far.
        return in.clip.z;
    }
    return clamp(distance(in.world_position, shadow_layer.eye_far.xyz) / shadow_layer.eye_far.w, 0.0, 1.0);
}
