// Lambert: lighting per fragment; ambient and diffuse N·L only, no highlight at all.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return 0.0;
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
