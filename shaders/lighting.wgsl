// The lighting equation shared by every lit model: where each light comes from, the loop
// over the lights, the term views and the output encoding. `specular_lobe` and
// `diffuse_factor` come from the model's lobe and diffuse files, appended after this one.
// src/shading/lighting.rs is the same code in Rust.

struct Terms {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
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

// Blinn's max(N·H, 0)^e, e = n·k, H = normalize(L + V), times (e+8)/(8π) when
// energy-normalised: the scalar both Blinn lobes share (lobes/blinn.wgsl and
// lobes/blinn_fresnel.wgsl). `blinn_lobe` in src/shading/lobes.rs.
fn blinn_power(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> f32 {
    let h = normalize(l + v);
    let exponent = object.shininess * frame.blinn_factor;
    var scale = 1.0;
    if frame.energy_normalised != 0u {
        scale = (exponent + 8.0) / (8.0 * PI);
    }
    return specular_power(dot(n, h), exponent) * scale;
}

// Schlick's Fresnel per channel, F0 + (1 − F0)(1 − V·H)^5.
fn schlick_fresnel(f0: vec3<f32>, l: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let v_dot_h = max(dot(v, normalize_or_zero(l + v)), 0.0);
    let m = 1.0 - v_dot_h;
    let m2 = m * m;
    return f0 + (vec3<f32>(1.0) - f0) * (m2 * m2 * m);
}

// Ambient, diffuse and specular, summed over the lights, each light's terms scaled by its
// attenuation and spot cone (ambient too, as in OpenGL's fixed function). The diffuse and
// specular only count where N·L > 0, so a face turned away from a light gets none of its
// highlight. `diffuse_factor` and `specular_lobe` are the model's diffuse form and lobe.
// `light_contributions` in src/shading/lighting.rs.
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
            terms.diffuse += inc.factor * diffuse_factor(n_dot_l) * object.diffuse.rgb * light.diffuse.rgb;
            terms.specular += inc.factor * specular_lobe(n, l, v) * light.specular.rgb;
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

// A lit model's value for the target: as `encode_output`, except that the normals view is
// written as is (a normal is a direction, not light, so it is never sRGB-encoded).
fn encode_lit(colour: vec3<f32>) -> vec4<f32> {
    if frame.term == TERM_NORMALS {
        return vec4<f32>(clamp(colour, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
    }
    return encode_output(colour);
}
