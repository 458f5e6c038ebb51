// The lobe cube for Phong and Blinn-Phong: mip m holds, at each texel's direction R, the
// environment's normalised cosine-power average
//
//     M_n(R) = ∫ L(ω) max(0, R·ω)^n dω / ∫ max(0, R·ω)^n dω,   n = job.exponent,
//
// (1 under a uniform radiance of 1; no horizon of a surface, no intensity, no rotation), summed
// over the equirect itself (the cube's resampled, filtered mips blur a studio light's edge by
// 10 % at n = 512, docs/environments.md) within the lobe's reach (cos^n ≥ 10⁻⁴), but at mip 0:
//
// - fs_lobe_grid (n = 2048, mip 0: 98 304 texels, too many to sum each one's ~500 equirect
//   texels on llvmpipe) is a quadrature over the source cube on a square grid of
//   job.samples² points in the plane tangent at R (gnomonic: the point (u, v) is the direction
//   R + u·T + v·B, of solid angle du·dv·cos³θ) out to ±4σ (σ ≈ 1/√n), each read from the
//   source mip whose texels are the grid's step wide (bilinear tents that together cover the
//   lobe once), weighted by cos^n·cos³, divided by the weights' sum;
// - fs_lobe_texels (n = 512: the lobe is a few texels across): every equirect texel within
//   reach, weighted by cos^n at its centre and its exact solid angle, as the CPU reference does;
// - fs_lobe_blocks (n ≤ 128): every block of the irradiance's moments within reach (4×4 texels
//   at 512×256, 2.8°): each channel's Σ L·Ω (the moments' .w) weighted by cos^n at the block's
//   radiance centroid (its first moment's direction), so that a small bright light inside a
//   block is weighed where it is; divided by the same sum of a uniform radiance (each block's
//   solid angle at its own centroid, closed forms), so the furnace gives 1 to rounding.

@fragment
fn fs_lobe_grid(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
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

// The rows [row0, row1) of a width × height equirect grid (of texels, or of blocks) that come
// within `reach` of r, and in each the `count` columns from `first` on (modulo width): every
// column where the reach covers a pole.
struct Window {
    row0: u32,
    row1: u32,
    first: i32,
    count: u32,
}

fn lobe_window(r: vec3<f32>, reach: f32, width: u32, height: u32) -> Window {
    let theta = atan2_accurate(sqrt(r.x * r.x + r.z * r.z), r.y);
    let lo = theta - reach;
    let hi = theta + reach;
    var w: Window;
    w.row0 = u32(clamp(floor(lo / PI * f32(height)), 0.0, f32(height)));
    w.row1 = u32(clamp(ceil(hi / PI * f32(height)), 0.0, f32(height)));
    w.first = 0;
    w.count = width;
    if lo > 0.0 && hi < PI {
        // A cap of radius `reach` at colatitude θ spans asin(sin reach / sin θ) of longitude.
        let dphi = asin(clamp(sin(reach) / sin(theta), 0.0, 1.0));
        let half = i32(ceil(dphi / (2.0 * PI) * f32(width))) + 1;
        if 2 * half + 1 < i32(width) {
            let u = atan2_accurate(r.x, -r.z) / (2.0 * PI) + 0.5;
            w.first = i32(floor(u * f32(width))) - half;
            w.count = u32(2 * half + 1);
        }
    }
    return w;
}

// The angle within which cos^n ≥ 10⁻⁴ (its weight beyond is below 10⁻⁴ of the lobe's).
fn lobe_reach(n: f32) -> f32 {
    return acos(clamp(exp(log(1e-4) / n), 0.0, 1.0));
}

fn wrap(x: i32, width: u32) -> u32 {
    let w = i32(width);
    return u32(((x % w) + w) % w);
}

// (cos, sin) of the longitude of column x's centre in a width-column grid, and of one column's
// step: the columns of a row are visited by turning, two multiplies and adds a column (its
// rounding grows by ~10⁻⁷ a step, 5·10⁻⁵ over 512).
fn column_phi(x: i32, width: u32) -> vec2<f32> {
    let phi = 2.0 * PI * ((f32(x) + 0.5) / f32(width) - 0.5);
    return vec2<f32>(cos(phi), sin(phi));
}

fn turn(cs: vec2<f32>, step: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(cs.x * step.x - cs.y * step.y, cs.y * step.x + cs.x * step.y);
}

@fragment
fn fs_lobe_texels(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let r = face_direction(job.face, face_uv(position));
    let n = job.exponent;
    let w = job.source_width;
    let h = job.source_height;
    let reach = lobe_reach(n);
    let cos_reach = cos(reach);
    let window = lobe_window(r, reach, w, h);
    let half_row = sin(0.5 * PI / f32(h));
    let column_step = vec2<f32>(cos(2.0 * PI / f32(w)), sin(2.0 * PI / f32(w)));
    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var y = window.row0; y < window.row1; y++) {
        let theta = PI * (f32(y) + 0.5) / f32(h);
        let sin_t = sin(theta);
        // Ω of a texel in row y (as fs_moments): (2π/w)·2·sin(π/2h)·sin θ_centre.
        let omega = 2.0 * PI / f32(w) * 2.0 * half_row * sin_t;
        // ω = (sin θ sin φ, cos θ, −sin θ cos φ): R·ω = R.y cos θ + sin θ (R.x sin φ − R.z cos φ).
        let along = r.y * cos(theta);
        var cs = column_phi(window.first, w);
        var row = vec3<f32>(0.0);
        var row_weight = 0.0;
        for (var k = 0u; k < window.count; k++) {
            let c = along + sin_t * (r.x * cs.y - r.z * cs.x);
            if c > cos_reach {
                let lobe = pow(c, n);
                let x = wrap(window.first + i32(k), w);
                row += textureLoad(equirect, vec2<u32>(x, y), 0).rgb * lobe;
                row_weight += lobe;
            }
            cs = turn(cs, column_step);
        }
        sum += row * omega;
        weight += row_weight * omega;
    }
    return vec4<f32>(sum / max(weight, 1e-30), 1.0);
}

// The solid angle (.w) and the direction of the centroid (.xyz) of equirect texels
// [x0, x1) × [y0, y1) of a w × h image: ∫ ω dΩ in closed form.
fn block_geometry(x0: u32, x1: u32, y0: u32, y1: u32, w: u32, h: u32) -> vec4<f32> {
    let t0 = PI * f32(y0) / f32(h);
    let t1 = PI * f32(y1) / f32(h);
    let a = PI * f32(x1 - x0) / f32(w);
    let phi = PI * f32(x0 + x1) / f32(w) - PI;
    // ∫ sin²θ dθ and ∫ sinθ cosθ dθ over [t0, t1]; ∫ (sin φ, cos φ) dφ = 2 sin a (sin, cos)(φ_c).
    let s = 0.5 * (t1 - t0) - 0.25 * (sin(2.0 * t1) - sin(2.0 * t0));
    let c = 0.5 * (sin(t1) * sin(t1) - sin(t0) * sin(t0));
    let g = vec3<f32>(2.0 * sin(a) * s * sin(phi), 2.0 * a * c, -2.0 * sin(a) * s * cos(phi));
    // cos θ0 − cos θ1 = 2 sin((θ0 + θ1)/2) sin((θ1 − θ0)/2), kept in digits at the poles.
    let omega = 2.0 * a * 2.0 * sin(0.5 * (t0 + t1)) * sin(0.5 * (t1 - t0));
    return vec4<f32>(normalize(g), omega);
}

@fragment
fn fs_lobe_blocks(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let r = face_direction(job.face, face_uv(position));
    let n = job.exponent;
    let w = job.source_width;
    let h = job.source_height;
    let b = job.block;
    let columns = (w + b - 1u) / b;
    let rows = (h + b - 1u) / b;
    // Half a block's diagonal more: a block is in if any of it may be.
    let margin = 0.75 * PI * f32(b) / f32(h);
    let window = lobe_window(r, lobe_reach(n) + margin, columns, rows);
    // A whole block's half width in longitude (the last column's may be narrower).
    let a = PI * f32(b) / f32(w);
    let column_step = vec2<f32>(cos(2.0 * a), sin(2.0 * a));
    var sum = vec3<f32>(0.0);
    var weight = 0.0;
    for (var j = window.row0; j < window.row1; j++) {
        // ∫ sin²θ dθ and ∫ sinθ cosθ dθ over the block's rows [t0, t1]; with ∫ (sin φ, cos φ) dφ
        // = 2 sin a (sin, cos)(φ_c), ∫ ω dΩ = (2 sin a·S sin φ_c, 2a·C, −2 sin a·S cos φ_c).
        let t0 = PI * f32(j * b) / f32(h);
        let t1 = PI * f32(min(j * b + b, h)) / f32(h);
        let s_row = 0.5 * (t1 - t0) - 0.25 * (sin(2.0 * t1) - sin(2.0 * t0));
        let c_row = 0.5 * (sin(t1) * sin(t1) - sin(t0) * sin(t0));
        // cos θ0 − cos θ1 = 2 sin((θ0 + θ1)/2) sin((θ1 − θ0)/2), kept in digits at the poles.
        let band = 2.0 * sin(0.5 * (t0 + t1)) * sin(0.5 * (t1 - t0));
        // A whole block's centre longitude is (i + ½)·2a − π.
        let phi = (f32(window.first) + 0.5) * 2.0 * a - PI;
        var cs = vec2<f32>(cos(phi), sin(phi));
        for (var k = 0u; k < window.count; k++) {
            let i = wrap(window.first + i32(k), columns);
            if i * b + b <= w {
                let g = vec3<f32>(sin(a) * s_row * cs.y, a * c_row, -sin(a) * s_row * cs.x);
                let cos_g = dot(r, g) * inverseSqrt(dot(g, g));
                if cos_g > 0.0 {
                    weight += 2.0 * a * band * pow(cos_g, n);
                }
            } else {
                // The last, narrower column (w not a multiple of b).
                let geometry = block_geometry(i * b, w, j * b, min(j * b + b, h), w, h);
                let cos_g = dot(r, geometry.xyz);
                if cos_g > 0.0 {
                    weight += geometry.w * pow(cos_g, n);
                }
            }
            cs = turn(cs, column_step);
            let red = textureLoad(moments, vec2<u32>(3u * i, j), 0);
            let green = textureLoad(moments, vec2<u32>(3u * i + 1u, j), 0);
            let blue = textureLoad(moments, vec2<u32>(3u * i + 2u, j), 0);
            // The block's radiance centroid (all channels together; a black block adds 0).
            let m = red.xyz + green.xyz + blue.xyz;
            let c = dot(r, m) / max(length(m), 1e-30);
            if c > 0.0 {
                sum += vec3<f32>(red.w, green.w, blue.w) * pow(c, n);
            }
        }
    }
    return vec4<f32>(sum / max(weight, 1e-30), 1.0);
}
