// Light markers: a constant colour (object.ambient), no lighting. Also the unlit baseline.

@vertex
fn vs_main(in: VertexInput) -> @builtin(position) vec4<f32> {
    return to_clip(to_world(in.position));
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    // Linear radiance for the tone pass, which encodes it.
    return vec4<f32>(object.ambient.rgb, 1.0);
}
