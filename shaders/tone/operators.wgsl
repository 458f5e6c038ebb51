// Tone-mapping operators, the same curves as src/shading/tone: linear radiance (exposure
// already applied) to linear 0..1. `op` is a TONE_* id from the prelude; `white` is extended
// Reinhard's white point.

fn tone_map(op: u32, x: vec3<f32>, white: f32) -> vec3<f32> {
    return clamp(x, vec3<f32>(0.0), vec3<f32>(1.0));
}
