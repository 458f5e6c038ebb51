// Blinn-Phong: lighting per fragment; specular max(N·H, 0)^(n·k) with H = normalize(L + V).
// k (frame.blinn_factor) is 4 by default, which matches Phong's highlight size
// (× (e+8)/(8π), e = n·k, when energy-normalised: `blinn_lobe` in common.wgsl).

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return blinn_lobe(n, l, v);
}


@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let world = to_world(in.position);
    return lit_per_fragment(world, normal_to_world(in.normal));
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let n = normalize(in.world_normal);
    return encode_lit(view_term(light_terms(in.world_position, n), n));
}
