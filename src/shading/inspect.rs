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
use super::trace::TraceOptions;
use super::{Evaluation, LightingTerms, Occlusion, ShadingContext, ShadingModel};
use crate::scene::{AoTechnique, Material, Scene, ShadowTechnique};

/// The lighting equation at one pixel.
#[derive(Clone, Debug)]
pub struct Inspection {
    pub model: ShadingModel,
    pub pixel: [u32; 2],
    pub object: usize,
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
    let ctx = reference.context_for(hit.object, occlusion);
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
    Some(Inspection {
        model,
        pixel: [x, y],
        object: hit.object,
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
        light,
        equation,
    })
}

fn rgb(v: Vec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z)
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
        "{} = {}\nevaluated {}\ncolour = Σ over lights f · (ambient + diffuse + specular)\n",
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
    // One term per line pair: the symbols, then the numbers (short lines for a side panel).
    const IN: &str = "             ";
    let shadows = ctx.occlusion.is_some_and(|o| o.shadows_on());
    for c in &site.lights {
        let light = &ctx.lights[c.light];
        let _ = writeln!(
            text,
            "  light {} ({}): f = {:.4}, N·L = {:+.4}",
            c.light + 1,
            light.kind.label(),
            c.factor,
            c.n_dot_l
        );
        let _ = writeln!(
            text,
            "    ambient  = f · Ka · La\n{IN}= {:.4} · {} · {}\n{IN}= {}",
            c.factor,
            rgb(material.ambient),
            rgb(light.ambient),
            rgb(c.terms.ambient)
        );
        if c.n_dot_l <= 0.0 {
            let _ = writeln!(
                text,
                "    diffuse, specular: none, the light is behind the surface (N·L ≤ 0)"
            );
            continue;
        }
        if shadows && light.casts_shadows {
            let why = if c.visibility <= 0.0 {
                "the ray to the light is blocked: in shadow"
            } else {
                "the ray to the light is clear"
            };
            let _ = writeln!(
                text,
                "    visibility V = {:.0} (traced: {why}); diffuse and specular × V",
                c.visibility
            );
        }
        let _ = writeln!(
            text,
            "    diffuse  = f · {} · Kd · Ld\n{IN}= {:.4} · {:.4} · {} · {}\n{IN}= {}",
            spec.diffuse.formula,
            c.factor,
            c.diffuse_factor,
            rgb(material.diffuse),
            rgb(light.diffuse),
            rgb(c.terms.diffuse)
        );
        let input = LobeInput {
            n: site.normal,
            l: c.l,
            v,
            material,
            ctx,
        };
        let _ = writeln!(text, "    specular = f · lobe · Ls");
        let explained = (spec.lobe.explain)(&input);
        for (i, line) in explained.lines().enumerate() {
            let lead = if i == 0 { "lobe = " } else { "       " };
            let _ = writeln!(text, "{IN}{lead}{line}");
        }
        if explained.contains("Ks") {
            // The lobe's own line keeps Ks as a symbol; its value, so nothing is left unfilled.
            let _ = writeln!(text, "{IN}       with Ks = {}", rgb(material.specular));
        }
        let _ = writeln!(
            text,
            "{IN}lobe = {}\n{IN}= {:.4} · {} · {}\n{IN}= {}",
            rgb(c.lobe),
            c.factor,
            rgb(c.lobe),
            rgb(light.specular),
            rgb(c.terms.specular)
        );
    }
    if ctx.occlusion.is_some_and(|o| o.ambient_occlusion_on()) {
        let _ = writeln!(
            text,
            "  ambient occlusion A = {:.3} (traced over the hemisphere); {} × (1 − {:.2}·(1 − A)) = × {:.3}",
            site.ambient_occlusion,
            match ctx.ao_applies_to {
                crate::scene::AoTarget::Ambient => "ambient",
                crate::scene::AoTarget::All => "every term",
            },
            ctx.ao_intensity,
            1.0 - ctx.ao_intensity * (1.0 - site.ambient_occlusion)
        );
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
