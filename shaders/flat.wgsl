// Flat: the Phong equation once per triangle, at its centroid with the face normal. Drawn from
// a per-face vertex buffer, so each vertex of a triangle carries the same normal and centroid
// and computes the same colour, so blending it changes nothing.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return phong_lobe(n, l, v);
}


@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let centre = to_world(in.face_center);
    let n = normal_to_world(in.normal);
    let colour = view_term(light_terms(centre, n), n);
    return lit_per_vertex(to_world(in.position), colour);
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    return encode_lit(in.colour);
}
