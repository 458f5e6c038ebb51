// Light from the environment in a lit model (issue 24): the maps src/render/environment/
// prepares, bound beside the frame uniforms in group 0 (WebGPU guarantees only four groups, and
// 1–3 are the object's, the shadows' and the occlusion's). Intensity and rotation are applied
// here, not baked into the maps: a lookup turns its direction by −rotation about +Y and scales
// by the intensity. With no environment the bindings are 1×1 black cubes and
// `draw_environment()` is false, so nothing is read and no image changes.
// `shading::ibl::split_sum` is the same code in Rust.

@group(0) @binding(1) var env_irradiance: texture_cube<f32>;
@group(0) @binding(2) var env_prefiltered: texture_cube<f32>;
@group(0) @binding(3) var env_dfg: texture_2d<f32>;
@group(0) @binding(4) var env_lobe: texture_cube<f32>;
@group(0) @binding(5) var env_sampler: sampler;

// The environment's two terms at a surface point: Kd-weighted diffuse and the lobe's specular.
struct EnvironmentTerms {
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// World direction → the maps' direction: turned by −rotation about +Y (`rotate_y` in
// src/shading/ibl/equirect.rs with −degrees).
fn env_direction(d: vec3<f32>) -> vec3<f32> {
    let c = frame.environment.turn.x;
    let s = frame.environment.turn.y;
    return vec3<f32>(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

// E(n): the irradiance at normal n (π under a uniform radiance of 1), times the intensity:
// from the irradiance cube, or from the nine SH coefficients where the setting says so.
fn env_irradiance_at(n: vec3<f32>) -> vec3<f32> {
    let d = env_direction(n);
    if frame.environment.sh9 != 0u {
        return env_sh9_irradiance(d) * frame.environment.turn.z;
    }
    let e = textureSampleLevel(env_irradiance, env_sampler, d, 0.0).rgb;
    return e * frame.environment.turn.z;
}

// Σ Â_l L_lm Y_lm(d) over the real SH basis up to band 2, in `sh9_basis`'s order
// (src/shading/ibl/sh9.rs: the same constants).
fn env_sh9_irradiance(d: vec3<f32>) -> vec3<f32> {
    let sh = frame.environment.sh;
    var e = sh[0].xyz * 0.282095;
    e += sh[1].xyz * (0.488603 * d.y) + sh[2].xyz * (0.488603 * d.z) + sh[3].xyz * (0.488603 * d.x);
    e += sh[4].xyz * (1.092548 * d.x * d.y) + sh[5].xyz * (1.092548 * d.y * d.z);
    e += sh[6].xyz * (0.315392 * (3.0 * d.z * d.z - 1.0)) + sh[7].xyz * (1.092548 * d.x * d.z);
    e += sh[8].xyz * (0.546274 * (d.x * d.x - d.y * d.y));
    return max(e, vec3<f32>(0.0));
}

// The GGX-prefiltered radiance around r at roughness α: mip m holds α = (m / (mips − 1))², so
// the mip is √α·(mips − 1), blended (shading::ibl::prefiltered_mips says why).
fn env_prefiltered_at(r: vec3<f32>, alpha: f32) -> vec3<f32> {
    let mip = sqrt(clamp(alpha, 0.0, 1.0)) * frame.environment.turn.w;
    let l = textureSampleLevel(env_prefiltered, env_sampler, env_direction(r), mip).rgb;
    return l * frame.environment.turn.z;
}

// Where the split sum reads that chain: the GGX lobe's dominant direction, from N towards R by
// s·(√s + α), s = 1 − α (Lagarde & de Rousiers 2014): the true lobe leans to N the rougher it
// is (shading::ibl::dominant_direction says why, and is the CPU's copy).
fn specular_dominant_direction(n: vec3<f32>, r: vec3<f32>, alpha: f32) -> vec3<f32> {
    let smoothness = clamp(1.0 - alpha, 0.0, 1.0);
    return normalize(mix(n, r, smoothness * (sqrt(smoothness) + alpha)));
}

// The split sum's (A, B) at (N·V, α): ∫ f·cos = F0·A + B. The table's entries sit at texel
// centres, so linear filtering between them is the table's own interpolation.
fn env_dfg_at(n_dot_v: f32, alpha: f32) -> vec2<f32> {
    let uv = vec2<f32>(clamp(n_dot_v, 0.0, 1.0), clamp(alpha, 0.0, 1.0));
    return textureSampleLevel(env_dfg, env_sampler, uv, 0.0).rg;
}

// The normalised cosine-power lobe average M_n(r) = (n+1)/(2π) ∫ L max(0, r·ω)^n dω, times the
// intensity: mip m holds exponent 2048 / 4^m, so the mip is (log2 2048 − log2 n) / 2, blended
// between the two around it (linear in log n).
fn env_lobe_at(r: vec3<f32>, exponent: f32) -> vec3<f32> {
    let mip = clamp((frame.environment.lobe.y - log2(max(exponent, 1e-3))) * 0.5, 0.0, frame.environment.lobe.x);
    let l = textureSampleLevel(env_lobe, env_sampler, env_direction(r), mip).rgb;
    return l * frame.environment.turn.z;
}

// The environment's terms at p with normal n, seen along v: Kd·E(n)/π for every model (the
// diffuse form is the bands only for a punctual light: the toon model's environment diffuse is
// Lambert's, as a furnace gives 1 for both) and the model's own `environment_specular`
// (lobes/*.wgsl). Zero with no environment (a constant where specialised).
fn environment_terms(p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) -> EnvironmentTerms {
    if !draw_environment() {
        return EnvironmentTerms(vec3<f32>(0.0), vec3<f32>(0.0));
    }
    let diffuse = env_irradiance_at(n) * (object.diffuse.rgb / PI);
    return EnvironmentTerms(diffuse, environment_specular(n, v));
}
