// Lit per fragment: the vertex stage passes the world position and normal on, and every
// pixel evaluates the equation, its terms darkened by the pixel's ambient occlusion.
// `Evaluation::PerFragment` in src/shading/evaluation.rs.

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let world = to_world(in.position);
    return lit_per_fragment(world, normal_to_world(in.normal));
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    // Interpolated normals are shorter than 1 between vertices: renormalise per fragment.
    let n = normalize(in.world_normal);
    let terms = light_terms(in.world_position, n);
    if !draw_ambient_occlusion() {
        // AO off (a constant where specialised): A = 1 darkens nothing and the AO view is
        // white, as view_term gives it, so the texture is not read at all.
        return encode_lit(view_term(terms, n));
    }
    let a = ambient_occlusion(in.clip);
    return encode_lit(with_ao_view(view_term(occlude_terms(terms, a), n), a));
}
