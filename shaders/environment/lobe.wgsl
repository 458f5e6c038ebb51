// The lobe cube for Phong and Blinn-Phong: mip m holds, at each texel's direction R, the
// environment's normalised cosine-power average
//
//     M_n(R) = ∫ L(ω) max(0, R·ω)^n dω / ∫ max(0, R·ω)^n dω,   n = job.exponent,
//
// (1 under a uniform radiance of 1; no horizon of a surface, no intensity, no rotation),
//
// - fs_lobe (the narrow lobes, n ≥ 128) is a quadrature on a square grid of job.samples²
//   points in the plane tangent to the sphere at R (gnomonic: the point (u, v) is the
//   direction R + u·T + v·B, of solid angle du·dv·cos³θ), out to ±4σ (σ ≈ 1/√n; the lobe is
//   e⁻⁸ there), each read from the source mip whose texels are as wide as the grid's step (a
//   bilinear tent per point, which together cover the lobe once), weighted by cos^n·cos³ and
//   divided by the weights' sum. Hammersley importance samples with pdf-based mips leave 10 %
//   at n = 128 on the lobby (their tail samples read wide boxes): docs/environments.md.
// - fs_lobe_sum (the wide lobes, n ≤ 32) sums over the irradiance's blocks of equirect texels
//   (irradiance.wgsl's moments, ~2.8° across): each block's Σ L·Ω per channel weighted by
//   cos^n at the block's radiance centroid (its first moment's direction), so that a small
//   bright light inside a block is weighed where it is, not at the block's centre; times the
//   lobe's normalisation (n + 1)/(2π).

@fragment
fn fs_lobe(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let r = face_direction(job.face, face_uv(position));
    let up = select(vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 0.0, 1.0), abs(r.z) < 0.999);
    let t = normalize(cross(up, r));
    let b = cross(r, t);
    let n = job.exponent;
    let count = job.samples;
    let reach = 4.0 / sqrt(n);
    let step = 2.0 * reach / f32(count);
    // A mip-0 texel is 2/size wide in the face's tangent units (at the face's centre).
    let lod = clamp(log2(step * f32(job.source_size) / 2.0), 0.0, f32(job.source_mips - 1u));
    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var i = 0u; i < count; i++) {
        let u = (f32(i) + 0.5) * step - reach;
        for (var j = 0u; j < count; j++) {
            let v = (f32(j) + 0.5) * step - reach;
            let q = 1.0 + u * u + v * v;
            // cos θ = q^(−½): cos^n θ · cos³θ, as a power of q to keep its digits at n = 2048.
            let w = pow(q, -0.5 * (n + 3.0));
            let d = (r + u * t + v * b) * inverseSqrt(q);
            sum += textureSampleLevel(source_cube, linear_sampler, d, lod).rgb * w;
            weight += w;
        }
    }
    return vec4<f32>(sum / weight, 1.0);
}

@fragment
fn fs_lobe_sum(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let r = face_direction(job.face, face_uv(position));
    let n = job.exponent;
    var sum = vec3<f32>(0.0);
    for (var j = 0u; j < job.source_height; j++) {
        for (var i = 0u; i < job.source_width; i++) {
            let red = textureLoad(moments, vec2<u32>(3u * i, j), 0);
            let green = textureLoad(moments, vec2<u32>(3u * i + 1u, j), 0);
            let blue = textureLoad(moments, vec2<u32>(3u * i + 2u, j), 0);
            // The block's radiance centroid (all channels together; black blocks add 0).
            let m = red.xyz + green.xyz + blue.xyz;
            let length_m = length(m);
            let c = dot(r, m) / max(length_m, 1e-30);
            if c <= 0.0 {
                continue;
            }
            sum += vec3<f32>(red.w, green.w, blue.w) * pow(c, n);
        }
    }
    // ∫ max(0, R·ω)^n dω = 2π/(n + 1).
    return vec4<f32>(sum * (n + 1.0) / (2.0 * PI), 1.0);
}
