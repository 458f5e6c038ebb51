// SSAO: `samples` points of the fixed kernel in the hemisphere around each pixel's normal,
// rotated about it per pixel by a 4×4 tiled pattern (the blur evens it out; with a blur, each
// pixel of a 2×2 block takes a quarter of the points, which the blur gathers again). A sample is
// occluded when the surface the camera sees at its pixel lies in front of it, rises above the
// pixel's tangent plane (so a flat floor never occludes itself) and is at most `radius` nearer
// the camera than the pixel's point (so a far object in front does not darken it: the range
// check is on depth, as a distance check would drop occluders seen above the sample). A = 1 − occluded share.
// At half resolution each pixel estimates A at its centre, and its samples read the half-size
// depth (the pixel they fall in, at its centre). Composed after shared.wgsl.

@group(0) @binding(0) var<uniform> ao_params: AoParams;
// Normal and depth at this pass's resolution.
@group(0) @binding(1) var normal_depth: texture_2d<f32>;
// The samples' depth alone at this pass's resolution (R32F, the pre-pass's second target).
@group(0) @binding(2) var sample_depth: texture_2d<f32>;

// Depth margin and tangent-plane margin, as fractions of the radius: against the depth
// buffer's pixel-centre sampling on slanted surfaces.
const AO_BIAS: f32 = 0.03;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    return fullscreen_position(index);
}

// A rotation angle per pixel from a 4×4 tile, its 16 values spread by the golden ratio.
fn tile_angle(pixel: vec2<i32>) -> f32 {
    let index = f32((pixel.x & 3) + 4 * (pixel.y & 3));
    return 6.2831853 * fract(0.5 + 0.618034 * index);
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let pixel = vec2<i32>(frag.xy);
    let centre = textureLoad(normal_depth, pixel, 0);
    if centre.w <= 0.0 {
        return vec4<f32>(1.0, 0.0, 0.0, 0.0);
    }
    let size = ao_params.target_size;
    // A float product, not an integer division: llvmpipe does vector integer division lane by lane.
    let per_step = 1.0 / f32(ao_params.step);
    let last = vec2<i32>(textureDimensions(sample_depth)) - vec2<i32>(1);
    let n = normalize(centre.xyz);
    let p = view_position(source_centre(pixel), centre.w);
    // The tile is over this pass's own pixels, so the blur (at the same resolution) evens it.
    let angle = tile_angle(pixel);
    var spin = vec3<f32>(cos(angle), sin(angle), 0.0);
    if abs(dot(spin, n)) > 0.99 {
        spin = vec3<f32>(0.0, sin(angle), cos(angle));
    }
    let t = normalize(spin - n * dot(spin, n));
    let b = cross(n, t);
    let radius = ao_params.radius;
    let bias = AO_BIAS * radius;
    let count = min(ao_params.samples, 64u);
    // Projection to target pixels for the symmetric perspective: x_pixel = (½ + ½·P00·x/−z)·W.
    let to_pixel = 0.5 * vec2<f32>(ao_params.projection[0][0], -ao_params.projection[1][1]) * size;
    let half_size = 0.5 * size;
    // Interleaved sampling (Keller and Heidrich 2001): where a blur follows to gather them, the
    // four pixels of each 2×2 block take every fourth kernel entry, each its own quarter, so a
    // pixel runs a quarter of the samples and any blurred neighbourhood still holds all of
    // them (each at several rotations). Without a blur, and at full resolution (the comparison
    // path), every pixel takes them all.
    let interleave = ao_params.step > 1u && ao_params.blur > 0u && count >= 8u;
    let stride = select(1u, 4u, interleave);
    let first = select(0u, u32((pixel.x & 1) + 2 * (pixel.y & 1)), interleave);
    var occluded = 0.0;
    var taken = 0.0;
    for (var i = first; i < count; i += stride) {
        taken += 1.0;
        let k = ao_params.kernel[i].xyz;
        let s = p + (t * k.x + b * k.y + n * k.z) * radius;
        if s.z >= 0.0 {
            continue;
        }
        let target_pixel = half_size + to_pixel * s.xy / -s.z;
        // Off screen: nothing is known there, so it counts as open.
        if any(target_pixel < vec2<f32>(0.0)) || any(target_pixel >= size) {
            continue;
        }
        let q_pixel = min(vec2<i32>(target_pixel * per_step), last);
        let seen_depth = textureLoad(sample_depth, q_pixel, 0).x;
        if seen_depth <= 0.0 || seen_depth >= -s.z - bias {
            continue;
        }
        let q = view_position(source_centre(q_pixel), seen_depth);
        if dot(q - p, n) > bias && centre.w - seen_depth <= radius {
            occluded += 1.0;
        }
    }
    // A and the depth beside it, for the separable blur's one read per tap.
    return vec4<f32>(1.0 - occluded / max(taken, 1.0), centre.w, 0.0, 0.0);
}
