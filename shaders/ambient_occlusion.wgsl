// Ambient occlusion in a lit model (group 3; group 2 is the shadows'). The AO factor A comes
// from a screen-space texture made before the scene pass (src/render/ambient_occlusion/), so
// it is read per pixel for every model: per-vertex and per-face models pass the share of their
// colour that AO darkens to the fragment stage (`Varyings.ao_share`). With AO off the texture
// is 1×1 white: A = 1, the darkening is exactly 1 and no pixel changes.
// At half resolution the texture is SSAO's own half-size result (A, depth, normal per texel)
// and this read is its depth-aware upsample, done here rather than in a full-size pass of its
// own (on a software adapter a full-size pass costs about what the lit pass does per pixel):
// the fragment has its own depth (1 / w) and, from its derivatives, its surface's normal.
// `AoApplyUniforms` in src/render/ambient_occlusion/uniforms.rs.

struct AoApply {
    intensity: f32,
    // 1: AO darkens all three terms (`applies_to: all`); 0: the ambient term only.
    applies_to_all: u32,
    // Target pixels per AO texel along each axis: 1 (A per pixel) or 2 (half resolution: A,
    // depth, octahedral normal per texel, upsampled here).
    step: u32,
    // How far from a fragment's tangent plane an AO texel's point still counts as on its
    // surface: 0.1 · radius, the blur's margin.
    plane_margin: f32,
    // The view-space ray through target pixel p at depth 1: p · ray.xy + ray.zw (as AoParams).
    ray: vec4<f32>,
}

@group(3) @binding(0) var ao_texture: texture_2d<f32>;
@group(3) @binding(1) var<uniform> ao_apply: AoApply;

// A at this fragment's pixel (clamped, so the 1×1 white texture serves every pixel).
fn ambient_occlusion(frag_coord: vec4<f32>) -> f32 {
    let size = textureDimensions(ao_texture);
    // The view-space point and its surface's normal (towards the camera), from the position
    // builtin alone so every evaluation calls this the same way: w is 1 / clip w, and clip w
    // is the linear view depth for the camera's perspective. Derivatives before any branch,
    // in uniform control flow.
    let depth = 1.0 / frag_coord.w;
    let p = vec3<f32>((frag_coord.xy * ao_apply.ray.xy + ao_apply.ray.zw) * depth, -depth);
    let facet = cross(dpdx(p), dpdy(p));
    if ao_apply.step <= 1u || size.x <= 1u {
        let pixel = min(vec2<u32>(max(frag_coord.xy, vec2<f32>(0.0))), size - vec2<u32>(1u));
        return textureLoad(ao_texture, pixel, 0).r;
    }
    let n = normalize(select(facet, -facet, dot(facet, p) > 0.0));
    return upsampled_ao(frag_coord.xy, p, n, depth, vec2<i32>(size) - vec2<i32>(1));
}

// The normal an AO texel holds (octahedral), as `octahedral` in ambient_occlusion/shared.wgsl
// wrote it.
fn ao_sign_not_zero(v: vec2<f32>) -> vec2<f32> {
    return select(vec2<f32>(-1.0), vec2<f32>(1.0), v >= vec2<f32>(0.0));
}

fn ao_from_octahedral(e: vec2<f32>) -> vec3<f32> {
    let z = 1.0 - abs(e.x) - abs(e.y);
    let xy = select(e, (vec2<f32>(1.0) - abs(e.yx)) * ao_sign_not_zero(e), z < 0.0);
    return normalize(vec3<f32>(xy, z));
}

// Whether AO texel `tap` lies on the surface through `p` with normal `n` (drawn at linear
// depth `depth`): within the blur's margin of its tangent plane, with a similar normal, and
// within 5 % of its depth (at an outline seen edge-on the tangent plane runs along the view
// ray, so the surface behind passes the plane test). x: 1 if so, y: its A.
fn ao_tap(tap: vec2<i32>, p: vec3<f32>, n: vec3<f32>, depth: f32) -> vec2<f32> {
    let seen = textureLoad(ao_texture, tap, 0);
    let centre = (vec2<f32>(tap) + vec2<f32>(0.5)) * f32(ao_apply.step);
    let q = vec3<f32>((centre * ao_apply.ray.xy + ao_apply.ray.zw) * seen.y, -seen.y);
    let on = seen.y > 0.0 && abs(dot(q - p, n)) <= ao_apply.plane_margin
        && abs(seen.y - depth) <= 0.05 * depth && dot(ao_from_octahedral(seen.zw), n) >= 0.8;
    return vec2<f32>(select(0.0, 1.0, on), seen.x);
}

// The joint bilateral upsample (Filament's and three.js's SAO do the same): of the 2×2 AO
// texels around the pixel, with their bilinear weights, only those on the pixel's own surface
// count, so A is not carried across an outline. Where none is (a sliver of floor between a
// teapot's spout and body, narrower than an AO texel), the mean of those on it in the 4×4 ring
// around them, else A = 1 rather than another surface's A.
fn upsampled_ao(pixel: vec2<f32>, p: vec3<f32>, n: vec3<f32>, depth: f32, last: vec2<i32>) -> f32 {
    // Texel centres sit at step·(i + ½): t is the pixel in texel units from the first centre.
    let t = pixel / f32(ao_apply.step) - vec2<f32>(0.5);
    let corner = floor(t);
    let along = t - corner;
    let base = vec2<i32>(corner);
    var sum = 0.0;
    var weight = 0.0;
    for (var j = 0; j < 2; j += 1) {
        for (var i = 0; i < 2; i += 1) {
            let bilinear = select(1.0 - along.x, along.x, i == 1)
                * select(1.0 - along.y, along.y, j == 1);
            let tap = ao_tap(clamp(base + vec2<i32>(i, j), vec2<i32>(0), last), p, n, depth);
            sum += bilinear * tap.x * tap.y;
            weight += bilinear * tap.x;
        }
    }
    if weight > 0.0 {
        return sum / weight;
    }
    for (var j = -1; j <= 2; j += 1) {
        for (var i = -1; i <= 2; i += 1) {
            let tap = ao_tap(clamp(base + vec2<i32>(i, j), vec2<i32>(0), last), p, n, depth);
            sum += tap.x * tap.y;
            weight += tap.x;
        }
    }
    return select(1.0, sum / weight, weight > 0.0);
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
