// Blinn's lobe: max(N·H, 0)^e · Ks, e = n·k, H = normalize(L + V), times (e+8)/(8π) when
// energy-normalised (`blinn_power` in lighting.wgsl). `BLINN` in src/shading/lobes.rs.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return blinn_power(n, l, v) * object.specular.rgb;
}

// From the environment: Blinn's lobe (N·H)^e seen around R = reflect(−V, N) as a Phong lobe
// of exponent e/(4·N·V) (about the mirror direction the half-vector angle is half the
// reflected one in the plane of incidence, the classic e ≈ 4n; across it the lobe narrows by
// N·V, and the round lobe of the same solid angle is taken: `blinn_environment`), times the
// lobe's energy. That is not Phong's: over light directions dω_L = 4(V·H) dω_H, so
// ∫(N·H)^e dω_L ≈ 4·N·V·(e+1)/(e+2) · 2π/(e+1) = 8π·N·V/(e+2) (exact at V = N; the mean of
// V·H over a narrow lobe about N is N·V·E[N·H]): Blinn's highlight dims towards grazing. So
// M_{e/(4·N·V)}(R) · 8π·N·V/(e+2); normalised, × (e+8)/(8π): M · N·V·(e+8)/(e+2).
// `SplitSumMaps::specular` in src/shading/ibl/split_sum.rs.
fn environment_specular(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return blinn_environment(n, v) * object.specular.rgb;
}
