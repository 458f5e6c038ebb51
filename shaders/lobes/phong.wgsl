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
