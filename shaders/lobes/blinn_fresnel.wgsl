// Blinn's lobe coloured by Schlick's Fresnel term instead of Ks: max(N·H, 0)^e · F,
// F = F0 + (1 − F0)(1 − V·H)^5 with F0 = Ks, times (e+8)/(8π) when energy-normalised
// (`blinn_power` in lighting.wgsl). `BLINN_FRESNEL` in src/shading/lobes.rs.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return blinn_power(n, l, v) * schlick_fresnel(object.specular.rgb, l, v);
}

// From the environment: Blinn's lobe as in blinn.wgsl, coloured by Schlick's F at the mirror
// direction (H = N there, so V·H = N·V) instead of Ks.
fn environment_specular(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return blinn_environment(n, v) * schlick_fresnel_h(object.specular.rgb, v, n);
}
