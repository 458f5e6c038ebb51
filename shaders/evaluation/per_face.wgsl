// Lit once per face (Flat): the equation at the triangle's centroid with the face normal,
// shadows included (a triangle is wholly lit or shadowed by where its centroid is).
// Drawn from a per-face vertex buffer, so each vertex of a triangle carries the same normal
// and centroid and computes the same colour, and blending it changes nothing.
// `Evaluation::PerFace` in src/shading/evaluation.rs.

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
