// Shared by every shading model. Each model's file is appended to this one before it is
// compiled, and defines `specular_lobe` plus its `vs_main` / `fs_main` entry points; so a
// model's file says where its lighting is evaluated and what its highlight is. A model that
// changes the loop itself (Toon's bands, Cook–Torrance's Fresnel) calls `light_terms_with`.
// The layouts here mirror `src/render/uniforms.rs`.

const MAX_LIGHTS: u32 = 8u;
const OUTPUT_DISPLAY: u32 = 0u;
const OUTPUT_LINEAR: u32 = 1u;
const PI: f32 = 3.14159265358979;

// `term` values, as `TermView` in src/shading/term.rs.
const TERM_FULL: u32 = 0u;
const TERM_AMBIENT: u32 = 1u;
const TERM_DIFFUSE: u32 = 2u;
const TERM_SPECULAR: u32 = 3u;
const TERM_NORMALS: u32 = 4u;

// `kind` values, as `LightKind` in src/scene/light.rs.
const LIGHT_POINT: u32 = 0u;
const LIGHT_DIRECTIONAL: u32 = 1u;
const LIGHT_SPOT: u32 = 2u;

// One enabled light (the CPU leaves disabled ones out). 112 bytes, `LightUniform` in Rust.
struct Light {
    // xyz: position (point, spot); w: 1.
    position: vec4<f32>,
    // xyz: unit direction the light shines in (directional, spot); w: 0.
    direction: vec4<f32>,
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    // x, y, z: constant, linear, quadratic attenuation (point, spot); w: 0.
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
    _pad: u32,
}

struct Object {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    shininess: f32,
    _pad0: f32,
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
}

// Varyings of a model lit per fragment: position and normal, no colour.
fn lit_per_fragment(world: vec3<f32>, normal: vec3<f32>) -> Varyings {
    return Varyings(to_clip(world), world, normal, vec3<f32>(0.0));
}

// Varyings of a model lit per vertex or per face: the colour it computed.
fn lit_per_vertex(world: vec3<f32>, colour: vec3<f32>) -> Varyings {
    return Varyings(to_clip(world), world, vec3<f32>(0.0), colour);
}

struct Terms {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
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

// max(cos, 0)^exponent; zero where the surface faces away, even for exponent 0.
fn specular_power(cos_angle: f32, exponent: f32) -> f32 {
    if cos_angle <= 0.0 {
        return 0.0;
    }
    return pow(cos_angle, exponent);
}

// The spot cone term: clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1)^falloff; a
// hard edge where the cones are equal. `spot_cone` in src/scene/light.rs.
fn spot_cone(cos_theta: f32, cos_inner: f32, cos_outer: f32, falloff: f32) -> f32 {
    let width = cos_inner - cos_outer;
    if width <= 0.0 {
        return select(0.0, 1.0, cos_theta >= cos_outer);
    }
    let s = clamp((cos_theta - cos_outer) / width, 0.0, 1.0);
    // pow(0, 0) is undefined; 0 stays 0 so the outside of the cone stays dark.
    if s <= 0.0 {
        return 0.0;
    }
    return pow(s, falloff);
}

// Unit vector L towards the light, and the factor that scales all three of its terms.
struct Incidence {
    l: vec3<f32>,
    factor: f32,
}

// point: L = normalize(position − p), factor 1 / (kc + kl·d + kq·d²);
// directional: L = −direction, factor 1;
// spot: as point, times the cone term of cos θ = dot(−L, direction).
// `incidence` in src/shading/lighting.rs.
fn incidence(light: Light, p: vec3<f32>) -> Incidence {
    if light.kind == LIGHT_DIRECTIONAL {
        return Incidence(-light.direction.xyz, 1.0);
    }
    let to_light = light.position.xyz - p;
    let d = length(to_light);
    let l = normalize(to_light);
    let a = light.attenuation.xyz;
    var factor = 1.0 / (a.x + a.y * d + a.z * d * d);
    if light.kind == LIGHT_SPOT {
        factor *= spot_cone(dot(-l, light.direction.xyz), light.cos_inner, light.cos_outer, light.falloff);
    }
    return Incidence(l, factor);
}

// Phong's lobe max(V·R, 0)^n, R = reflect(−L, N), times (n+2)/(2π) when energy-normalised.
fn phong_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    var scale = 1.0;
    if frame.energy_normalised != 0u {
        scale = (object.shininess + 2.0) / (2.0 * PI);
    }
    return specular_power(dot(v, reflect(-l, n)), object.shininess) * scale;
}

// Blinn-Phong's lobe max(N·H, 0)^e, e = n·k, H = normalize(L + V), times (e+8)/(8π) when
// energy-normalised.
fn blinn_lobe(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    let h = normalize(l + v);
    let exponent = object.shininess * frame.blinn_factor;
    var scale = 1.0;
    if frame.energy_normalised != 0u {
        scale = (exponent + 8.0) / (8.0 * PI);
    }
    return specular_power(dot(n, h), exponent) * scale;
}

// The zero vector stays zero (glam's normalize_or_zero), where normalize would give NaN.
fn normalize_or_zero(x: vec3<f32>) -> vec3<f32> {
    let len2 = dot(x, x);
    if len2 > 0.0 {
        return x * inverseSqrt(len2);
    }
    return vec3<f32>(0.0);
}

// N·L (> 0) quantised into `bands` equal bands, the darkest 0 and the brightest 1; the edges
// lie at N·L = i / bands. `banded` in src/shading/lighting.rs.
fn banded(n_dot_l: f32, bands: u32) -> f32 {
    let b = f32(max(bands, 2u));
    return min(floor(n_dot_l * b), b - 1.0) / (b - 1.0);
}

// Schlick's Fresnel per channel, F0 + (1 − F0)(1 − V·H)^5.
fn schlick_fresnel(f0: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let v_dot_h = max(dot(v, normalize_or_zero(l + v)), 0.0);
    let m = 1.0 - v_dot_h;
    let m2 = m * m;
    return f0 + (vec3<f32>(1.0) - f0) * (m2 * m2 * m);
}

// The Phong family's loop: diffuse N·L·Kd·Ld, specular lobe·Ks·Ls.
fn light_terms(p: vec3<f32>, n: vec3<f32>) -> Terms {
    return light_terms_with(p, n, 0u, false);
}

// Ambient, diffuse and the model's specular lobe, summed over the lights, each light's terms
// scaled by its attenuation and spot cone (ambient too, as in OpenGL's fixed function). The
// diffuse and specular only count where N·L > 0, so a face turned away from a light gets none
// of its highlight. `diffuse_bands` > 0 quantises N·L into that many bands (Toon); `fresnel`
// colours the lobe with Schlick's Fresnel term, F0 = Ks, instead of Ks (Cook–Torrance).
// `light_terms` in src/shading/lighting.rs.
fn light_terms_with(p: vec3<f32>, n: vec3<f32>, diffuse_bands: u32, fresnel: bool) -> Terms {
    var terms = Terms(vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0));
    let v = normalize(frame.camera_position.xyz - p);
    for (var i = 0u; i < frame.light_count; i += 1u) {
        let light = frame.lights[i];
        let inc = incidence(light, p);
        let l = inc.l;
        let n_dot_l = dot(n, l);
        terms.ambient += inc.factor * object.ambient.rgb * light.ambient.rgb;
        if n_dot_l > 0.0 {
            var diffuse = n_dot_l;
            if diffuse_bands > 0u {
                diffuse = banded(n_dot_l, diffuse_bands);
            }
            var reflectance = object.specular.rgb;
            if fresnel {
                reflectance = schlick_fresnel(reflectance, l, v);
            }
            terms.diffuse += inc.factor * diffuse * object.diffuse.rgb * light.diffuse.rgb;
            terms.specular += inc.factor * specular_lobe(n, l, v) * reflectance * light.specular.rgb;
        }
    }
    return terms;
}

fn total(terms: Terms) -> vec3<f32> {
    return terms.ambient + terms.diffuse + terms.specular;
}

// What a lit model outputs for the term view: the sum, one term, or the normal n it lit with
// as the colour n·0.5 + 0.5. `TermView::pick` in src/shading/term.rs.
fn view_term(terms: Terms, n: vec3<f32>) -> vec3<f32> {
    switch frame.term {
        case TERM_AMBIENT: {
            return terms.ambient;
        }
        case TERM_DIFFUSE: {
            return terms.diffuse;
        }
        case TERM_SPECULAR: {
            return terms.specular;
        }
        case TERM_NORMALS: {
            return n * 0.5 + vec3<f32>(0.5);
        }
        default: {
            return total(terms);
        }
    }
}

fn linear_to_srgb(x: f32) -> f32 {
    if x <= 0.0031308 {
        return 12.92 * x;
    }
    return 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

// The value written to the 8-bit target: clamped, and sRGB-encoded in linear mode.
fn encode_output(colour: vec3<f32>) -> vec4<f32> {
    let c = clamp(colour, vec3<f32>(0.0), vec3<f32>(1.0));
    if frame.output_mode == OUTPUT_LINEAR {
        return vec4<f32>(linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b), 1.0);
    }
    return vec4<f32>(c, 1.0);
}

// A lit model's value for the target: as `encode_output`, except that the normals view is
// written as is (a normal is a direction, not light, so it is never sRGB-encoded).
fn encode_lit(colour: vec3<f32>) -> vec4<f32> {
    if frame.term == TERM_NORMALS {
        return vec4<f32>(clamp(colour, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
    }
    return encode_output(colour);
}
