// Shared by every module that draws the scene's objects, after the generated prelude (the
// constants Rust and WGSL share, src/render/shaders/prelude.rs): the frame and object uniforms,
// the vertex input, the transforms. What else a module is made of is its line in
// src/render/shaders/catalogue.rs: a lit model goes on with shadow.wgsl (group 2: the shadow maps), lighting.wgsl, ambient_occlusion.wgsl (group 3), then
// its lobe (lobes/*.wgsl: `specular_lobe`), its diffuse form (diffuse/*.wgsl: `diffuse_factor`)
// and its evaluation's entry points (evaluation/*.wgsl: `vs_main`, `fs_main`), as its row in
// src/shading/model.rs names them. It writes linear radiance; the tone pass (tone/pass.wgsl)
// encodes it with output.wgsl. A lit or unlit module ends with the draw part, generated per
// pipeline (src/render/draw_constants.rs): `draw_term`, `draw_output`,
// `draw_energy_normalised`, `draw_shadows`, `draw_ambient_occlusion` and, for lit models,
// `each_light`; read from the frame uniforms (or left to the features' own uniforms) in the
// generic pipeline, written in as constants in a specialised one. Nothing here calls the
// draw part, so a depth or AO pass composes common.wgsl without one.
// The layouts here mirror src/render/uniforms.rs; a test reflects them with naga.

// One enabled light (the CPU leaves disabled ones out). 112 bytes, `LightUniform` in Rust.
struct Light {
    // xyz: position (point, spot); w: 1.
    position: vec4<f32>,
    // xyz: unit direction the light shines in (directional, spot); w: 0.
    direction: vec4<f32>,
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    // x, y, z: constant, linear, quadratic attenuation (point, spot); w: the intensity, which
    // scales the incidence factor of every kind.
    attenuation: vec4<f32>,
    kind: u32,
    // Spot: cosines of the inner and outer cone half-angles, and the fall-off exponent.
    cos_inner: f32,
    cos_outer: f32,
    falloff: f32,
}

struct Frame {
    view_proj: mat4x4<f32>,
    camera_position: vec4<f32>,
    lights: array<Light, MAX_LIGHTS>,
    light_count: u32,
    output_mode: u32,
    blinn_factor: f32,
    // 1: Phong's lobe × (n+2)/(2π), Blinn-Phong's × (e+8)/(8π).
    energy_normalised: u32,
    // Cook–Torrance's GGX α (clamped); negative: sqrt(2/(n+2)) from the shininess.
    roughness: f32,
    // Toon: diffuse bands, 2..=16.
    toon_bands: u32,
    // TERM_*: what a lit model outputs.
    term: u32,
    // settings.radiosity.exposure: the radiosity views (radiosity.wgsl) multiply B by it.
    radiosity_exposure: f32,
    // The most a per-vertex model's vertex colour may be (per_vertex.wgsl): white at the
    // exposure, 2^-EV, for light; 1 for the normals, shadow and AO views.
    vertex_white: f32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
    environment: EnvironmentLight,
}

// How the lit models read the environment's maps (environment_light.wgsl). 192 bytes,
// `EnvironmentUniform` in Rust.
struct EnvironmentLight {
    // x, y: cos and sin of the rotation about +Y; z: the intensity; w: the prefiltered
    // chain's last mip (α = 1 there).
    turn: vec4<f32>,
    // x: the lobe cube's last mip; y: log2 of mip 0's exponent; z: the source cube's last
    // mip; w: log2 of a source mip-0 texel's solid angle, 4π / (6·side²).
    lobe: vec4<f32>,
    // 1: an environment lights the scene (its maps are bound); 0: the bindings are black.
    on: u32,
    // 1: the diffuse's irradiance from `sh` (SH9); 0: the irradiance cube.
    sh9: u32,
    // 1: the specular is the model's lobe sampled (environment_sampled.wgsl); 0: prefiltered.
    sampled: u32,
    _pad0: u32,
    // The unturned environment's SH9 coefficients, each times its band's Â_l; xyz per channel.
    sh: array<vec4<f32>, 9>,
}

struct Object {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    shininess: f32,
    // 0: its surface ignores shadows (V = 1 for every light).
    receives_shadows: u32,
    _pad1: f32,
    _pad2: f32,
}

@group(0) @binding(0) var<uniform> frame: Frame;
@group(1) @binding(0) var<uniform> object: Object;

struct VertexInput {
    @location(0) position: vec3<f32>,
    // Smooth or per-face normal, depending on the vertex buffer.
    @location(1) normal: vec3<f32>,
    // The triangle's centroid in per-face buffers; the position itself elsewhere.
    @location(2) face_center: vec3<f32>,
}

// One interface between the vertex and fragment stages for every lit model. llvmpipe (Mesa
// 22.3) leaks memory whenever passes switch between pipelines whose stage interfaces differ,
// so every model passes the same varyings and leaves unused ones at zero. A per-vertex or
// per-face colour is the same at a triangle's vertices (Flat) or meant to be blended
// (Gouraud), so perspective interpolation serves both.
struct Varyings {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(2) colour: vec3<f32>,
    // Per-vertex models: the part of `colour` that ambient occlusion darkens per pixel.
    @location(3) ao_share: vec3<f32>,
}

// Varyings of a model lit per fragment: position and normal, no colour.
fn lit_per_fragment(world: vec3<f32>, normal: vec3<f32>) -> Varyings {
    return Varyings(to_clip(world), world, normal, vec3<f32>(0.0), vec3<f32>(0.0));
}

// Varyings of a model lit per vertex or per face: the colour it computed, and the share of it
// that ambient occlusion darkens.
fn lit_per_vertex(world: vec3<f32>, colour: vec3<f32>, ao_share: vec3<f32>) -> Varyings {
    return Varyings(to_clip(world), world, vec3<f32>(0.0), colour, ao_share);
}

fn to_world(p: vec3<f32>) -> vec3<f32> {
    return (object.model * vec4<f32>(p, 1.0)).xyz;
}

// The normal matrix (inverse transpose) keeps normals perpendicular under non-uniform scale.
fn normal_to_world(n: vec3<f32>) -> vec3<f32> {
    return normalize((object.normal_matrix * vec4<f32>(n, 0.0)).xyz);
}

fn to_clip(world: vec3<f32>) -> vec4<f32> {
    return frame.view_proj * vec4<f32>(world, 1.0);
}

// The zero vector stays zero (glam's normalize_or_zero), where normalize would give NaN.
fn normalize_or_zero(x: vec3<f32>) -> vec3<f32> {
    let len2 = dot(x, x);
    if len2 > 0.0 {
        return x * inverseSqrt(len2);
    }
    return vec3<f32>(0.0);
}
