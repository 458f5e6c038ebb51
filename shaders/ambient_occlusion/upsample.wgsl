// The depth-aware upsample of half-resolution SSAO to every target pixel (a joint bilateral
// filter, as Filament's and three.js's SAO do): of the 2×2 SSAO pixels around the pixel, with
// their bilinear weights, only those whose source texel lies on the pixel's own surface (within
// the blur's margin of its tangent plane) count, so A is not carried across an outline. Where none does (a thin feature seen only at full resolution), the one nearest its
// tangent plane is taken; over no surface at all, A = 1. Composed after shared.wgsl.

@group(0) @binding(0) var<uniform> ao_params: AoParams;
// The pre-pass's normal and depth at the target's size.
@group(0) @binding(1) var normal_depth: texture_2d<f32>;
// The blurred half-resolution A (r) and its source texel's depth (g): one load per SSAO pixel
// (a full-size pass's cost is its loads per pixel).
@group(0) @binding(2) var half_ao: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    return fullscreen_position(index);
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
    let plane_margin = 0.1 * ao_params.radius;
    // SSAO pixel `base` sits at this pixel or before it; `along` is how far towards the next
    // one (0 on it, 1/2 half-way at half resolution).
    // (Float products, not an integer division: llvmpipe does that lane by lane.)
    let in_half = frag.xy / f32(ao_params.step);
    let base = vec2<i32>(in_half);
    let along = floor(fract(in_half) * f32(ao_params.step)) / f32(ao_params.step);
    var sum = 0.0;
    var weight = 0.0;
    var nearest = 1.0;
    var nearest_distance = 3.4e38;
    for (var j = 0; j < 2; j += 1) {
        for (var i = 0; i < 2; i += 1) {
            let bilinear = select(1.0 - along.x, along.x, i == 1)
                * select(1.0 - along.y, along.y, j == 1);
            if bilinear <= 0.0 {
                continue;
            }
            let tap = min(base + vec2<i32>(i, j), last);
            let seen = textureLoad(half_ao, tap, 0);
            if seen.y <= 0.0 {
                continue;
            }
            let a = seen.x;
            let q = view_position(source_centre(tap), seen.y);
            let distance = abs(dot(q - p, n));
            if distance < nearest_distance {
                nearest_distance = distance;
                nearest = a;
            }
            if distance <= plane_margin {
                sum += bilinear * a;
                weight += bilinear;
            }
        }
    }
    return vec4<f32>(select(nearest, sum / weight, weight > 0.0));
}
