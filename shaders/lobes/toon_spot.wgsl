// The toon spot: Ks wherever Phong's lobe max(V·R, 0)^n is at least TOON_SPOT_THRESHOLD (half
// its peak), nothing elsewhere. `TOON_SPOT` in src/shading/lobes.rs.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let on = specular_power(dot(v, reflect(-l, n)), object.shininess) >= TOON_SPOT_THRESHOLD;
    return select(vec3<f32>(0.0), object.specular.rgb, on);
}

// From the environment: Ks times the radiance summed over the spot's cone about
// R = reflect(−V, N), where max(V·R_ω, 0)^n ≥ ½: half-angle acos(½^(1/n)), solid angle
// 2π(1 − ½^(1/n)), its radiance taken as the lobe cube's average M_n(R) (not normalised, as
// the spot is not). `SplitSumMaps::specular` in src/shading/ibl/split_sum.rs.
fn environment_specular(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let exponent = max(object.shininess, 1e-3);
    let cone = 2.0 * PI * (1.0 - pow(TOON_SPOT_THRESHOLD, 1.0 / exponent));
    return env_lobe_at(reflect(-v, n), exponent) * (cone * object.specular.rgb);
}
