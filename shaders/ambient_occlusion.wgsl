// Ambient occlusion in a lit model (group 3; group 2 is the shadows'). The AO factor A comes
// from a screen-space texture made before the scene pass (src/render/ambient_occlusion/), so
// it is read per pixel for every model: per-vertex and per-face models pass the share of their
// colour that AO darkens to the fragment stage (`Varyings.ao_share`). With AO off the texture
// is 1×1 white: A = 1, the darkening is exactly 1 and no pixel changes.
// At half resolution the texture is SSAO's own half-size result (A and linear depth per
// texel) and this read is its depth-aware upsample, done here rather than in a full-size pass
// of its own (on a software adapter a full-size pass costs about what the lit pass does per
// pixel): the fragment knows its own surface's plane from its position's w (1 / clip w, and
// clip w is the linear view depth) and that w's screen derivatives (1 / depth is linear on the
// screen across a triangle), so each texel's depth is compared with the plane's there.
// `AoApplyUniforms` in src/render/ambient_occlusion/uniforms.rs.

struct AoApply {
    intensity: f32,
    // 1: AO darkens all three terms (`applies_to: all`); 0: the ambient term only.
    applies_to_all: u32,
    // Target pixels per AO texel along each axis: 1 (A per pixel) or 2 (half resolution: A
    // and depth per texel, upsampled here).
    step: u32,
    // How far (along the view ray) from the fragment's plane an AO texel's point still counts
    // as on its surface: 0.1 · radius, the blur's margin.
    plane_margin: f32,
}

@group(3) @binding(0) var ao_texture: texture_2d<f32>;
@group(3) @binding(1) var<uniform> ao_apply: AoApply;

// A at this fragment's pixel (clamped, so the 1×1 white texture serves every pixel).
fn ambient_occlusion(frag_coord: vec4<f32>) -> f32 {
    let size = textureDimensions(ao_texture);
    // Derivatives before any branch, in uniform control flow.
    let w_slope = vec2<f32>(dpdx(frag_coord.w), dpdy(frag_coord.w));
    if ao_apply.step <= 1u || size.x <= 1u {
        let pixel = min(vec2<u32>(max(frag_coord.xy, vec2<f32>(0.0))), size - vec2<u32>(1u));
        return textureLoad(ao_texture, pixel, 0).r;
    }
    return upsampled_ao(frag_coord, w_slope, vec2<f32>(size));
}

// The A and on-surface weight of the 2×2 AO texels whose shared corner is `corner` (in texel
// units), `offset` (target pixels) from the fragment to the corner: a texel counts when its
// depth is within the margin of the fragment's plane at its centre. xyzw in textureGather's
// order: (0, 1), (1, 1), (1, 0), (0, 0), but read by four loads: WebGL2's shading language
// (GLSL ES 3.0) has no gather, and one load gives a texel's A and depth together.
struct Quad {
    a: vec4<f32>,
    on: vec4<f32>,
}

fn ao_quad(corner: vec2<f32>, offset: vec2<f32>, frag_w: f32, w_slope: vec2<f32>, size: vec2<f32>) -> Quad {
    let c = vec2<i32>(corner);
    let last = vec2<i32>(size) - vec2<i32>(1);
    // Clamped to the edge, as a gather's sampler would.
    let t00 = textureLoad(ao_texture, clamp(c - vec2<i32>(1), vec2<i32>(0), last), 0).xy;
    let t10 = textureLoad(ao_texture, clamp(c + vec2<i32>(0, -1), vec2<i32>(0), last), 0).xy;
    let t01 = textureLoad(ao_texture, clamp(c + vec2<i32>(-1, 0), vec2<i32>(0), last), 0).xy;
    let t11 = textureLoad(ao_texture, clamp(c, vec2<i32>(0), last), 0).xy;
    let a = vec4<f32>(t01.x, t11.x, t10.x, t00.x);
    let depth = vec4<f32>(t01.y, t11.y, t10.y, t00.y);
    // Texel centres sit half a texel either side of the corner.
    let h = 0.5 * f32(ao_apply.step);
    let dx = offset.x + vec4<f32>(-h, h, h, -h);
    let dy = offset.y + vec4<f32>(h, h, -h, -h);
    let plane = 1.0 / max(vec4<f32>(frag_w) + w_slope.x * dx + w_slope.y * dy, vec4<f32>(1e-30));
    let seen = select(vec4<f32>(0.0), vec4<f32>(1.0), depth > vec4<f32>(0.0));
    let near = select(vec4<f32>(0.0), vec4<f32>(1.0), abs(depth - plane) <= vec4<f32>(ao_apply.plane_margin));
    return Quad(a, seen * near);
}

// The joint bilateral upsample (Filament's and three.js's SAO do the same): of the 2×2 AO
// texels around the pixel, with their bilinear weights, only those on the pixel's own surface
// count, so A is not carried across an outline. Where none is (a sliver of floor between a
// teapot's spout and body, narrower than an AO texel), the mean of those on it in the 4×4 ring
// around them, else A = 1 rather than another surface's A.
fn upsampled_ao(frag_coord: vec4<f32>, w_slope: vec2<f32>, size: vec2<f32>) -> f32 {
    let step = f32(ao_apply.step);
    // Texel centres sit at step·(i + ½): t is the pixel in texel units from the first centre.
    let t = frag_coord.xy / step - vec2<f32>(0.5);
    let corner = floor(t) + vec2<f32>(1.0);
    let along = t + vec2<f32>(1.0) - corner;
    // From the fragment to the corner the four share, in target pixels.
    let offset = (corner - t - vec2<f32>(0.5)) * step;
    let near = ao_quad(corner, offset, frag_coord.w, w_slope, size);
    let bilinear = vec4<f32>(1.0 - along.x, along.x, along.x, 1.0 - along.x)
        * vec4<f32>(along.y, along.y, 1.0 - along.y, 1.0 - along.y);
    let weight = dot(bilinear, near.on);
    if weight > 0.0 {
        return dot(bilinear * near.on, near.a) / weight;
    }
    var sum = 0.0;
    var count = 0.0;
    // The four 2×2 quads around the near one. A loop with a trip count the compiler cannot
    // see, so it is not unrolled: where every lane found its A above, it ends after one pass.
    let quads = 2u * ao_apply.step;
    for (var k = 0u; k < quads; k += 1u) {
        let side = vec2<f32>(select(-1.0, 1.0, (k & 1u) != 0u), select(-1.0, 1.0, (k & 2u) != 0u));
        let far = ao_quad(corner + side, offset + side * step, frag_coord.w, w_slope, size);
        sum += dot(far.on, far.a);
        count += dot(far.on, vec4<f32>(1.0));
    }
    return select(1.0, sum / count, count > 0.0);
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
    // The environment's diffuse is light from everywhere, as the ambient is: AO always
    // darkens it. Its specular only with `applies_to: all` (specular occlusion).
    out.env_diffuse *= d;
    if ao_apply.applies_to_all != 0u {
        out.diffuse *= d;
        out.specular *= d;
        out.env_specular *= d;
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
            return min(terms.ambient + terms.env_diffuse, colour);
        }
        case TERM_AMBIENT, TERM_ENV_DIFFUSE: {
            return colour;
        }
        case TERM_DIFFUSE, TERM_SPECULAR, TERM_ENV_SPECULAR: {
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
