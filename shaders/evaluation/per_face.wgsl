// Lit once per face (Flat): the equation at the triangle's centroid with the face normal,
// shadows included (a triangle is wholly lit or shadowed by where its centroid is).
// Drawn from a per-face vertex buffer, so each vertex of a triangle carries the same normal
// and centroid and computes the same colour, and blending it changes nothing. Ambient
// occlusion is screen-space, so the fragment stage darkens the colour's AO share per pixel.
// `Evaluation::PerFace` in src/shading/evaluation.rs.

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let centre = to_world(in.face_center);
    let n = normal_to_world(in.normal);
    let terms = light_terms(centre, n);
    let colour = view_term(terms, n);
    return lit_per_vertex(to_world(in.position), colour, ao_share(terms, colour));
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    if !draw_ambient_occlusion() {
        // AO off (a constant where specialised): A = 1 leaves the colour as it is, and its
        // AO view is already white; the fragment stage only passes the colour on.
        return encode_lit(in.colour);
    }
    let a = ambient_occlusion(in.clip);
    return encode_lit(with_ao_view(occlude_colour(in.colour, in.ao_share, a), a));
}
