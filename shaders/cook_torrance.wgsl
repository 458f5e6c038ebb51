// Cook–Torrance: lighting per fragment; a microfacet highlight
//   specular = D·F·G / (4·(N·L)·(N·V)) · (N·L) · Ls = D·F·G / (4·N·V) · Ls
// D: GGX / Trowbridge-Reitz; G: Smith, separable, Schlick-GGX factors with k = α/2;
// F: Schlick with F0 = Ks, applied per channel by the light loop (`fresnel` = true).
// The diffuse is Phong's, N·L·Kd·Ld. `cook_torrance` in src/shading/cook_torrance.rs.

// GGX α: the roughness setting, or sqrt(2/(n+2)) from the shininess (Blinn-Phong ↔ Beckmann).
fn ggx_alpha() -> f32 {
    var alpha = frame.roughness;
    if alpha < 0.0 {
        alpha = sqrt(2.0 / (max(object.shininess, 0.0) + 2.0));
    }
    return clamp(alpha, 0.02, 1.0);
}

// D·G / (4·N·V); zero where the eye or the light is below the surface.
fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    let n_dot_v = dot(n, v);
    let n_dot_l = dot(n, l);
    if n_dot_v <= 0.0 || n_dot_l <= 0.0 {
        return 0.0;
    }
    let h = normalize_or_zero(l + v);
    let n_dot_h = max(dot(n, h), 0.0);
    let alpha = ggx_alpha();
    let a2 = alpha * alpha;
    let t = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    let d = a2 / (PI * t * t);
    let k = alpha * 0.5;
    let g = n_dot_l / (n_dot_l * (1.0 - k) + k) * (n_dot_v / (n_dot_v * (1.0 - k) + k));
    return d * g / (4.0 * n_dot_v);
}


@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let world = to_world(in.position);
    return lit_per_fragment(world, normal_to_world(in.normal));
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let n = normalize(in.world_normal);
    return encode_lit(view_term(light_terms_with(in.world_position, n, 0u, true), n));
}
