// An environment's GPU preparation (src/render/environment/): what every pass shares. Each
// pass draws one full-screen triangle per cube face into a strip of six faces side by side
// (a viewport per face), which is then copied into the cube's layers: fragment shaders only,
// so that it runs on WebGL2, which has no compute.
//
// Bindings: each pipeline's layout holds only the ones its entry point reads.

// One draw's parameters (EnvPassUniforms in src/render/environment/uniforms.rs).
struct EnvPass {
    // The cube face drawn: 0..5 = +X, −X, +Y, −Y, +Z, −Z.
    face: u32,
    // The face's side in texels, at the mip drawn.
    face_size: u32,
    // The equirect's size (moments, to_cube, lobe), or the moments' blocks (irradiance).
    source_width: u32,
    source_height: u32,
    // Moments, lobe blocks: equirect texels per block along each axis.
    block: u32,
    // Prefilter: GGX samples per texel; DFG: the base count.
    samples: u32,
    // Prefilter: the source cube's mip-0 side and its mip count.
    source_size: u32,
    source_mips: u32,
    // Prefilter: this mip's GGX α.
    alpha: f32,
    // Lobe: this mip's cosine-power exponent n.
    exponent: f32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0) var<uniform> job: EnvPass;
// The environment as uploaded: linear RGB, f32, read texel by texel (never filtered).
@group(0) @binding(1) var equirect: texture_2d<f32>;

// One triangle that covers the viewport (a face of the strip).
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
}

// The fragment's (u, v) in 0..1 within its face of the strip (v down, as texture rows).
fn face_uv(position: vec4<f32>) -> vec2<f32> {
    let size = f32(job.face_size);
    return vec2<f32>(position.x - f32(job.face) * size, position.y) / size;
}

// The direction through (u, v) of cube face `face`, as cube sampling maps it (the cube-map
// table of the Vulkan / D3D / GL specifications: s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2).
fn face_direction(face: u32, uv: vec2<f32>) -> vec3<f32> {
    let a = uv.x * 2.0 - 1.0;
    let b = uv.y * 2.0 - 1.0;
    var d: vec3<f32>;
    switch face {
        case 0u: { d = vec3<f32>(1.0, -b, -a); }
        case 1u: { d = vec3<f32>(-1.0, -b, a); }
        case 2u: { d = vec3<f32>(a, 1.0, b); }
        case 3u: { d = vec3<f32>(a, -1.0, -b); }
        case 4u: { d = vec3<f32>(a, -b, 1.0); }
        default: { d = vec3<f32>(-a, -b, -1.0); }
    }
    return normalize(d);
}

// The direction through equirect coordinates (u, v) (scene/environment/equirect.rs):
// θ = v·π from +Y, φ = 2π·(u − ½), d = (sin θ sin φ, cos θ, −sin θ cos φ).
fn equirect_direction(uv: vec2<f32>) -> vec3<f32> {
    let theta = uv.y * PI;
    let phi = (uv.x - 0.5) * 2.0 * PI;
    return vec3<f32>(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

// The radical inverse of i in base 2 (Hammersley's second coordinate), by shifts: WebGL2's
// GLSL ES 3.0 has no bitfieldReverse.
fn radical_inverse(i: u32) -> f32 {
    var b = (i << 16u) | (i >> 16u);
    b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u);
    b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u);
    b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u);
    b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u);
    return f32(b) / 4294967296.0;
}

// GGX's half vector for Hammersley point (u1, u2), about +Z: the inverse CDF in cos²θ_h.
fn ggx_half_vector(u1: f32, u2: f32, alpha: f32) -> vec3<f32> {
    let a2 = alpha * alpha;
    let cos2 = (1.0 - u1) / (1.0 + (a2 - 1.0) * u1);
    let cos_h = sqrt(cos2);
    let sin_h = sqrt(max(1.0 - cos2, 0.0));
    let phi = 2.0 * PI * u2;
    return vec3<f32>(sin_h * cos(phi), sin_h * sin(phi), cos_h);
}
