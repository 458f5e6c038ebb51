// The depth-aware blur of the SSAO result: the mean over a (2·blur+1)² square (fs_main) or
// line (fs_across, then fs_down: the separable form the half-resolution path draws, 2·(2·blur+1)
// reads instead of (2·blur+1)²) of the pixels on the same surface as the centre (close to its
// tangent plane; at full resolution also with a similar normal), so the tiled rotation pattern
// and the interleaved samples even out while edges between objects stay sharp. blur = 0
// copies. Pixels are SSAO's (`step` target pixels each), and so is the pre-pass's normal/depth
// texture. The A textures hold A (x) and its pixel's depth (y), so a tap of the separable blur
// is one read; the square blur reads the normal at each tap too.
// Composed after shared.wgsl.

@group(0) @binding(0) var<uniform> ao_params: AoParams;
@group(0) @binding(1) var normal_depth: texture_2d<f32>;
@group(0) @binding(2) var raw_ao: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    return fullscreen_position(index);
}

// The mean over the (2·reach.x+1) × (2·reach.y+1) pixels around `frag` on its surface.
fn blurred(frag: vec4<f32>, reach: vec2<i32>) -> vec4<f32> {
    let pixel = vec2<i32>(frag.xy);
    let centre = textureLoad(normal_depth, pixel, 0);
    let own = textureLoad(raw_ao, pixel, 0).r;
    if centre.w <= 0.0 || ao_params.blur == 0u {
        return vec4<f32>(own);
    }
    let last = vec2<i32>(textureDimensions(raw_ao)) - vec2<i32>(1);
    let p = view_position(source_centre(pixel), centre.w);
    let plane_margin = 0.1 * ao_params.radius;
    var sum = 0.0;
    var weight = 0.0;
    for (var dy = -reach.y; dy <= reach.y; dy += 1) {
        for (var dx = -reach.x; dx <= reach.x; dx += 1) {
            let q_pixel = clamp(pixel + vec2<i32>(dx, dy), vec2<i32>(0), last);
            let seen = textureLoad(normal_depth, q_pixel, 0);
            if seen.w <= 0.0 || dot(seen.xyz, centre.xyz) < 0.8 {
                continue;
            }
            let q = view_position(source_centre(q_pixel), seen.w);
            if abs(dot(q - p, centre.xyz)) > plane_margin {
                continue;
            }
            sum += textureLoad(raw_ao, q_pixel, 0).x;
            weight += 1.0;
        }
    }
    return vec4<f32>(select(own, sum / weight, weight > 0.0));
}

fn reach() -> i32 {
    return i32(min(ao_params.blur, 8u));
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    return blurred(frag, vec2<i32>(reach()));
}

// The separable blur's line: taps tested on their depth alone (one RG32F read each) against
// the centre's tangent plane, which also keeps a surface behind an outline out.
fn blurred_line(frag: vec4<f32>, along: vec2<i32>) -> vec4<f32> {
    let pixel = vec2<i32>(frag.xy);
    let centre = textureLoad(normal_depth, pixel, 0);
    let own = textureLoad(raw_ao, pixel, 0).x;
    if centre.w <= 0.0 || ao_params.blur == 0u {
        return vec4<f32>(own, centre.w, 0.0, 0.0);
    }
    let last = vec2<i32>(textureDimensions(raw_ao)) - vec2<i32>(1);
    let n = normalize(centre.xyz);
    let p = view_position(source_centre(pixel), centre.w);
    let plane_margin = 0.1 * ao_params.radius;
    let r = reach();
    var sum = 0.0;
    var weight = 0.0;
    for (var d = -r; d <= r; d += 1) {
        let q_pixel = clamp(pixel + along * d, vec2<i32>(0), last);
        let seen = textureLoad(raw_ao, q_pixel, 0);
        let q = view_position(source_centre(q_pixel), seen.y);
        let on = seen.y > 0.0 && abs(dot(q - p, n)) <= plane_margin;
        sum += select(0.0, seen.x, on);
        weight += select(0.0, 1.0, on);
    }
    return vec4<f32>(select(own, sum / weight, weight > 0.0), centre.w, 0.0, 0.0);
}

@fragment
fn fs_across(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    return blurred_line(frag, vec2<i32>(1, 0));
}

// The last blur at half resolution: its A with the pixel's depth (RG32F), so the lit models'
// depth-aware upsample reads both with one load per texel.
@fragment
fn fs_down(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    return blurred_line(frag, vec2<i32>(0, 1));
}
