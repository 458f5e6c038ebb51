// The depth-aware upsample of half-resolution SSAO to every target pixel (a joint bilateral
// filter, as Filament's and three.js's SAO do): of the 2×2 SSAO pixels around the pixel, with
// their bilinear weights, only those whose source texel lies on the pixel's own surface (close
// to its tangent plane, similar normal — the blur's test) count, so A is not carried across an
// outline. Where none does (a thin feature seen only at full resolution), the one nearest its
// tangent plane is taken; over no surface at all, A = 1. Composed after shared.wgsl.

@group(0) @binding(0) var<uniform> ao_params: AoParams;
// The pre-pass's normal and depth at the target's size.
@group(0) @binding(1) var normal_depth: texture_2d<f32>;
// The half-size guide (normal and depth of each SSAO pixel's source texel) and the blurred A.
@group(0) @binding(2) var half_guide: texture_2d<f32>;
@group(0) @binding(3) var half_ao: texture_2d<f32>;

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
    let step = i32(ao_params.step);
    let last = vec2<i32>(textureDimensions(half_ao)) - vec2<i32>(1);
    let p = view_position(frag.xy, own.w);
    let n = normalize(own.xyz);
    let plane_margin = 0.1 * ao_params.radius;
    // SSAO pixel `base` sits at this pixel or before it; `along` is how far towards the next
    // one (0 on it, 1/2 half-way at half resolution).
    let base = pixel / vec2<i32>(step);
    let along = vec2<f32>(pixel - base * step) / f32(step);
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
            let seen = textureLoad(half_guide, tap, 0);
            if seen.w <= 0.0 {
                continue;
            }
            let a = textureLoad(half_ao, tap, 0).r;
            let q = view_position(source_centre(tap), seen.w);
            let distance = abs(dot(q - p, n));
            if distance < nearest_distance {
                nearest_distance = distance;
                nearest = a;
            }
            if distance <= plane_margin && dot(seen.xyz, n) >= 0.8 {
                sum += bilinear * a;
                weight += bilinear;
            }
        }
    }
    return vec4<f32>(select(nearest, sum / weight, weight > 0.0));
}
