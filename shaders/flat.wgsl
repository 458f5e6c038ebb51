// Flat: the Phong equation once per triangle, at its centroid with the face normal. Drawn from
// a per-face vertex buffer, so each vertex of a triangle carries the same normal and centroid
// and computes the same colour; `flat` interpolation passes it through unblended.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return specular_power(dot(v, reflect(-l, n)), object.shininess);
}

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) colour: vec3<f32>,
}

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let centre = to_world(in.face_center);
    let colour = total(light_terms(centre, normal_to_world(in.normal)));
    return Varyings(to_clip(to_world(in.position)), colour);
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    return encode_output(in.colour);
}
