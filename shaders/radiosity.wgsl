// The radiosity views (src/render/radiosity_view/): the patch mesh, already in world space,
// with one linear value per vertex. Smooth vertices carry the area-weighted mean of the patches
// around them (Gouraud); the flat buffer repeats each patch's own value at its three corners.

struct PatchVertex {
    @location(0) position: vec3<f32>,
    @location(1) value: vec3<f32>,
}

struct PatchVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) value: vec3<f32>,
}

@vertex
fn vs_main(in: PatchVertex) -> PatchVaryings {
    return PatchVaryings(to_clip(in.position), in.value);
}

// B × exposure, linear like the models' results (the tone pass encodes it per pixel).
@fragment
fn fs_main(in: PatchVaryings) -> @location(0) vec4<f32> {
    return vec4<f32>(in.value * frame.radiosity_exposure, 1.0);
}

// Added on top of a lit pass by blending, in the linear scene target (alpha kept).
@fragment
fn fs_add(in: PatchVaryings) -> @location(0) vec4<f32> {
    return vec4<f32>(max(in.value * frame.radiosity_exposure, vec3<f32>(0.0)), 1.0);
}

// The scene's objects before any solution exists: nothing has been computed, so black.
@vertex
fn vs_object(in: VertexInput) -> @builtin(position) vec4<f32> {
    return to_clip(to_world(in.position));
}

@fragment
fn fs_black() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0, 0.0, 0.0, 1.0);
}
