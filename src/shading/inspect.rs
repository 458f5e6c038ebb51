//! Why a pixel has its colour: the vectors, dot products and terms of the lighting equation at
//! the surface point under a pixel, from the CPU reference.

use glam::Vec3;

use super::lighting::reflect;
use super::reference::{PixelReference, ReferenceRenderer};
use super::{
    Evaluation, LightingTerms, ShadingModel, blinn_phong, cook_torrance, incidence, lambert, phong,
    toon,
};
use crate::scene::Scene;

/// The lighting equation at one pixel, for one of the scene's lights.
#[derive(Clone, Debug)]
pub struct Inspection {
    pub model: ShadingModel,
    pub pixel: [u32; 2],
    pub object: usize,
    /// Where the equation is evaluated: the hit point, or the face centroid for Flat.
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
    /// Terms summed over all lights. For Gouraud, the vertex terms interpolated.
    pub terms: LightingTerms,
    /// The value the target should hold, 0..1 per channel.
    pub expected: Vec3,
    pub light: usize,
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
    let hit: PixelReference = reference.pixel(model, x, y)?;
    let ctx = reference.context();
    let material = &scene.objects.get(hit.object)?.material;
    let tri = &hit.triangle;
    let interpolated_normal =
        (tri[0].normal * hit.bary.x + tri[1].normal * hit.bary.y + tri[2].normal * hit.bary.z)
            .normalize_or_zero();
    let (point, n) = match model.evaluation() {
        Evaluation::PerFace => {
            let centroid = (tri[0].position + tri[1].position + tri[2].position) / 3.0;
            let mut face = (tri[1].position - tri[0].position)
                .cross(tri[2].position - tri[0].position)
                .normalize_or_zero();
            if face.dot(tri[0].normal) < 0.0 {
                face = -face;
            }
            (centroid, face)
        }
        _ => (hit.point, interpolated_normal),
    };
    // Per-vertex models: each vertex's terms, blended with the pixel's weights.
    let per_vertex = |terms_at: &dyn Fn(Vec3, Vec3) -> LightingTerms| {
        let at = |i: usize| terms_at(tri[i].position, tri[i].normal);
        let (a, b, c) = (at(0), at(1), at(2));
        let mix = |f: fn(&LightingTerms) -> Vec3| {
            f(&a) * hit.bary.x + f(&b) * hit.bary.y + f(&c) * hit.bary.z
        };
        LightingTerms {
            ambient: mix(|t| t.ambient),
            diffuse: mix(|t| t.diffuse),
            specular: mix(|t| t.specular),
        }
    };
    let terms = match model {
        ShadingModel::Phong | ShadingModel::Flat => phong(point, n, material, &ctx),
        ShadingModel::BlinnPhong => blinn_phong(point, n, material, &ctx),
        ShadingModel::Lambert => lambert(point, n, material, &ctx),
        ShadingModel::CookTorrance => cook_torrance(point, n, material, &ctx),
        ShadingModel::Toon => toon(point, n, material, &ctx),
        ShadingModel::Gouraud => per_vertex(&|p, n| phong(p, n, material, &ctx)),
        ShadingModel::GouraudBlinn => per_vertex(&|p, n| blinn_phong(p, n, material, &ctx)),
    };
    // Point and spot lights: towards the light; directional: against its direction.
    let l = scene.lights.get(light).map_or(n, |l| incidence(l, point).0);
    let v = (scene.camera.position - point).normalize_or_zero();
    let r = reflect(-l, n);
    let h = (l + v).normalize_or_zero();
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
        terms,
        expected: hit.colour,
        light,
    })
}

impl Inspection {
    /// The active model's specular equation with this pixel's numbers, e.g.
    /// "specular = max(V·R, 0)^n · Ks · Ls = 0.912^11.26 · …".
    pub fn equation(&self, shininess: f32, blinn_factor: f32) -> String {
        let diffuse = format!(
            "diffuse = max(N·L, 0) · Kd · Ld = {:.3} · Kd · Ld",
            self.n_dot_l.max(0.0)
        );
        let specular = match self.model {
            ShadingModel::Lambert => "specular: none (Lambert is diffuse only)".to_owned(),
            ShadingModel::CookTorrance => format!(
                "specular = D·F·G / (4·N·V) · Ls, GGX D with N·H = {:.4}, Schlick F, Smith G (N·V = {:.4})",
                self.n_dot_h,
                self.v.dot(self.n)
            ),
            ShadingModel::Toon => format!(
                "specular = Ks·Ls where (V·R)^n ≥ 0.5: {:.4}^{shininess:.2} = {:.4}; diffuse in bands",
                self.r_dot_v.max(0.0),
                lobe(self.r_dot_v, shininess, self.n_dot_l)
            ),
            ShadingModel::BlinnPhong | ShadingModel::GouraudBlinn => format!(
                "specular = max(N·H, 0)^(n·k) · Ks · Ls = {:.4}^({shininess:.2}·{blinn_factor}) · Ks · Ls = {:.4} · Ks · Ls",
                self.n_dot_h.max(0.0),
                lobe(self.n_dot_h, shininess * blinn_factor, self.n_dot_l)
            ),
            _ => format!(
                "specular = max(V·R, 0)^n · Ks · Ls = {:.4}^{shininess:.2} · Ks · Ls = {:.4} · Ks · Ls",
                self.r_dot_v.max(0.0),
                lobe(self.r_dot_v, shininess, self.n_dot_l)
            ),
        };
        let place = match self.model.evaluation() {
            Evaluation::PerFragment => "at this pixel",
            Evaluation::PerVertex => {
                "at the triangle's vertices, then blended (numbers here: at this pixel)"
            }
            Evaluation::PerFace => "once for the whole triangle, at its centroid",
        };
        format!(
            "{} — evaluated {place}\ncolour = ambient + diffuse + specular\nambient = Ka · La\n{diffuse}\n{specular}",
            self.model.label()
        )
    }
}

fn lobe(cos: f32, exponent: f32, n_dot_l: f32) -> f32 {
    if n_dot_l <= 0.0 || cos <= 0.0 {
        0.0
    } else {
        cos.powf(exponent)
    }
}
