// The toon spot: Ks wherever Phong's lobe max(V·R, 0)^n is at least TOON_SPOT_THRESHOLD (half
// its peak), nothing elsewhere. `TOON_SPOT` in src/shading/lobes.rs.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let on = specular_power(dot(v, reflect(-l, n)), object.shininess) >= TOON_SPOT_THRESHOLD;
    return select(vec3<f32>(0.0), object.specular.rgb, on);
}
