// The irradiance cube, convolved exactly over the equirect's texels in two passes:
//
// 1. fs_moments: per block of `block`×`block` texels, each channel's first moment
//    M = Σ L·Ω·ω (radiance, exact solid angle, centre direction) in .xyz and its zeroth
//    Σ L·Ω in .w (what the wide lobes weigh at the block's centroid, lobe.wgsl), into a strip
//    three texels per block wide (R, G, B);
// 2. fs_irradiance: E(n) = Σ over blocks of max(0, n·M). Σ L·Ω·max(0, n·ω) is linear in ω where
//    n·ω > 0, so this equals the brute-force sum over every texel except in the blocks the
//    horizon of n crosses (docs/environments.md has the error this leaves).
//
// E is stored as irradiance (π for a uniform radiance of 1), not divided by π.

@group(0) @binding(2) var moments: texture_2d<f32>;

@fragment
fn fs_moments(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let px = u32(position.x);
    let block = vec2<u32>(px / 3u, u32(position.y));
    let channel = px % 3u;
    let w = job.source_width;
    let h = job.source_height;
    let x0 = block.x * job.block;
    let y0 = block.y * job.block;
    let x1 = min(x0 + job.block, w);
    let y1 = min(y0 + job.block, h);
    // Ω of a texel in row y: (2π/w)·(cos θ₀ − cos θ₁), written as a product of sines so that
    // the polar rows keep their digits.
    let half_row = sin(0.5 * PI / f32(h));
    var sum = vec4<f32>(0.0);
    for (var y = y0; y < y1; y++) {
        let omega = 2.0 * PI / f32(w) * 2.0 * half_row * sin(PI * (f32(y) + 0.5) / f32(h));
        var row = vec4<f32>(0.0);
        for (var x = x0; x < x1; x++) {
            let texel = textureLoad(equirect, vec2<u32>(x, y), 0).rgb;
            let uv = (vec2<f32>(f32(x), f32(y)) + 0.5) / vec2<f32>(f32(w), f32(h));
            row += texel[channel] * vec4<f32>(equirect_direction(uv), 1.0);
        }
        sum += row * omega;
    }
    return sum;
}

@fragment
fn fs_irradiance(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let n = face_direction(job.face, face_uv(position));
    var e = vec3<f32>(0.0);
    for (var j = 0u; j < job.source_height; j++) {
        for (var i = 0u; i < job.source_width; i++) {
            let r = textureLoad(moments, vec2<u32>(3u * i, j), 0).xyz;
            let g = textureLoad(moments, vec2<u32>(3u * i + 1u, j), 0).xyz;
            let b = textureLoad(moments, vec2<u32>(3u * i + 2u, j), 0).xyz;
            e += max(vec3<f32>(dot(n, r), dot(n, g), dot(n, b)), vec3<f32>(0.0));
        }
    }
    return vec4<f32>(e, 1.0);
}
