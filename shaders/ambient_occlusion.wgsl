// Ambient occlusion in a lit model (group 3; group 2 is the shadows'). The AO factor A comes
// from a screen-space texture made before the scene pass (src/render/ambient_occlusion/), so
// it is read per pixel for every model: per-vertex and per-face models pass the share of their
// colour that AO darkens to the fragment stage (`Varyings.ao_share`). With AO off the texture
// is 1×1 white: A = 1, the darkening is exactly 1 and no pixel changes.
// `AoApplyUniforms` in src/render/ambient_occlusion/uniforms.rs.

struct AoApply {
    intensity: f32,
    // 1: AO darkens all three terms (`applies_to: all`); 0: the ambient term only.
    applies_to_all: u32,
    _pad0: u32,
    _pad1: u32,
}

@group(3) @binding(0) var ao_texture: texture_2d<f32>;
@group(3) @binding(1) var<uniform> ao_apply: AoApply;

// A at this fragment's pixel (clamped, so the 1×1 white texture serves every pixel).
fn ambient_occlusion(frag_coord: vec4<f32>) -> f32 {
    let last = textureDimensions(ao_texture) - vec2<u32>(1u);
    let pixel = min(vec2<u32>(max(frag_coord.xy, vec2<f32>(0.0))), last);
    return textureLoad(ao_texture, pixel, 0).r;
}

// What is drawn for A: 1 − intensity·(1 − A). `AoSettings::darkening` in Rust.
fn ao_darkening(a: f32) -> f32 {
    return 1.0 - ao_apply.intensity * (1.0 - a);
}

// Per fragment: the summed terms with the darkening applied to those it darkens.
fn occlude_terms(terms: Terms, a: f32) -> Terms {
    let d = ao_darkening(a);
    var out = terms;
    out.ambient *= d;
    if ao_apply.applies_to_all != 0u {
        out.diffuse *= d;
        out.specular *= d;
    }
    return out;
}

// Per vertex: the part of `colour` (the vertex's view_term output, after any clamp) that AO
// darkens, so the fragment stage darkens only it.
fn ao_share(terms: Terms, colour: vec3<f32>) -> vec3<f32> {
    let all = ao_apply.applies_to_all != 0u;
    switch draw_term() {
        case TERM_FULL: {
            if all {
                return colour;
            }
            return min(terms.ambient, colour);
        }
        case TERM_AMBIENT: {
            return colour;
        }
        case TERM_DIFFUSE, TERM_SPECULAR: {
            return select(vec3<f32>(0.0), colour, all);
        }
        default: {
            return vec3<f32>(0.0);
        }
    }
}

// Per vertex, in the fragment stage: the interpolated colour with its share darkened.
fn occlude_colour(colour: vec3<f32>, share: vec3<f32>, a: f32) -> vec3<f32> {
    return max(colour - (1.0 - ao_darkening(a)) * share, vec3<f32>(0.0));
}

// The ao term view shows A itself (before intensity); every other view is left as it is.
fn with_ao_view(colour: vec3<f32>, a: f32) -> vec3<f32> {
    if draw_term() == TERM_AO {
        return vec3<f32>(a);
    }
    return colour;
}
