// Phong: lighting per fragment; specular max(V·R, 0)^n with R = reflect(−L, N).

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return specular_power(dot(v, reflect(-l, n)), object.shininess);
}

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
}

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let world = to_world(in.position);
    return Varyings(to_clip(world), world, normal_to_world(in.normal));
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    // Interpolated normals are shorter than 1 between vertices: renormalise per fragment.
    return encode_output(total(light_terms(in.world_position, normalize(in.world_normal))));
}
