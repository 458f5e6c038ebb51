// Blinn's lobe: max(N·H, 0)^e · Ks, e = n·k, H = normalize(L + V), times (e+8)/(8π) when
// energy-normalised (`blinn_power` in lighting.wgsl). `BLINN` in src/shading/lobes.rs.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return blinn_power(n, l, v) * object.specular.rgb;
}
