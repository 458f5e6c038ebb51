// Phong: lighting per fragment; specular max(V·R, 0)^n with R = reflect(−L, N)
// (× (n+2)/(2π) when energy-normalised: `phong_lobe` in common.wgsl).

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return phong_lobe(n, l, v);
}


@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let world = to_world(in.position);
    return lit_per_fragment(world, normal_to_world(in.normal));
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    // Interpolated normals are shorter than 1 between vertices: renormalise per fragment.
    let n = normalize(in.world_normal);
    return encode_lit(view_term(light_terms(in.world_position, n), n));
}
