// Phong's lobe: max(V·R, 0)^n · Ks with R = reflect(−L, N), times (n+2)/(2π) when
// energy-normalised. `PHONG` in src/shading/lobes.rs. V·R is written out as
// 2(N·L)(N·V) − L·V: N·L is the light loop's own, so this costs two dot products per
// fragment instead of `reflect`'s vector and a dot product.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    var scale = 1.0;
    if draw_energy_normalised() {
        scale = (object.shininess + 2.0) / (2.0 * PI);
    }
    return specular_power(2.0 * dot(n, l) * dot(n, v) - dot(l, v), object.shininess) * scale * object.specular.rgb;
}

// From the environment: Phong's own lobe around the mirror direction R = reflect(−V, N), its
// exponent n: Ks · ∫ L max(0, R·ω)^n dω = Ks · M_n(R) · 2π/(n+1), where M_n is the lobe cube's
// normalised average (environment_light.wgsl); normalised, × (n+2)/(2π): Ks · M_n · (n+2)/(n+1).
// Unclipped by the horizon. `SplitSumMaps::specular` in src/shading/ibl/split_sum.rs.
fn environment_specular(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let exponent = max(object.shininess, 0.0);
    if env_sampled() {
        var norm = 1.0;
        if draw_energy_normalised() {
            norm = (exponent + 2.0) / (2.0 * PI);
        }
        return env_sampled_specular(SAMPLED_PHONG, n, v, exponent, norm) * object.specular.rgb;
    }
    var scale = 2.0 * PI / (exponent + 1.0);
    if draw_energy_normalised() {
        scale = (exponent + 2.0) / (exponent + 1.0);
    }
    return env_lobe_at(reflect(-v, n), exponent) * (scale * object.specular.rgb);
}
