// The false-colour luminance view (`term: luminance`): the exposed light's Rec.709 luminance as
// bands of stops below the display's white, red where the clip operator clips.
// `shading::tone::false_colour` in Rust: the same thresholds and colours.

fn false_colour(exposed: vec3<f32>) -> vec3<f32> {
    let y = dot(exposed, vec3<f32>(0.2126, 0.7152, 0.0722));
    if y >= 1.0 {
        return vec3<f32>(0.95, 0.1, 0.1);
    }
    if y <= 0.0 {
        return vec3<f32>(0.0);
    }
    let stops = log2(y);
    if stops >= -1.0 {
        return vec3<f32>(0.95, 0.9, 0.1);
    }
    if stops >= -2.0 {
        return vec3<f32>(0.1, 0.75, 0.1);
    }
    if stops >= -3.0 {
        return vec3<f32>(0.5, 0.5, 0.5);
    }
    if stops >= -5.0 {
        return vec3<f32>(0.0, 0.7, 0.8);
    }
    if stops >= -8.0 {
        return vec3<f32>(0.1, 0.1, 0.8);
    }
    return vec3<f32>(0.0);
}
