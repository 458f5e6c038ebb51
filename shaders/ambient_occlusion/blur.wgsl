// The depth-aware blur of the SSAO result: the mean over a (2·blur+1)² square of the pixels
// on the same surface as the centre (close to its tangent plane, similar normal), so the
// tiled rotation pattern evens out while edges between objects stay sharp. blur = 0 copies.
// Composed after shared.wgsl.

@group(0) @binding(0) var<uniform> ao_params: AoParams;
@group(0) @binding(1) var normal_depth: texture_2d<f32>;
@group(0) @binding(2) var raw_ao: texture_2d<f32>;

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    return fullscreen_position(index);
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let pixel = vec2<i32>(frag.xy);
    let centre = textureLoad(normal_depth, pixel, 0);
    let own = textureLoad(raw_ao, pixel, 0).r;
    if centre.w <= 0.0 || ao_params.blur == 0u {
        return vec4<f32>(own);
    }
    let size = vec2<f32>(textureDimensions(normal_depth));
    let last = vec2<i32>(textureDimensions(raw_ao)) - vec2<i32>(1);
    let p = view_position(ao_params, size, frag.xy, centre.w);
    let reach = i32(min(ao_params.blur, 8u));
    let plane_margin = 0.1 * ao_params.radius;
    var sum = 0.0;
    var weight = 0.0;
    for (var dy = -reach; dy <= reach; dy += 1) {
        for (var dx = -reach; dx <= reach; dx += 1) {
            let q_pixel = clamp(pixel + vec2<i32>(dx, dy), vec2<i32>(0), last);
            let seen = textureLoad(normal_depth, q_pixel, 0);
            if seen.w <= 0.0 || dot(seen.xyz, centre.xyz) < 0.8 {
                continue;
            }
            let q = view_position(ao_params, size, vec2<f32>(q_pixel) + vec2<f32>(0.5), seen.w);
            if abs(dot(q - p, centre.xyz)) > plane_margin {
                continue;
            }
            sum += textureLoad(raw_ao, q_pixel, 0).r;
            weight += 1.0;
        }
    }
    return vec4<f32>(select(own, sum / weight, weight > 0.0));
}
