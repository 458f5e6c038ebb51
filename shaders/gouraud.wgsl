// Gouraud: the Phong equation at each vertex; the rasteriser blends the colours. A highlight
// that falls between vertices is missed, which is why the 24-vertex cube shows none.

fn specular_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    return specular_power(dot(v, reflect(-l, n)), object.shininess);
}

struct Varyings {
    @builtin(position) clip: vec4<f32>,
    // Clamped per vertex, as fixed-function OpenGL clamped vertex colours.
    @location(0) colour: vec3<f32>,
}

@vertex
fn vs_main(in: VertexInput) -> Varyings {
    let world = to_world(in.position);
    let colour = clamp(total(light_terms(world, normal_to_world(in.normal))), vec3<f32>(0.0), vec3<f32>(1.0));
    return Varyings(to_clip(world), colour);
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    return encode_output(in.colour);
}
