// Lit per vertex (Gouraud): the equation at each vertex, clamped to 0..1 as fixed-function
// OpenGL did (1 on the display's scale: the radiance that shows as white at the exposure,
// frame.vertex_white = 2^-EV, so a light ×k at −log2 k EV draws the same image); the rasteriser blends the colours. A highlight that falls between vertices is
// missed, which is why the 24-vertex cube shows none. Shadows are part of the equation at
// the vertex too (the vertex stage samples the maps), so a shadow edge is as coarse as the
// mesh, which shows why per-vertex shadows look blocky. Ambient occlusion is screen-space, so
// the fragment stage darkens the colour's AO share per pixel. `Evaluation::PerVertex` in
// src/shading/evaluation.rs.

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let world = to_world(in.position);
    let n = normal_to_world(in.normal);
    let terms = light_terms(world, n);
    let colour = clamp(view_term(terms, n), vec3<f32>(0.0), vec3<f32>(frame.vertex_white));
    return lit_per_vertex(world, colour, ao_share(terms, colour));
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
