// Toon / cel: lighting per fragment; N·L quantised into frame.toon_bands flat bands (the
// light loop's `diffuse_bands`), and a hard-edged highlight spot: Ks·Ls wherever Phong's lobe
// max(V·R, 0)^n is at least 0.5 (half its peak), nothing elsewhere. `toon` in
// src/shading/toon.rs.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return select(0.0, 1.0, specular_power(dot(v, reflect(-l, n)), object.shininess) >= 0.5);
}


@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let world = to_world(in.position);
    return lit_per_fragment(world, normal_to_world(in.normal));
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let n = normalize(in.world_normal);
    return encode_lit(view_term(light_terms_with(in.world_position, n, frame.toon_bands, false), n));
}
