// The prefiltered specular cube for GGX, from a source cube with a full mip chain:
//
// - fs_to_cube: the source cube's mip 0, the equirect sampled bilinearly at each texel's
//   direction (as shading/ibl/equirect.rs's `sample`: wrapping in longitude, clamped rows);
// - fs_downsample: mip m from mip m − 1 (bound alone), sampled at the child texel's centre,
//   which lies on the corner of four parent texels: their mean;
// - fs_prefilter: one roughness per mip from mip 1 (mip 0, α = 0, is the source copied) (Karis 2013, N = V = R), GGX importance sampled on a
//   Hammersley set, each sample read from the source mip its pdf asks for (Colbert & Křivánek
//   2007: half log2 of the sample's solid angle over a texel's, plus a bias).

// Colbert & Křivánek add 1 (a footprint twice the sample's across); that widens a lobe
// measurably (docs/environments.md): 0 keeps a sample's own footprint.
const MIP_BIAS: f32 = 0.0;

@group(0) @binding(3) var source_cube: texture_cube<f32>;
@group(0) @binding(4) var linear_sampler: sampler;

fn equirect_texel(x: i32, y: i32) -> vec3<f32> {
    let w = i32(job.source_width);
    let h = i32(job.source_height);
    let column = ((x % w) + w) % w;
    let row = clamp(y, 0, h - 1);
    return textureLoad(equirect, vec2<i32>(column, row), 0).rgb;
}

// atan of |t| ≤ 1 to f32 precision: two half-angle steps, atan t = 2·atan(t/(1 + √(1 + t²))),
// leave |t| ≤ tan(π/16), where five terms of the series suffice. The built-in atan2 may be off
// by 4096 ULP (Vulkan's bound), a twentieth of a texel: at a studio light's edge, tens of per
// cent.
fn atan_reduced(t: f32) -> f32 {
    var s = t / (1.0 + sqrt(1.0 + t * t));
    s = s / (1.0 + sqrt(1.0 + s * s));
    let s2 = s * s;
    return 4.0 * s * (1.0 - s2 * (1.0 / 3.0 - s2 * (1.0 / 5.0 - s2 * (1.0 / 7.0 - s2 / 9.0))));
}

fn atan2_accurate(y: f32, x: f32) -> f32 {
    let ax = abs(x);
    let ay = abs(y);
    var r: f32;
    if ax >= ay {
        r = atan_reduced(ay / max(ax, 1e-30));
    } else {
        r = 0.5 * PI - atan_reduced(ax / ay);
    }
    if x < 0.0 {
        r = PI - r;
    }
    return select(r, -r, y < 0.0);
}

fn equirect_sample(d: vec3<f32>) -> vec3<f32> {
    let u = atan2_accurate(d.x, -d.z) / (2.0 * PI) + 0.5;
    let v = atan2_accurate(sqrt(d.x * d.x + d.z * d.z), d.y) / PI;
    let x = u * f32(job.source_width) - 0.5;
    let y = v * f32(job.source_height) - 0.5;
    let x0 = floor(x);
    let y0 = floor(y);
    let f = vec2<f32>(x - x0, y - y0);
    let i = i32(x0);
    let j = i32(y0);
    let top = mix(equirect_texel(i, j), equirect_texel(i + 1, j), f.x);
    let bottom = mix(equirect_texel(i, j + 1), equirect_texel(i + 1, j + 1), f.x);
    return mix(top, bottom, f.y);
}

@fragment
fn fs_to_cube(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let d = face_direction(job.face, face_uv(position));
    return vec4<f32>(equirect_sample(d), 1.0);
}

@fragment
fn fs_downsample(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let d = face_direction(job.face, face_uv(position));
    return vec4<f32>(textureSampleLevel(source_cube, linear_sampler, d, 0.0).rgb, 1.0);
}

@fragment
fn fs_prefilter(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let n = face_direction(job.face, face_uv(position));
    // α > 0: mip 0 (α = 0, the mirror) is the source cube's mip 0, copied.
    let alpha = max(job.alpha, 1e-3);
    let up = select(vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 0.0, 1.0), abs(n.z) < 0.999);
    let t = normalize(cross(up, n));
    let b = cross(n, t);
    let a2 = alpha * alpha;
    let count = job.samples;
    let source = f32(job.source_size);
    let texel_solid_angle = 4.0 * PI / (6.0 * source * source);
    let top_mip = f32(job.source_mips - 1u);
    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var s = 0u; s < count; s++) {
        let local = ggx_half_vector((f32(s) + 0.5) / f32(count), radical_inverse(s), alpha);
        let h = t * local.x + b * local.y + n * local.z;
        let n_dot_h = local.z;
        let l = 2.0 * n_dot_h * h - n;
        let n_dot_l = dot(n, l);
        if n_dot_l <= 0.0 {
            continue;
        }
        // With V = N, pdf(l) = D·(N·H)/(4·V·H) = D/4.
        let q = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
        let d = a2 / (PI * q * q);
        let sample_solid_angle = 4.0 / (f32(count) * d);
        let lod = clamp(
            0.5 * log2(sample_solid_angle / texel_solid_angle) + MIP_BIAS,
            0.0,
            top_mip,
        );
        sum += textureSampleLevel(source_cube, linear_sampler, l, lod).rgb * n_dot_l;
        weight += n_dot_l;
    }
    return vec4<f32>(sum / max(weight, 1e-6), 1.0);
}
