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
// - fs_lobe_sum (the wide lobes, n ≤ 32) sums over every texel of one source mip (job.block,
//   32² faces), each weighted by cos^n and its solid angle, and divides by the weights' sum:
//   no footprint reaches beyond its texel, so a small bright light stays where it is.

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
    let side = max(job.source_size >> job.block, 1u);
    let lod = f32(job.block);
    let step = 2.0 / f32(side);
    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var face = 0u; face < 6u; face++) {
        for (var y = 0u; y < side; y++) {
            for (var x = 0u; x < side; x++) {
                let uv = (vec2<f32>(f32(x), f32(y)) + 0.5) / f32(side);
                let d = face_direction(face, uv);
                let c = dot(r, d);
                if c <= 0.0 {
                    continue;
                }
                // A texel's solid angle, step²/(1 + a² + b²)^(3/2) at its centre (a, b): off
                // by O(step²), ~10⁻⁴ at 32², and alike for neighbours, so the ratio keeps it.
                let ab = uv * 2.0 - 1.0;
                let q = 1.0 + dot(ab, ab);
                let w = pow(c, n) * step * step / (q * sqrt(q));
                // At the texel's centre the bilinear weights are (1, 0): the texel itself.
                sum += textureSampleLevel(source_cube, linear_sampler, d, lod).rgb * w;
                weight += w;
            }
        }
    }
    return vec4<f32>(sum / max(weight, 1e-30), 1.0);
}
