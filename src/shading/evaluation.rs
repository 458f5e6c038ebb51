//! Where a model evaluates its lighting equation: per fragment, per vertex or per face. Each
//! kind is one function here, used by the CPU reference and by the pixel inspector alike, and
//! one WGSL file in `shaders/evaluation/` holding the entry points `vs_main` and `fs_main`.

use glam::Vec3;

use super::lighting::{LightContribution, light_contributions, sum_terms};
use super::model::ModelSpec;
use super::{LightingTerms, ShadingContext, SurfaceVertex, Triangle};
use crate::scene::Material;

/// Where a model evaluates its lighting; this also decides which vertex data it is drawn from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Evaluation {
    /// At every pixel, with the interpolated position and renormalised normal.
    PerFragment,
    /// At the triangle's vertices; the colours, clamped to 0..1, are blended across it.
    PerVertex,
    /// Once per triangle, at its centroid with its face normal: drawn from a vertex buffer
    /// where every triangle has its own three vertices carrying the face's normal and centroid.
    PerFace,
}

impl Evaluation {
    pub const ALL: [Evaluation; 3] = [
        Evaluation::PerFragment,
        Evaluation::PerVertex,
        Evaluation::PerFace,
    ];

    /// "per fragment", as in "Phong's lobe, evaluated per fragment".
    pub fn label(self) -> &'static str {
        match self {
            Evaluation::PerFragment => "per fragment",
            Evaluation::PerVertex => "per vertex",
            Evaluation::PerFace => "per face",
        }
    }

    /// Where exactly, for the inspector.
    pub fn place(self) -> &'static str {
        match self {
            Evaluation::PerFragment => "at this pixel's surface point",
            Evaluation::PerVertex => {
                "at the triangle's three vertices, each colour clamped to 0..1, then blended with this pixel's weights"
            }
            Evaluation::PerFace => {
                "once for the whole triangle, at its centroid with its face normal"
            }
        }
    }

    /// The WGSL file with the entry points: its path under `shaders/`.
    pub fn wgsl(self) -> &'static str {
        match self {
            Evaluation::PerFragment => "evaluation/per_fragment.wgsl",
            Evaluation::PerVertex => "evaluation/per_vertex.wgsl",
            Evaluation::PerFace => "evaluation/per_face.wgsl",
        }
    }
}

/// One place where the equation was evaluated for a pixel, and what it gave there.
#[derive(Clone, Debug, PartialEq)]
pub struct Site {
    pub point: Vec3,
    /// The unit normal lit with.
    pub normal: Vec3,
    /// Its share of the pixel's colour: 1, or the vertex's barycentric weight.
    pub weight: f32,
    /// Each enabled light's part.
    pub lights: Vec<LightContribution>,
    /// The AO factor A here (1 without AO).
    pub ambient_occlusion: f32,
    /// The shadow term view's value here: the mean visibility of the lights that cast shadows.
    pub shadow: f32,
    /// The lights' terms added up, the ambient (or all, `applies_to: all`) darkened by AO,
    /// and the environment's (darkened by AO too unless its visibility was traced).
    pub terms: LightingTerms,
    /// One σ of the environment's `env_diffuse + env_specular` here (0 without one, or for
    /// an exact source): the Monte Carlo reference's noise.
    pub environment_sigma: Vec3,
    /// What the model outputs here for the term view: clamped to 0..1 at a vertex, as
    /// fixed-function OpenGL did, unclamped elsewhere (the output encoding clamps).
    pub output: Vec3,
}

/// A model's equation at one pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluated {
    /// One site, or the triangle's three vertices for a per-vertex model.
    pub sites: Vec<Site>,
    /// `Σ weight · output` over the sites: the colour before output encoding.
    pub colour: Vec3,
}

impl Evaluated {
    /// The terms at the pixel: the sites' terms blended by weight (unclamped).
    pub fn terms(&self) -> LightingTerms {
        self.sites.iter().map(|s| s.terms.scaled(s.weight)).sum()
    }
}

/// `spec`'s equation at the point with barycentric weights `bary` (perspective-correct) in
/// `triangle`, for the term view `ctx.term`, exactly as its shader computes it.
pub fn evaluate(
    spec: &ModelSpec,
    triangle: &Triangle,
    bary: Vec3,
    material: &Material,
    ctx: &ShadingContext,
) -> Evaluated {
    let site = |point: Vec3, normal: Vec3, weight: f32, clamp: bool| {
        let lights = light_contributions(point, normal, material, ctx, spec.lobe, spec.diffuse);
        let ambient_occlusion = ctx.ambient_occlusion(point, normal);
        let (terms, traced, environment_sigma) =
            environment_terms(spec, point, normal, material, ctx, &lights);
        let terms = match (terms, traced) {
            // A traced environment's visibility is what AO approximates: only the punctual
            // terms (the ambient) are darkened.
            (terms, true) => {
                let punctual = LightingTerms {
                    env_diffuse: Vec3::ZERO,
                    env_specular: Vec3::ZERO,
                    ..terms
                };
                LightingTerms {
                    env_diffuse: terms.env_diffuse,
                    env_specular: terms.env_specular,
                    ..ctx.apply_ambient_occlusion(punctual, ambient_occlusion)
                }
            }
            // As the GPU: AO darkens env_diffuse (and env_specular with `applies_to: all`).
            (terms, false) => ctx.apply_ambient_occlusion(terms, ambient_occlusion),
        };
        let shadow = shadow_factor(&lights, ctx);
        let mut output = ctx
            .term
            .pick_occluded(&terms, normal, shadow, ambient_occlusion);
        if clamp {
            output = output.clamp(Vec3::ZERO, Vec3::splat(ctx.vertex_white));
        }
        Site {
            point,
            normal,
            weight,
            lights,
            ambient_occlusion,
            shadow,
            terms,
            environment_sigma,
            output,
        }
    };
    let sites = match spec.evaluation {
        Evaluation::PerFragment => {
            let (point, normal) = interpolate(triangle, bary);
            vec![site(point, normal, 1.0, false)]
        }
        Evaluation::PerVertex => triangle
            .iter()
            .zip(bary.to_array())
            .map(|(v, weight)| site(v.position, v.normal, weight, true))
            .collect(),
        Evaluation::PerFace => {
            let (centroid, normal) = face(triangle);
            vec![site(centroid, normal, 1.0, false)]
        }
    };
    let colour = sites.iter().map(|s| s.weight * s.output).sum();
    Evaluated { sites, colour }
}

/// The lights' terms with the environment's ([`ShadingContext::environment`]) at this site,
/// whether the environment's visibility was traced, and its estimate's σ.
fn environment_terms(
    spec: &ModelSpec,
    position: Vec3,
    normal: Vec3,
    material: &Material,
    ctx: &ShadingContext,
    lights: &[LightContribution],
) -> (LightingTerms, bool, Vec3) {
    let terms = sum_terms(lights);
    let Some(environment) = ctx.environment else {
        return (terms, false, Vec3::ZERO);
    };
    let light = environment.light(spec, SurfaceVertex { position, normal }, material, ctx);
    let terms = LightingTerms {
        env_diffuse: light.diffuse,
        env_specular: light.specular,
        ..terms
    };
    (terms, light.traced, light.sigma)
}

/// The shadow term view: the mean visibility of the lights that cast shadows, 1 if none does.
pub fn shadow_factor(lights: &[LightContribution], ctx: &ShadingContext) -> f32 {
    let casting: Vec<f32> = lights
        .iter()
        .filter(|c| ctx.lights.get(c.light).is_some_and(|l| l.casts_shadows))
        .map(|c| c.visibility)
        .collect();
    if casting.is_empty() {
        1.0
    } else {
        casting.iter().sum::<f32>() / casting.len() as f32
    }
}

/// The point with barycentric weights `bary` and its unit normal, as the rasteriser
/// interpolates them for a fragment (interpolated normals are shorter than 1 between vertices,
/// so it is renormalised).
pub fn interpolate(triangle: &Triangle, bary: Vec3) -> (Vec3, Vec3) {
    let [a, b, c] = triangle;
    let point = a.position * bary.x + b.position * bary.y + c.position * bary.z;
    let normal = (a.normal * bary.x + b.normal * bary.y + c.normal * bary.z).normalize_or_zero();
    (point, normal)
}

/// The triangle's centroid and geometric normal, on the side its vertex normals face (the
/// geometric normal follows the winding).
pub fn face(triangle: &Triangle) -> (Vec3, Vec3) {
    let [a, b, c] = triangle.map(|v| v.position);
    let mut normal = (b - a).cross(c - a).normalize_or_zero();
    if normal.dot(triangle[0].normal) < 0.0 {
        normal = -normal;
    }
    ((a + b + c) / 3.0, normal)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Light, ShadingModel};
    use crate::shading::SurfaceVertex;

    /// A right triangle in the y = 0 plane, normals up, a light straight above its corner.
    fn setup() -> (Triangle, Vec<Light>) {
        let v = |x: f32, z: f32| SurfaceVertex {
            position: Vec3::new(x, 0.0, z),
            normal: Vec3::Y,
        };
        let lights = vec![Light {
            position: Vec3::new(0.0, 1.0, 0.0),
            ambient: Vec3::ZERO,
            specular: Vec3::ZERO,
            ..Light::default()
        }];
        ([v(0.0, 0.0), v(0.0, 1.0), v(1.0, 0.0)], lights)
    }

    fn matte() -> Material {
        Material {
            ambient: Vec3::ZERO,
            diffuse: Vec3::ONE,
            specular: Vec3::ZERO,
            ..Material::default()
        }
    }

    #[test]
    fn per_vertex_blends_the_vertex_colours_by_hand() {
        // N·L at the vertices: 1 under the light, 1/√2 at the two others (45°). Weights
        // (0.5, 0.25, 0.25): 0.5 · 1 + 0.5 · 0.707107 = 0.853553.
        let (triangle, lights) = setup();
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 3.0, 0.0),
            ..ShadingContext::default()
        };
        let spec = ShadingModel::Gouraud.spec();
        let e = evaluate(spec, &triangle, Vec3::new(0.5, 0.25, 0.25), &matte(), &ctx);
        assert_eq!(e.sites.len(), 3);
        assert!((e.colour.x - 0.853_553).abs() < 1e-5, "{e:?}");
    }

    #[test]
    fn per_vertex_clamps_each_vertex_before_blending() {
        // A light of 3 straight above the first vertex: its colour 3 is clamped to 1 before
        // the blend, so the result at the first vertex is 1, not 3.
        let (triangle, mut lights) = setup();
        lights[0].diffuse = Vec3::splat(3.0);
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 3.0, 0.0),
            ..ShadingContext::default()
        };
        let e = evaluate(
            ShadingModel::Gouraud.spec(),
            &triangle,
            Vec3::X,
            &matte(),
            &ctx,
        );
        assert_eq!(e.colour, Vec3::ONE);
        assert_eq!(e.terms().diffuse, Vec3::splat(3.0), "terms stay unclamped");
    }

    #[test]
    fn per_face_uses_the_centroid_and_face_normal() {
        // Centroid (1/3, 0, 1/3); light at (0, 1, 0): L = (−1/3, 1, −1/3)/|…|, N·L = 1/√(11/9)
        // = 0.904534, whatever the weights.
        let (mut triangle, lights) = setup();
        // Vertex normals that lean away must not matter, only their side.
        triangle[1].normal = Vec3::new(0.6, 0.8, 0.0);
        let ctx = ShadingContext {
            lights: &lights,
            camera_position: Vec3::new(0.0, 3.0, 0.0),
            ..ShadingContext::default()
        };
        for bary in [Vec3::X, Vec3::new(0.2, 0.3, 0.5)] {
            let e = evaluate(ShadingModel::Flat.spec(), &triangle, bary, &matte(), &ctx);
            assert!((e.colour.x - 0.904_534).abs() < 1e-5, "{e:?}");
            assert_eq!(e.sites[0].normal, Vec3::Y);
        }
    }
}
