// The environment specular by filtered importance sampling (Colbert & Křivánek 2007, GPU Gems
// 3 ch. 20), where the setting asks for it (`frame.environment.sampled`): 64 directions drawn
// from the model's own lobe at this N and V, each read from the source cube at the mip whose
// texels are as large as its share of the lobe, 1/(K·pdf). A prefiltered map holds the round
// lobe of N = V = R; these samples have the true one's shape (narrower across the plane of
// incidence, leaning to N, cut by the horizon). `shading::ibl::sampled_lobe` is the same code
// in Rust, and says why.

@group(0) @binding(6) var env_source: texture_cube<f32>;

// SAMPLED_SPECULAR_SAMPLES (64) is the prelude's, from Rust.
const SAMPLED_GGX: u32 = 0u;
const SAMPLED_BLINN: u32 = 1u;
const SAMPLED_PHONG: u32 = 2u;

fn env_sampled() -> bool {
    return frame.environment.sampled != 0u;
}

// Point i of k: ((i + ½)/k, the radical inverse of i in base 2), a Hammersley set. The bits
// are reversed by hand: GLSL ES 3.0 (WebGL2) has no bitfieldReverse.
fn sample_point(i: u32, k: u32) -> vec2<f32> {
    var b = (i << 16u) | (i >> 16u);
    b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u);
    b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u);
    b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u);
    b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u);
    return vec2<f32>((f32(i) + 0.5) / f32(k), f32(b) * 2.3283064e-10);
}

// The direction at polar cos θ and azimuth φ about unit `axis`, in Duff et al.'s (2017)
// branch-free frame (`tangent_frame`).
fn around_axis(axis: vec3<f32>, cos_theta: f32, phi: f32) -> vec3<f32> {
    let sign = select(-1.0, 1.0, axis.z >= 0.0);
    let a = -1.0 / (sign + axis.z);
    let b = axis.x * axis.y * a;
    let t = vec3<f32>(1.0 + sign * axis.x * axis.x * a, sign * b, -sign * axis.x);
    let bt = vec3<f32>(b, sign + axis.y * axis.y * a, -axis.y);
    let sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    return t * (sin_theta * cos(phi)) + bt * (sin_theta * sin(phi)) + axis * cos_theta;
}

// The lobe's estimate over the sample set, turned and scaled as every lookup: for GGX
// (`lobe` SAMPLED_GGX, `p` = α) its mean radiance Σ L·w / Σ w, which the DFG table scales; for
// Blinn (p = e) and Phong (p = n) the integral Σ L·w / K, `norm` their normalisation.
fn env_sampled_specular(lobe: u32, n: vec3<f32>, v: vec3<f32>, p: f32, norm: f32) -> vec3<f32> {
    let k = SAMPLED_SPECULAR_SAMPLES;
    let n_dot_v = max(dot(n, v), 1e-4);
    let r = normalize(n * (2.0 * dot(n, v)) - v);
    var sum = vec3<f32>(0.0);
    var weights = 0.0;
    for (var i = 0u; i < k; i++) {
        let u = sample_point(i, k);
        let phi = 2.0 * PI * u.y;
        var l: vec3<f32>;
        var pdf: f32;
        var weight: f32;
        if lobe == SAMPLED_PHONG {
            let cos_r = pow(u.x, 1.0 / (p + 1.0));
            l = around_axis(r, cos_r, phi);
            pdf = (p + 1.0) / (2.0 * PI) * pow(cos_r, p);
            weight = norm * 2.0 * PI / (p + 1.0);
        } else {
            let a2 = p * p;
            var cos_h: f32;
            if lobe == SAMPLED_GGX {
                cos_h = sqrt((1.0 - u.x) / (1.0 + (a2 - 1.0) * u.x));
            } else {
                cos_h = pow(u.x, 1.0 / (p + 1.0));
            }
            let h = around_axis(n, cos_h, phi);
            let v_dot_h = dot(v, h);
            if v_dot_h <= 0.0 {
                continue;
            }
            l = h * (2.0 * v_dot_h) - v;
            if lobe == SAMPLED_GGX {
                let n_dot_l = max(dot(n, l), 0.0);
                let t = cos_h * cos_h * (a2 - 1.0) + 1.0;
                pdf = a2 / (PI * t * t) * cos_h / (4.0 * v_dot_h);
                // Smith's G with Schlick's GGX factors, k = α/2 (`specular_lobe`).
                let g_k = p * 0.5;
                let g_l = n_dot_l / (n_dot_l * (1.0 - g_k) + g_k);
                let g = g_l * (n_dot_v / (n_dot_v * (1.0 - g_k) + g_k));
                weight = g * v_dot_h / (n_dot_v * cos_h);
            } else {
                pdf = (p + 1.0) / (2.0 * PI) * pow(cos_h, p) / (4.0 * v_dot_h);
                weight = norm * 8.0 * PI * v_dot_h / (p + 1.0);
            }
        }
        if dot(n, l) <= 0.0 {
            continue;
        }
        // `footprint_mip`: where a texel is as large as this sample's share, 1/(K·pdf).
        let share = 1.0 / (f32(k) * max(pdf, 1e-30));
        let log2_texel = frame.environment.lobe.w;
        let mip = clamp(0.5 * (log2(share) - log2_texel), 0.0, frame.environment.lobe.z);
        sum += textureSampleLevel(env_source, env_sampler, env_direction(l), mip).rgb * weight;
        weights += weight;
    }
    var estimate = sum / f32(k);
    if lobe == SAMPLED_GGX {
        estimate = select(vec3<f32>(0.0), sum / weights, weights > 0.0);
    }
    return estimate * frame.environment.turn.z;
}
