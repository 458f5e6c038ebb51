// The lighting equation shared by every lit model: where each light comes from, the loop
// over the lights, the term views and the output encoding. `specular_lobe` and
// `diffuse_factor` come from the model's lobe and diffuse files, appended after this one.
// src/shading/lighting.rs is the same code in Rust.

struct Terms {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
    // The environment's diffuse and specular (environment_light.wgsl): zero without one.
    env_diffuse: vec3<f32>,
    env_specular: vec3<f32>,
    // Σ V and how many lights it sums, over the lights that cast: the shadow term view.
    visibility_sum: f32,
    visibility_count: f32,
}

// max(cos, 0)^exponent by `pow`; zero where the surface faces away, even for exponent 0.
// Blinn's lobes take this one: their exponent n·k is a product worked out per fragment, and
// with the squaring below they measured slower, not faster (docs/performance.md, issue 25).
fn specular_pow(cos_angle: f32, exponent: f32) -> f32 {
    if cos_angle <= 0.0 {
        return 0.0;
    }
    return pow(cos_angle, exponent);
}

// max(cos, 0)^exponent; zero where the surface faces away, even for exponent 0. A whole
// exponent below 256 (every example's shininess) is raised by squaring: llvmpipe's `pow`
// (exp2 of log2, two polynomials) cost a third of Phong's lighting per fragment
// (docs/performance.md, issue 25). The exponent is a uniform, so this test is one branch per
// draw, not per fragment.
fn specular_power(cos_angle: f32, exponent: f32) -> f32 {
    if cos_angle <= 0.0 {
        return 0.0;
    }
    let k = u32(exponent);
    if f32(k) == exponent && k < 256u {
        return whole_power(cos_angle, k);
    }
    return pow(cos_angle, exponent);
}

// x^k for a whole k < 256: at most 7 squarings and 8 products, a few ulp from `pow`. Each
// `if` tests the uniform k, so it skips its products for the whole draw. Written out: as a
// loop it measured dearer on llvmpipe than `pow` itself.
fn whole_power(x: f32, k: u32) -> f32 {
    var b = x;
    var r = select(1.0, x, (k & 1u) != 0u);
    if k >= 2u { b *= b; if (k & 2u) != 0u { r *= b; } }
    if k >= 4u { b *= b; if (k & 4u) != 0u { r *= b; } }
    if k >= 8u { b *= b; if (k & 8u) != 0u { r *= b; } }
    if k >= 16u { b *= b; if (k & 16u) != 0u { r *= b; } }
    if k >= 32u { b *= b; if (k & 32u) != 0u { r *= b; } }
    if k >= 64u { b *= b; if (k & 64u) != 0u { r *= b; } }
    if k >= 128u { b *= b; if (k & 128u) != 0u { r *= b; } }
    return r;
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

// Light `i` of the frame, whose kind is `kind` (a constant in a specialised pipeline, so only
// that kind's code is compiled; `frame.lights[i].kind` in the generic one). Fields are read in
// place: copying the 112-byte struct out of the array costs llvmpipe per fragment.
// point: L = normalize(position − p), factor 1 / (kc + kl·d + kq·d²);
// directional: L = −direction, factor 1;
// spot: as point, times the cone term of cos θ = dot(−L, direction).
// `incidence` in src/shading/lighting.rs.
fn incidence(i: u32, kind: u32, p: vec3<f32>) -> Incidence {
    if kind == LIGHT_DIRECTIONAL {
        return Incidence(-frame.lights[i].direction.xyz, frame.lights[i].attenuation.w);
    }
    let to_light = frame.lights[i].position.xyz - p;
    // One inverse square root gives both the distance and the unit vector.
    let d2 = dot(to_light, to_light);
    let inv_d = inverseSqrt(d2);
    let d = d2 * inv_d;
    let l = to_light * inv_d;
    let a = frame.lights[i].attenuation.xyz;
    // attenuation.w: the light's intensity.
    var factor = frame.lights[i].attenuation.w / (a.x + a.y * d + a.z * d2);
    if kind == LIGHT_SPOT {
        let cone = dot(-l, frame.lights[i].direction.xyz);
        factor *= spot_cone(cone, frame.lights[i].cos_inner, frame.lights[i].cos_outer, frame.lights[i].falloff);
    }
    return Incidence(l, factor);
}

// Blinn's max(N·H, 0)^e, e = n·k, H = normalize(L + V), times (e+8)/(8π) when
// energy-normalised: the scalar both Blinn lobes share (lobes/blinn.wgsl and
// lobes/blinn_fresnel.wgsl). `blinn_lobe` in src/shading/lobes.rs.
fn blinn_power(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    let h = normalize(l + v);
    let exponent = object.shininess * frame.blinn_factor;
    var scale = 1.0;
    if draw_energy_normalised() {
        scale = (exponent + 8.0) / (8.0 * PI);
    }
    return specular_pow(dot(n, h), exponent) * scale;
}

// Blinn's environment lobe as a scalar (lobes/blinn.wgsl): M_{e/(4·N·V)}(R) · 8π·N·V/(e+2),
// or · N·V·(e+8)/(e+2) when energy-normalised; where the setting says so, the lobe sampled
// (environment_sampled.wgsl) instead. The exponent is the round Phong lobe of the
// same solid angle: about R, Blinn's lobe over light directions is a Phong lobe of e/4 in the
// plane of incidence and of e/(4·(N·V)²) across it (tilting H by δ across the plane turns L by
// 2δ·N·V), so its solid angle is 8π·N·V/(e+2), Phong's 2π/(n+1) at n ≈ e/(4·N·V).
fn blinn_environment(n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let exponent = max(object.shininess * frame.blinn_factor, 0.0);
    if env_sampled() {
        if dot(n, v) <= 0.0 {
            return vec3<f32>(0.0);
        }
        var norm = 1.0;
        if draw_energy_normalised() {
            norm = (exponent + 8.0) / (8.0 * PI);
        }
        return env_sampled_specular(SAMPLED_BLINN, n, v, exponent, norm);
    }
    let n_dot_v = max(dot(n, v), 0.0);
    var scale = 8.0 * PI * n_dot_v / (exponent + 2.0);
    if draw_energy_normalised() {
        scale = n_dot_v * (exponent + 8.0) / (exponent + 2.0);
    }
    return env_lobe_at(reflect(-v, n), 0.25 * exponent / max(n_dot_v, 1e-3)) * scale;
}

// Schlick's Fresnel per channel, F0 + (1 − F0)(1 − V·H)^5.
fn schlick_fresnel(f0: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    return schlick_fresnel_h(f0, v, normalize_or_zero(l + v));
}

// The same with the unit half vector H given, for a lobe that has it already: H is then
// normalised once per fragment, not twice.
fn schlick_fresnel_h(f0: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> vec3<f32> {
    let v_dot_h = max(dot(v, h), 0.0);
    let m = 1.0 - v_dot_h;
    let m2 = m * m;
    return f0 + (vec3<f32>(1.0) - f0) * (m2 * m2 * m);
}

fn no_terms() -> Terms {
    return Terms(vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0), 0.0, 0.0);
}

// Light `i`'s ambient, diffuse and specular added to `terms`, each scaled by its attenuation
// and spot cone (ambient too, as in OpenGL's fixed function). The diffuse and specular only
// count where N·L > 0, so a face turned away from a light gets none of its highlight. Both are
// scaled by the light's shadow visibility V (shadow.wgsl); the ambient is light from
// everywhere, so no shadow touches it. `diffuse_factor` and `specular_lobe` are the model's
// diffuse form and lobe. Where the draw part says shadows are off (`draw_shadows()`, a
// constant in a specialised pipeline) V = 1 and no shadow code is compiled: on llvmpipe the
// lookup's branches cost per fragment even when its uniforms say off.
fn add_light(terms: Terms, i: u32, kind: u32, p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) -> Terms {
    let inc = incidence(i, kind, p);
    let l = inc.l;
    let n_dot_l = dot(n, l);
    var sum = terms;
    // Products of uniforms are bracketed: the compiler may not reassociate floats, so this
    // leaves one vector multiply per fragment instead of two.
    sum.ambient += inc.factor * (object.ambient.rgb * frame.lights[i].ambient.rgb);
    var visibility = 1.0;
    if draw_shadows() {
        visibility = shadow_visibility(i, kind, p, n, l);
    }
    if n_dot_l > 0.0 {
        let lit = inc.factor * visibility;
        sum.diffuse += (lit * diffuse_factor(n_dot_l)) * (object.diffuse.rgb * frame.lights[i].diffuse.rgb);
        sum.specular += lit * specular_lobe(n, l, v) * frame.lights[i].specular.rgb;
    }
    if draw_shadows() && light_casts(i) {
        sum.visibility_sum += visibility;
        sum.visibility_count += 1.0;
    }
    return sum;
}

// The terms summed over the frame's lights, and the environment's. `each_light` is generated
// per pipeline (the draw part, src/render/draw_constants.rs): a loop over `frame.light_count`
// in the generic one, one `add_light` per light with its kind written in when specialised.
// `light_contributions` in src/shading/lighting.rs.
fn light_terms(p: vec3<f32>, n: vec3<f32>) -> Terms {
    let v = normalize(frame.camera_position.xyz - p);
    var terms = each_light(p, n, v);
    if draw_environment() {
        let env = environment_terms(p, n, v);
        terms.env_diffuse = env.diffuse;
        terms.env_specular = env.specular;
    }
    return terms;
}

fn total(terms: Terms) -> vec3<f32> {
    let punctual = terms.ambient + terms.diffuse + terms.specular;
    if draw_environment() {
        return punctual + terms.env_diffuse + terms.env_specular;
    }
    return punctual;
}

// What a lit model outputs for the term view: the sum, one term, or the normal n it lit with
// as the colour n·0.5 + 0.5. `TermView::pick` in src/shading/term.rs.
fn view_term(terms: Terms, n: vec3<f32>) -> vec3<f32> {
    switch draw_term() {
        case TERM_AMBIENT: {
            return terms.ambient;
        }
        case TERM_DIFFUSE: {
            return terms.diffuse;
        }
        case TERM_SPECULAR: {
            return terms.specular;
        }
        case TERM_ENV_DIFFUSE: {
            return terms.env_diffuse;
        }
        case TERM_ENV_SPECULAR: {
            return terms.env_specular;
        }
        case TERM_NORMALS: {
            return n * 0.5 + vec3<f32>(0.5);
        }
        case TERM_SHADOW: {
            // The mean V over the casting lights; white where none casts or shadows are off.
            if terms.visibility_count > 0.0 {
                return vec3<f32>(terms.visibility_sum / terms.visibility_count);
            }
            return vec3<f32>(1.0);
        }
        case TERM_AO: {
            // Without occlusion nothing hides the sky.
            return vec3<f32>(1.0);
        }
        default: {
            return total(terms);
        }
    }
}

// A lit model's value for the scene target: linear radiance, unclamped (the tone pass maps
// and encodes it; the normals, shadow and AO views it writes as is). Alpha 1: covered.
fn encode_lit(colour: vec3<f32>) -> vec4<f32> {
    return vec4<f32>(colour, 1.0);
}
