// No highlight: a perfectly matte surface. `NONE` in src/shading/lobes.rs.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(0.0);
}

// Nothing from the environment either.
fn environment_specular(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(0.0);
}
