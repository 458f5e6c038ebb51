// The hemicube pass (Cohen & Greenberg 1985): every patch's triangles drawn from the shooter
// into one face, writing patch id + 1 where a receiver's front is seen. A back face writes 0
// ("nothing") but still hides what lies behind it; the shooter's own fragments are discarded.

struct HemicubeFace {
    view_proj: mat4x4<f32>,
    shooter: u32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0) var<uniform> face: HemicubeFace;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) patch_id: u32,
}

@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) patch_id: u32) -> VertexOut {
    var out: VertexOut;
    out.clip = face.view_proj * vec4<f32>(position, 1.0);
    out.patch_id = patch_id;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) u32 {
    if in.patch_id == face.shooter {
        discard;
    }
    // Triangles are counter-clockwise seen from their patch's normal side: the side that
    // receives.
    return select(0u, in.patch_id + 1u, front);
}
