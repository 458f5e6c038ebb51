// The GGX microfacet lobe of Cook–Torrance: D·G / (4·N·V) · F, so that the light loop's
// specular is D·F·G / (4·(N·L)·(N·V)) · (N·L) · Ls.
// D: GGX / Trowbridge-Reitz; G: Smith, separable, Schlick-GGX factors with k = α/2;
// F: Schlick with F0 = Ks, per channel. `MICROFACET` in src/shading/lobes.rs.

// GGX α: the roughness setting, or sqrt(2/(n+2)) from the shininess (Blinn-Phong ↔ Beckmann).
fn ggx_alpha() -> f32 {
    var alpha = frame.roughness;
    if alpha < 0.0 {
        alpha = sqrt(2.0 / (max(object.shininess, 0.0) + 2.0));
    }
    return clamp(alpha, ROUGHNESS_MIN, ROUGHNESS_MAX);
}

// Zero where the eye or the light is below the surface.
fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let n_dot_v = dot(n, v);
    let n_dot_l = dot(n, l);
    if n_dot_v <= 0.0 || n_dot_l <= 0.0 {
        return vec3<f32>(0.0);
    }
    let h = normalize_or_zero(l + v);
    let n_dot_h = max(dot(n, h), 0.0);
    let alpha = ggx_alpha();
    let a2 = alpha * alpha;
    let t = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    let k = alpha * 0.5;
    // D·G / (4·N·V) with D = α² / (π t²) and G's two factors, over one division instead of
    // four (N·V cancels): divisions are the lobe's dearest operations per fragment on llvmpipe.
    let g_l = n_dot_l * (1.0 - k) + k;
    let g_v = n_dot_v * (1.0 - k) + k;
    let dg = a2 * n_dot_l / (4.0 * PI * t * t * g_l * g_v);
    return dg * schlick_fresnel_h(object.specular.rgb, v, h);
}

// From the environment: the split sum (Karis 2013), the GGX-prefiltered radiance at α in the
// lobe's dominant direction (between R = reflect(−V, N) and N), or the sampled lobe's mean
// radiance where the setting says so, times F0·A + B from the DFG table at (N·V, α). Zero
// where the eye is below the surface. `SplitSumMaps::specular` in src/shading/ibl/split_sum.rs.
fn environment_specular(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let n_dot_v = dot(n, v);
    if n_dot_v <= 0.0 {
        return vec3<f32>(0.0);
    }
    let alpha = ggx_alpha();
    let ab = env_dfg_at(n_dot_v, alpha);
    var mean: vec3<f32>;
    if env_sampled() {
        mean = env_sampled_specular(SAMPLED_GGX, n, v, alpha, 1.0);
    } else {
        mean = env_prefiltered_at(specular_dominant_direction(n, reflect(-v, n), alpha), alpha);
    }
    return mean * (object.specular.rgb * ab.x + vec3<f32>(ab.y));
}
