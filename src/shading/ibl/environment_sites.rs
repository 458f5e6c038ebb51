//! The environment term at a pixel, evaluated where the model evaluates its equation
//! (`shading::evaluation`): the interpolated point and renormalised normal per fragment; each
//! of the triangle's vertices, blended by the pixel's weights, per vertex (Gouraud); the
//! centroid with the face normal, per face (flat). The eye vector is taken from each site, as
//! the light loop takes it.
//!
//! Per vertex, fixed-function OpenGL clamps each vertex's colour to 0..1 before the blend; the
//! sites are kept so that the caller, who adds the environment to the punctual terms, clamps
//! each vertex's whole colour ([`EnvironmentAtPixel::blend`]).

use glam::Vec3;

use super::monte_carlo::{EnvironmentEstimate, EnvironmentReference};
use super::monte_carlo_error::MonteCarloError;
use crate::scene::Material;
use crate::shading::evaluation::{face, interpolate};
use crate::shading::model::ModelSpec;
use crate::shading::{
    EnvironmentLight, EnvironmentTerm, Evaluation, ShadingContext, SurfaceVertex, Triangle,
};

/// One place the environment term was estimated for a pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvironmentSite {
    pub point: Vec3,
    pub normal: Vec3,
    /// Its share of the pixel: 1, or the vertex's barycentric weight.
    pub weight: f32,
    pub estimate: EnvironmentEstimate,
}

/// The environment term at a pixel: one site, or the triangle's three vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvironmentAtPixel {
    pub sites: Vec<EnvironmentSite>,
}

impl EnvironmentAtPixel {
    /// `Σ weight · colour(site)`: with `colour` the site's whole colour, clamped to 0..1 for
    /// a per-vertex model, this is the pixel as fixed-function blending makes it.
    pub fn blend(&self, colour: impl Fn(&EnvironmentSite) -> Vec3) -> Vec3 {
        self.sites.iter().map(|s| s.weight * colour(s)).sum()
    }

    /// The environment's diffuse and specular light at the pixel, blended unclamped.
    pub fn diffuse_and_specular(&self) -> (Vec3, Vec3) {
        (
            self.blend(|s| s.estimate.diffuse),
            self.blend(|s| s.estimate.specular),
        )
    }
}

impl EnvironmentReference<'_> {
    /// `spec`'s environment term at the point with barycentric weights `bary` in `triangle`,
    /// at the sites its evaluation names.
    pub fn at_pixel(
        &self,
        spec: &ModelSpec,
        triangle: &Triangle,
        bary: Vec3,
        material: &Material,
        ctx: &ShadingContext,
    ) -> Result<EnvironmentAtPixel, MonteCarloError> {
        let places: Vec<(SurfaceVertex, f32)> = match spec.evaluation {
            Evaluation::PerFragment => {
                let (position, normal) = interpolate(triangle, bary);
                vec![(SurfaceVertex { position, normal }, 1.0)]
            }
            Evaluation::PerVertex => triangle.iter().copied().zip(bary.to_array()).collect(),
            Evaluation::PerFace => {
                let (position, normal) = face(triangle);
                vec![(SurfaceVertex { position, normal }, 1.0)]
            }
        };
        let sites = places
            .into_iter()
            .map(|(site, weight)| {
                Ok(EnvironmentSite {
                    point: site.position,
                    normal: site.normal,
                    weight,
                    estimate: self.term(spec, site, material, ctx)?,
                })
            })
            .collect::<Result<_, MonteCarloError>>()?;
        Ok(EnvironmentAtPixel { sites })
    }
}

impl EnvironmentTerm for EnvironmentReference<'_> {
    /// [`EnvironmentReference::term`]; a site it cannot estimate (a zero normal where
    /// interpolated normals cancel, the eye at the point) is dark: 0, as an unlit site.
    fn light(
        &self,
        spec: &ModelSpec,
        site: SurfaceVertex,
        material: &Material,
        ctx: &ShadingContext,
    ) -> EnvironmentLight {
        let estimate = self.term(spec, site, material, ctx).unwrap_or_default();
        EnvironmentLight {
            diffuse: estimate.diffuse,
            specular: estimate.specular,
            sigma: estimate.total_sigma,
            traced: super::Visibility::traces(self.visibility),
        }
    }
}
