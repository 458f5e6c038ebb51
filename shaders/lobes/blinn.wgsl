// Blinn's lobe: max(N·H, 0)^e · Ks, e = n·k, H = normalize(L + V), times (e+8)/(8π) when
// energy-normalised. `BLINN` in src/shading/lobes.rs.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let h = normalize(l + v);
    let exponent = object.shininess * frame.blinn_factor;
    var scale = 1.0;
    if frame.energy_normalised != 0u {
        scale = (exponent + 8.0) / (8.0 * PI);
    }
    return specular_power(dot(n, h), exponent) * scale * object.specular.rgb;
}
