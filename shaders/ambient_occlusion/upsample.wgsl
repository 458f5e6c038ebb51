// The depth-aware upsample of half-resolution SSAO to every target pixel (a joint bilateral
// filter, as Filament's and three.js's SAO do): of the 2×2 SSAO pixels around the pixel, with
// their bilinear weights, only those whose source texel lies on the pixel's own surface count,
// so A is not carried across an outline: within the blur's margin of its tangent plane, with a
// similar normal (the blur's test), and within 5 % of its depth (at an outline seen edge-on the
// tangent plane runs along the view ray, so the surface behind passes the plane test). Where none does (a thin feature seen only at full resolution), the one nearest its
// tangent plane is taken; over no surface at all, A = 1. Composed after shared.wgsl.

@group(0) @binding(0) var<uniform> ao_params: AoParams;
// The pre-pass's normal and depth at the target's size.
@group(0) @binding(1) var normal_depth: texture_2d<f32>;
// The blurred half-resolution A (r), its source texel's depth (g) and normal (ba, octahedral):
// one load per SSAO pixel (a full-size pass's cost is its loads per pixel).
@group(0) @binding(2) var half_ao: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    return fullscreen_position(index);
}

// Whether the SSAO pixel `tap`'s source texel lies on the surface through `p` with normal `n`
// (drawn at linear depth `depth`), and its A.
struct Tap {
    on_surface: bool,
    a: f32,
}

fn tap_at(tap: vec2<i32>, p: vec3<f32>, n: vec3<f32>, depth: f32) -> Tap {
    let seen = textureLoad(half_ao, tap, 0);
    if seen.y <= 0.0 {
        return Tap(false, 1.0);
    }
    let q = view_position(source_centre(tap), seen.y);
    let on_plane = abs(dot(q - p, n)) <= 0.1 * ao_params.radius;
    let same_depth = abs(seen.y - depth) <= 0.05 * depth;
    let similar = dot(from_octahedral(seen.zw), n) >= 0.8;
    return Tap(on_plane && same_depth && similar, seen.x);
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let pixel = vec2<i32>(frag.xy);
    let own = textureLoad(normal_depth, pixel, 0);
    if own.w <= 0.0 {
        return vec4<f32>(1.0);
    }
    let last = vec2<i32>(textureDimensions(half_ao)) - vec2<i32>(1);
    let p = view_position(frag.xy, own.w);
    let n = normalize(own.xyz);
    // SSAO pixel `base` sits at this pixel or before it; `along` is how far towards the next
    // one (0 on it, 1/2 half-way at half resolution).
    // (Float products, not an integer division: llvmpipe does that lane by lane.)
    let in_half = frag.xy / f32(ao_params.step);
    let base = vec2<i32>(in_half);
    let along = floor(fract(in_half) * f32(ao_params.step)) / f32(ao_params.step);
    var sum = 0.0;
    var weight = 0.0;
    for (var j = 0; j < 2; j += 1) {
        for (var i = 0; i < 2; i += 1) {
            let bilinear = select(1.0 - along.x, along.x, i == 1)
                * select(1.0 - along.y, along.y, j == 1);
            if bilinear <= 0.0 {
                continue;
            }
            let tap = tap_at(min(base + vec2<i32>(i, j), last), p, n, own.w);
            if tap.on_surface {
                sum += bilinear * tap.a;
                weight += bilinear;
            }
        }
    }
    if weight > 0.0 {
        return vec4<f32>(sum / weight);
    }
    // None of the four is on this surface (a sliver of it between outlines, narrower than an
    // SSAO pixel): the mean of those on it in the ring around them, or open if none is, rather
    // than another surface's A.
    for (var j = -1; j <= 2; j += 1) {
        for (var i = -1; i <= 2; i += 1) {
            let tap = tap_at(clamp(base + vec2<i32>(i, j), vec2<i32>(0), last), p, n, own.w);
            if tap.on_surface {
                sum += tap.a;
                weight += 1.0;
            }
        }
    }
    return vec4<f32>(select(1.0, sum / weight, weight > 0.0));
}
