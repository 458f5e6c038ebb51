//! Why a pixel has its colour: the vectors, dot products and terms of the lighting equation at
//! the surface point under a pixel, light by light, from the CPU reference. The numbers come
//! from the same evaluation function the reference renders with ([`super::evaluation`]); the
//! equation text from the model's lobe, diffuse form and evaluation.

use std::fmt::Write;

use glam::Vec3;

use super::evaluation::{Evaluated, Site, evaluate, interpolate};
use super::lighting::reflect;
use super::lobes::LobeInput;
use super::reference::{PixelReference, ReferenceRenderer};
use super::term_product::{
    Occluded, Product, TermProducts, number, rgb, shadow_note, term_products,
};
use super::trace::TraceOptions;
use super::{EnvironmentTerm, Evaluation, LightingTerms, Occlusion, ShadingContext, ShadingModel};
use crate::scene::{AoTarget, AoTechnique, Material, Scene, ShadowTechnique};

/// The lighting equation at one pixel.
#[derive(Clone, Debug)]
pub struct Inspection {
    pub model: ShadingModel,
    pub pixel: [u32; 2],
    pub object: usize,
    /// The hit triangle and the point's barycentric weights in it: where the model's
    /// evaluation sites are (the environment's numbers are taken there).
    pub triangle: super::Triangle,
    pub bary: Vec3,
    /// Where the vectors below are taken: the hit point (per-fragment and per-vertex models;
    /// for per-vertex ones the numbers there only explain, the colour comes from the vertices),
    /// or the face centroid for per-face models.
    pub point: Vec3,
    /// Unit vectors at `point`: normal, to the light, to the eye, mirrored light, half vector.
    pub n: Vec3,
    pub l: Vec3,
    pub v: Vec3,
    pub r: Vec3,
    pub h: Vec3,
    pub n_dot_l: f32,
    pub r_dot_v: f32,
    pub n_dot_h: f32,
    /// The evaluation: its sites (one, or the three vertices) and each light's part there.
    pub evaluated: Evaluated,
    /// Terms at the pixel, summed over all lights (per-vertex: the vertices' terms blended).
    pub terms: LightingTerms,
    /// The value the target should hold, 0..1 per channel.
    pub expected: Vec3,
    /// Each site's lights' terms as products of their factors, V and AO included, in the
    /// order of `evaluated.sites[..].lights`.
    pub products: Vec<Vec<TermProducts>>,
    /// Shadows were traced: V is each shadow-casting light's traced visibility, not just 1.
    pub shadows_traced: bool,
    /// The light the vectors are drawn for.
    pub light: usize,
    /// The whole equation with this pixel's numbers, light by light.
    pub equation: String,
}

/// Inspects pixel (x, y) of a `width`×`height` view, using light number `light` for the vectors.
pub fn inspect(
    scene: &Scene,
    model: ShadingModel,
    width: u32,
    height: u32,
    x: u32,
    y: u32,
    light: usize,
) -> Option<Inspection> {
    let reference = ReferenceRenderer::new(scene, width, height);
    // Shadows and AO as the reference traces them (rays through the scene's triangles), where
    // the scene has them on: a shadow map's or SSAO's mistakes show as the GPU's difference.
    let options = TraceOptions {
        shadows: scene.settings.shadows.technique != ShadowTechnique::Off,
        ambient_occlusion: scene.settings.ambient_occlusion.technique != AoTechnique::Off,
        ..TraceOptions::default()
    };
    let tracer = reference.tracer(options);
    let occlusion: Option<&dyn Occlusion> =
        (options.shadows || options.ambient_occlusion).then_some(&tracer);
    let hit: PixelReference = reference.pixel_with(model, x, y, occlusion)?;
    // The environment as the pixel's colour has it, so the terms below include its light.
    let estimator = reference.environment_estimator(occlusion);
    let ctx = ShadingContext {
        environment: estimator.as_ref().map(|e| e as &dyn EnvironmentTerm),
        ..reference.context_for(hit.object, occlusion)
    };
    let material = &scene.objects.get(hit.object)?.material;
    let spec = model.spec();
    let evaluated = evaluate(spec, &hit.triangle, hit.bary, material, &ctx);
    let (point, n) = match spec.evaluation {
        Evaluation::PerFragment | Evaluation::PerFace => {
            (evaluated.sites[0].point, evaluated.sites[0].normal)
        }
        // The vertices light it; the vectors are drawn at the pixel, to explain.
        Evaluation::PerVertex => (hit.point, interpolate(&hit.triangle, hit.bary).1),
    };
    // Point and spot lights: towards the light; directional: against its direction.
    let l = scene
        .lights
        .get(light)
        .map_or(n, |l| super::incidence(l, point).0);
    let v = (scene.camera.position - point).normalize_or_zero();
    let r = reflect(-l, n);
    let h = (l + v).normalize_or_zero();
    let equation = equation(model, &evaluated, material, &ctx);
    let products = evaluated
        .sites
        .iter()
        .map(|site| {
            let occluded = Occluded::at(&ctx, site.ambient_occlusion);
            site.lights
                .iter()
                .map(|c| term_products(c, &ctx.lights[c.light], material, spec, occluded))
                .collect()
        })
        .collect();
    Some(Inspection {
        model,
        pixel: [x, y],
        object: hit.object,
        triangle: hit.triangle,
        bary: hit.bary,
        point,
        n,
        l,
        v,
        r,
        h,
        n_dot_l: n.dot(l),
        r_dot_v: r.dot(v),
        n_dot_h: n.dot(h),
        terms: evaluated.terms(),
        evaluated,
        expected: hit.colour,
        products,
        shadows_traced: options.shadows,
        light,
        equation,
    })
}

/// "V = 0.0000 (traced: the ray to the light is blocked: in shadow)", or why V is 1.
fn visibility_note(visibility: f32, ctx: &ShadingContext, light: &crate::scene::Light) -> String {
    let untraced = if !ctx.occlusion.is_some_and(|o| o.shadows_on()) {
        Some("shadows are off")
    } else if !light.casts_shadows {
        Some("this light casts no shadow")
    } else if !ctx.receives_shadows {
        Some("this object receives no shadow")
    } else {
        None
    };
    if let Some(why) = untraced {
        return format!("V = 1 ({why})");
    }
    let why = match shadow_note(visibility) {
        Some(note) => format!("the ray to the light is blocked: {note}"),
        None => "the ray to the light is clear".to_owned(),
    };
    format!("visibility V = {} (traced: {why})", number(visibility))
}

/// The model's equation, filled in: what it is made of, how the sites combine, and at each
/// site every light's ambient, diffuse and specular with their numbers.
fn equation(
    model: ShadingModel,
    evaluated: &Evaluated,
    material: &Material,
    ctx: &ShadingContext,
) -> String {
    let spec = model.spec();
    let mut text = format!(
        "{} = {}\nevaluated {}\ncolour = Σ over lights (ambient + diffuse + specular), each term a product of its factors\n",
        spec.label,
        spec.composition(),
        spec.evaluation.place(),
    );
    if evaluated.sites.len() > 1 {
        let blend: Vec<String> = evaluated
            .sites
            .iter()
            .map(|s| format!("{:.3} · {}", s.weight, rgb(s.output)))
            .collect();
        let _ = writeln!(
            text,
            "colour = {} = {}",
            blend.join(" + "),
            rgb(evaluated.colour)
        );
    }
    for (i, site) in evaluated.sites.iter().enumerate() {
        if evaluated.sites.len() > 1 {
            let _ = writeln!(text, "vertex {} (weight {:.3}):", i + 1, site.weight);
        }
        site_equation(&mut text, site, material, ctx, spec);
    }
    text
}

fn site_equation(
    text: &mut String,
    site: &Site,
    material: &Material,
    ctx: &ShadingContext,
    spec: &super::ModelSpec,
) {
    let v = (ctx.camera_position - site.point).normalize_or_zero();
    if site.lights.is_empty() {
        let _ = writeln!(text, "  no light is on: everything is 0");
    }
    let occluded = Occluded::at(ctx, site.ambient_occlusion);
    if let Some((d, target)) = occluded.ao {
        let _ = writeln!(
            text,
            "  ambient occlusion A = {:.3} (traced over the hemisphere);\n  \
             AO = 1 − {:.2}·(1 − A) = {}, a factor of {}",
            site.ambient_occlusion,
            ctx.ao_intensity,
            number(d),
            match target {
                AoTarget::Ambient => "the ambient term",
                AoTarget::All => "every term",
            },
        );
    }
    // One term per line pair: the symbols, then the numbers (short lines for a side panel).
    const IN: &str = "             ";
    let term = |text: &mut String, name: &str, p: &Product| {
        let _ = writeln!(
            text,
            "    {name} = {}\n{IN}= {}\n{IN}= {}",
            p.symbols(),
            p.numbers(),
            rgb(p.result)
        );
    };
    for c in &site.lights {
        let light = &ctx.lights[c.light];
        let products = term_products(c, light, material, spec, occluded);
        let _ = writeln!(
            text,
            "  light {} ({}): f = {:.4}, N·L = {:+.4}, {}",
            c.light + 1,
            light.kind.label(),
            c.factor,
            c.n_dot_l,
            visibility_note(c.visibility, ctx, light)
        );
        term(text, "ambient ", &products.ambient);
        if c.n_dot_l <= 0.0 {
            let _ = writeln!(
                text,
                "    diffuse, specular: none, the light is behind the surface (N·L ≤ 0)"
            );
            continue;
        }
        term(text, "diffuse ", &products.diffuse);
        let input = LobeInput {
            n: site.normal,
            l: c.l,
            v,
            material,
            ctx,
        };
        let explained = (spec.lobe.explain)(&input);
        for (i, line) in explained.lines().enumerate() {
            let lead = if i == 0 {
                "    lobe     = "
            } else {
                "               "
            };
            let _ = writeln!(text, "{lead}{line}");
        }
        if explained.contains("Ks") {
            // The lobe's own line keeps Ks as a symbol; its value, so nothing is left unfilled.
            let _ = writeln!(text, "{IN}  with Ks = {}", rgb(material.specular));
        }
        let _ = writeln!(text, "{IN}= {}", rgb(c.lobe));
        term(text, "specular", &products.specular);
    }
    let _ = writeln!(
        text,
        "  sum: ambient {}\n     + diffuse {}\n     + specular {}\n     = {}",
        rgb(site.terms.ambient),
        rgb(site.terms.diffuse),
        rgb(site.terms.specular),
        rgb(site.terms.total())
    );
}

#[cfg(test)]
#[path = "inspect_tests.rs"]
mod tests;
