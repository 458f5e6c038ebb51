// Light markers: a constant colour (object.ambient), no lighting. Also the unlit baseline.

// Never called here; the shared lighting code needs a lobe to compile.
fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return 0.0;
}

@vertex
fn vs_main(in: VertexInput) -> @builtin(position) vec4<f32> {
    return to_clip(to_world(in.position));
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return encode_output(object.ambient.rgb);
}
