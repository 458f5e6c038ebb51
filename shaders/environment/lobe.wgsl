// The lobe cube for Phong and Blinn-Phong: mip m holds, at each texel's direction R, the
// environment's normalised cosine-power average
//
//     M_n(R) = ∫ L(ω) max(0, R·ω)^n dω / ∫ max(0, R·ω)^n dω,   n = job.exponent,
//
// (1 under a uniform radiance of 1; no horizon of a surface, no intensity, no rotation).
//
// - fs_lobe (the narrow lobes, n ≥ 128) importance samples the lobe itself on a Hammersley set: its pdf, (n+1)/(2π)·cos^n θ,
// is the weight normalised, so the estimate is the plain mean of the samples. Each sample reads
// the source mip its pdf asks for, as fs_prefilter does (specular.wgsl: source_cube, the
// sampler and MIP_BIAS are its).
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
    let source = f32(job.source_size);
    let texel_solid_angle = 4.0 * PI / (6.0 * source * source);
    let top_mip = f32(job.source_mips - 1u);
    var sum = vec3<f32>(0.0);
    for (var s = 0u; s < count; s++) {
        // The inverse CDF of cos θ, whose density is (n+1)·cos^n θ: cos θ = u^(1/(n+1)).
        let u1 = (f32(s) + 0.5) / f32(count);
        let cos_t = pow(u1, 1.0 / (n + 1.0));
        let sin_t = sqrt(max(1.0 - cos_t * cos_t, 0.0));
        let phi = 2.0 * PI * radical_inverse(s);
        let l = t * (sin_t * cos(phi)) + b * (sin_t * sin(phi)) + r * cos_t;
        // cos^n θ = u^(n/(n+1)), without raising a rounded cos θ to the 2048th power.
        let pdf = (n + 1.0) / (2.0 * PI) * pow(u1, n / (n + 1.0));
        let sample_solid_angle = 1.0 / (f32(count) * max(pdf, 1e-12));
        let lod = clamp(
            0.5 * log2(sample_solid_angle / texel_solid_angle) + MIP_BIAS,
            0.0,
            top_mip,
        );
        sum += textureSampleLevel(source_cube, linear_sampler, l, lod).rgb;
    }
    return vec4<f32>(sum / f32(count), 1.0);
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
