// Shared by every shading model. Each model's file is appended to this one before it is
// compiled, and defines `specular_lobe` plus its `vs_main` / `fs_main` entry points; so a
// model's file says where its lighting is evaluated and what its highlight is.
// The layouts here mirror `src/render/uniforms.rs`.

const MAX_LIGHTS: u32 = 8u;
const OUTPUT_DISPLAY: u32 = 0u;
const OUTPUT_LINEAR: u32 = 1u;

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

// Ambient, diffuse and the model's specular lobe, summed over the lights, each light's terms
// scaled by its attenuation and spot cone (ambient too, as in OpenGL's fixed function). The
// specular only counts where N·L > 0, so a face turned away from a light gets none of its
// highlight.
fn light_terms(p: vec3<f32>, n: vec3<f32>) -> Terms {
    var terms = Terms(vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0));
    let v = normalize(frame.camera_position.xyz - p);
    for (var i = 0u; i < frame.light_count; i += 1u) {
        let light = frame.lights[i];
        let inc = incidence(light, p);
        let l = inc.l;
        let n_dot_l = dot(n, l);
        terms.ambient += inc.factor * object.ambient.rgb * light.ambient.rgb;
        if n_dot_l > 0.0 {
            terms.diffuse += inc.factor * n_dot_l * object.diffuse.rgb * light.diffuse.rgb;
            terms.specular += inc.factor * specular_lobe(n, l, v) * object.specular.rgb * light.specular.rgb;
        }
    }
    return terms;
}

fn total(terms: Terms) -> vec3<f32> {
    return terms.ambient + terms.diffuse + terms.specular;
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
