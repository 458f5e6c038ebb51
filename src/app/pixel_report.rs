//! A clicked pixel's report, the pixel inspector's subject: the CPU reference at that pixel,
//! the scene it was made from and what the GPU drew there, and each light's share of it. Made
//! by a click in the view; shown by the inspector window (`panels/inspector.rs`) and drawn as
//! arrows over the view (`explorer/overlays.rs`). Session state: never persisted.

use glam::Vec3;

use crate::render::environment::{EnvironmentMapSettings, LOBE_MIPS, MapSizes, lobe_exponent};
use crate::scene::Scene;
use crate::shading::ibl::inspect_environment::{
    ChainShape, EnvironmentCache, EnvironmentInspection, InspectInput, inspect_environment,
};
use crate::shading::inspect::Inspection;
use crate::shading::lobes::LobeInput;
use crate::shading::reflect;
use crate::shading::term_product::TermProducts;
use crate::shading::{Evaluation, LightContribution, LightingTerms, ShadingContext, incidence};

/// What the inspector shows: the CPU reference at a pixel, and what the GPU drew there.
pub struct PixelReport {
    pub inspection: Inspection,
    /// The scene as it was inspected: its lights and material fill the equations in.
    pub scene: Scene,
    pub gpu: Option<[u8; 4]>,
    /// The environment's numbers at the pixel, where the scene has one; the sentence to show
    /// where they cannot be computed (its file cannot be read).
    pub environment: Option<Result<EnvironmentInspection, String>>,
    /// The GPU's value is on its way back (a browser's comes a frame or more later).
    pub gpu_waiting: bool,
    /// The scene changed since: the numbers are of the earlier frame.
    pub stale: bool,
}

impl PixelReport {
    /// Marks the report out of date once the scene it was made from has changed.
    pub fn mark_stale(&mut self, scene: &Scene) {
        self.stale = self.scene != *scene;
    }
}

/// The environment's numbers at `inspection`'s pixel of `scene` (None without an
/// environment), the environment read and projected through `cache`.
pub fn environment_numbers(
    scene: &Scene,
    inspection: &Inspection,
    cache: &mut EnvironmentCache,
) -> Option<Result<EnvironmentInspection, String>> {
    let settings = &scene.settings.environment;
    let prepared = match cache.prepare(settings)? {
        Ok(prepared) => prepared,
        Err(message) => return Some(Err(message)),
    };
    let material = &scene.objects.get(inspection.object)?.material;
    let ctx = ShadingContext::new(&scene.lights, scene.camera.position, &scene.settings);
    // The chains the renderer makes for this image (its default map settings).
    let sizes = MapSizes::of(
        prepared.image.width,
        prepared.image.height,
        &EnvironmentMapSettings::default(),
    );
    let input = InspectInput {
        spec: inspection.model.spec(),
        triangle: &inspection.triangle,
        bary: inspection.bary,
        material,
        ctx: &ctx,
        settings,
        chains: ChainShape {
            prefiltered_mips: sizes.specular_mips,
            lobe_top_exponent: lobe_exponent(0),
            lobe_mips: LOBE_MIPS,
            source_side: sizes.specular,
        },
    };
    Some(inspect_environment(&prepared, &input))
}

/// One light's share of the inspected pixel.
pub struct LightShare {
    /// Its index in the scene's light list (shown 1-based, as in the outliner).
    pub index: usize,
    pub kind: &'static str,
    /// Unit vector from the point to the light, and the dot products it gives.
    pub l: Vec3,
    pub n_dot_l: f32,
    pub r_dot_v: f32,
    pub n_dot_h: f32,
    /// The attenuation and spot factor f, and what the diffuse form made of N·L.
    pub factor: f32,
    pub diffuse_factor: f32,
    /// The lobe's reflectance per channel, and the lobe's equation with its numbers (per
    /// fragment and per face; a per-vertex model's lobes are at the vertices).
    pub lobe: Vec3,
    pub lobe_explained: Option<String>,
    /// Its visibility V (blended over the vertices for a per-vertex model), and whether it was
    /// traced (shadows on, the light casts them) rather than 1 by rule.
    pub visibility: f32,
    pub shadow_traced: bool,
    /// Its terms at each site as products of their factors, V and AO included, with the
    /// site's weight: one site of weight 1, or the three vertices.
    pub products: Vec<(f32, TermProducts)>,
    /// The products' results blended by weight: what it adds to the pixel's terms.
    pub terms: LightingTerms,
}

/// Every enabled light's share, in the scene's order. A per-vertex model's shares are the
/// vertices' blended with the pixel's weights, as its colours are.
pub fn shares(report: &PixelReport) -> Vec<LightShare> {
    let i = &report.inspection;
    let scene = &report.scene;
    let Some(material) = scene.objects.get(i.object).map(|o| &o.material) else {
        return Vec::new();
    };
    let ctx = ShadingContext::new(&scene.lights, scene.camera.position, &scene.settings);
    let spec = i.model.spec();
    let Some(first) = i.evaluated.sites.first() else {
        return Vec::new();
    };
    let at_vertices = spec.evaluation == Evaluation::PerVertex;
    first
        .lights
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let blend = |part: &dyn Fn(&LightContribution) -> Vec3| {
                i.evaluated
                    .sites
                    .iter()
                    .filter_map(|s| s.lights.get(k).map(|c| part(c) * s.weight))
                    .sum::<Vec3>()
            };
            let light = &scene.lights[c.light];
            let l = if at_vertices {
                incidence(light, i.point).0
            } else {
                c.l
            };
            let n = i.n;
            let products: Vec<(f32, TermProducts)> = i
                .evaluated
                .sites
                .iter()
                .zip(&i.products)
                .filter_map(|(s, p)| p.get(k).map(|p| (s.weight, p.clone())))
                .collect();
            let lobe_explained = (!at_vertices && c.n_dot_l > 0.0).then(|| {
                (spec.lobe.explain)(&LobeInput {
                    n,
                    l,
                    v: i.v,
                    material,
                    ctx: &ctx,
                })
            });
            LightShare {
                index: c.light,
                kind: light.kind.label(),
                l,
                n_dot_l: n.dot(l),
                r_dot_v: reflect(-l, n).dot(i.v),
                n_dot_h: n.dot((l + i.v).normalize_or_zero()),
                factor: blend(&|c| Vec3::splat(c.factor)).x,
                diffuse_factor: blend(&|c| Vec3::splat(c.diffuse_factor)).x,
                lobe: blend(&|c| c.lobe),
                lobe_explained,
                visibility: blend(&|c| Vec3::splat(c.visibility)).x,
                shadow_traced: i.shadows_traced && light.casts_shadows,
                terms: products
                    .iter()
                    .map(|(w, p)| {
                        LightingTerms {
                            ambient: p.ambient.result,
                            diffuse: p.diffuse.result,
                            specular: p.specular.result,
                            ..LightingTerms::default()
                        }
                        .scaled(*w)
                    })
                    .sum(),
                products,
            }
        })
        .collect()
}
