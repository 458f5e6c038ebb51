//! Ray-traced shadows and ambient occlusion for the CPU reference: what a shadow map and SSAO
//! approximate, traced against the scene's triangles through a [`Bvh`].
//!
//! - A light's visibility is 1 or 0: one ray from the surface point (moved off the surface by
//!   [`Tracer::offset`] along the normal) to a point or spot light's position, or against a
//!   directional light's direction, stopped only by objects that cast shadows. Hard shadows,
//!   as a 1-tap shadow map draws them.
//! - The AO factor is the cosine-weighted share of the hemisphere around the normal from which
//!   a ray of length `radius` hits nothing (every object counts): `samples` rays on a jittered
//!   grid. Its Monte Carlo error is at most σ = 0.5/√N (an estimate of a share p has
//!   variance p(1 − p)/N ≤ 1/(4N); stratifying only lowers it): 0.031 for the default 256.
//!   The jitter is seeded by the point and normal, so a render is the same every run and a
//!   vertex shared by triangles gets one value.

pub mod bvh;

use std::f32::consts::TAU;

use glam::Vec3;

pub use bvh::{Bvh, BvhBuild, BvhTriangle, Hit, Occluders};

use super::ibl::Visibility;
use super::lighting::{Occlusion, TracedVisibility};
use crate::scene::{Light, LightKind};

/// Hemisphere rays per AO evaluation when nothing else is asked for.
pub const DEFAULT_AO_SAMPLES: u32 = 256;

/// Environment samples per site when nothing else is asked for: the estimator's own default
/// (σ about 0.5 % of a white Lambertian's light on the shipped environments).
pub const DEFAULT_ENVIRONMENT_SAMPLES: u32 = super::ibl::monte_carlo::DEFAULT_SAMPLES;

/// What a traced render traces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceOptions {
    /// Trace a shadow ray to each casting light.
    pub shadows: bool,
    /// Trace the AO factor.
    pub ambient_occlusion: bool,
    /// AO rays per evaluation, rounded to a square (a k×k jittered grid), at least 1.
    pub ao_samples: u32,
    /// The environment's Monte Carlo samples per evaluation site (1 ..= `ibl::MAX_SAMPLES`),
    /// each a ray against the scene; unused without an environment.
    pub environment_samples: u32,
}

impl Default for TraceOptions {
    fn default() -> Self {
        Self {
            shadows: true,
            ambient_occlusion: true,
            ao_samples: DEFAULT_AO_SAMPLES,
            environment_samples: DEFAULT_ENVIRONMENT_SAMPLES,
        }
    }
}

impl TraceOptions {
    /// The samples actually traced: the nearest square k² ≥ 1 to `ao_samples`.
    pub fn ao_grid(&self) -> u32 {
        ((self.ao_samples.max(1) as f32).sqrt().round() as u32).max(1)
    }
}

/// Shadows and AO traced through a [`Bvh`]: the reference's [`Occlusion`].
#[derive(Debug)]
pub struct Tracer<'a> {
    bvh: &'a Bvh,
    options: TraceOptions,
    /// AO ray length, scene units.
    radius: f32,
    offset: f32,
}

impl<'a> Tracer<'a> {
    /// Traces against `bvh`, with AO rays `radius` long.
    pub fn new(bvh: &'a Bvh, options: TraceOptions, radius: f32) -> Self {
        // 1e-4 of the scene's size: far above f32 rounding at the scene's coordinates (about
        // 1e-7 of them), far below anything a person sees.
        let offset = bvh
            .bounds()
            .map_or(1e-4, |(min, max)| 1e-4 * (max - min).length())
            .max(1e-6);
        Self {
            bvh,
            options,
            radius,
            offset,
        }
    }

    /// How far rays start off the surface, along the normal, so that they do not hit the
    /// triangle they leave.
    pub fn offset(&self) -> f32 {
        self.offset
    }

    /// 1 when nothing that casts shadows lies between `point` and `light`, else 0.
    pub fn visibility(&self, light: &Light, point: Vec3, normal: Vec3) -> f32 {
        let origin = point + normal * self.offset;
        let (direction, max_t) = if light.kind == LightKind::Directional {
            (-light.unit_direction(), f32::INFINITY)
        } else {
            let to_light = light.position - origin;
            (to_light.normalize_or_zero(), to_light.length())
        };
        if direction == Vec3::ZERO {
            return 1.0;
        }
        let blocked = self
            .bvh
            .occluded(origin, direction, max_t, Occluders::ShadowCasters);
        if blocked { 0.0 } else { 1.0 }
    }

    /// The AO factor at `point` with unit normal `normal`: the share of cosine-weighted rays of
    /// length `radius` that escape.
    pub fn ao_factor(&self, point: Vec3, normal: Vec3) -> f32 {
        let origin = point + normal * self.offset;
        let (tangent, bitangent) = orthonormal_basis(normal);
        let k = self.options.ao_grid();
        let mut random = SplitMix(seed(point, normal));
        let mut open = 0u32;
        for i in 0..k {
            for j in 0..k {
                // Jittered grid on the unit square, mapped to the disc and lifted onto the
                // hemisphere (Malley's method): cosine-weighted directions.
                let u1 = (i as f32 + random.next()) / k as f32;
                let u2 = (j as f32 + random.next()) / k as f32;
                let r = u1.sqrt();
                let phi = TAU * u2;
                let z = (1.0 - u1).max(0.0).sqrt();
                let direction =
                    tangent * (r * phi.cos()) + bitangent * (r * phi.sin()) + normal * z;
                if !self
                    .bvh
                    .occluded(origin, direction, self.radius, Occluders::All)
                {
                    open += 1;
                }
            }
        }
        open as f32 / (k * k) as f32
    }
}

impl Occlusion for Tracer<'_> {
    fn shadows_on(&self) -> bool {
        self.options.shadows
    }

    fn ambient_occlusion_on(&self) -> bool {
        self.options.ambient_occlusion
    }

    fn light_visibility(&self, _active: usize, light: &Light, point: Vec3, normal: Vec3) -> f32 {
        self.visibility(light, point, normal)
    }

    fn ambient_occlusion(&self, point: Vec3, normal: Vec3) -> f32 {
        self.ao_factor(point, normal)
    }

    fn environment_visibility(&self) -> Option<TracedVisibility<'_>> {
        Some(TracedVisibility {
            visibility: self,
            ray_offset: self.offset,
            samples: self.options.environment_samples,
        })
    }
}

/// The environment is seen along a ray that no object stops (every object counts, as for AO).
impl Visibility for Tracer<'_> {
    fn visible(&self, origin: Vec3, direction: Vec3) -> bool {
        !self
            .bvh
            .occluded(origin, direction, f32::INFINITY, Occluders::All)
    }
}

/// Two unit vectors that make a right-handed basis with the unit vector `n` (Duff et al. 2017,
/// "Building an orthonormal basis, revisited": no branch on a near-parallel axis).
fn orthonormal_basis(n: Vec3) -> (Vec3, Vec3) {
    let sign = 1f32.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        Vec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        Vec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

/// A seed from the bits of a point and its normal.
fn seed(point: Vec3, normal: Vec3) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for v in point.to_array().into_iter().chain(normal.to_array()) {
        h = (h ^ u64::from(v.to_bits())).wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// SplitMix64: small, fast, and good enough to jitter a grid (and, seeded, to make the same
/// test rays every run).
pub(crate) struct SplitMix(pub(crate) u64);

impl SplitMix {
    /// Uniform in [0, 1).
    pub(crate) fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 40) as f32 / (1u64 << 24) as f32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_basis_is_orthonormal_for_any_normal() {
        for n in [
            Vec3::X,
            Vec3::Y,
            Vec3::Z,
            Vec3::NEG_Z,
            Vec3::new(0.3, -0.4, 0.866),
        ] {
            let n = n.normalize();
            let (t, b) = orthonormal_basis(n);
            for (x, y) in [(t, b), (t, n), (b, n)] {
                assert!(x.dot(y).abs() < 1e-5, "{n}: {x} · {y}");
            }
            for v in [t, b] {
                assert!((v.length() - 1.0).abs() < 1e-5, "{n}: |{v}|");
            }
        }
    }

    #[test]
    fn sample_counts_round_to_a_square() {
        let grid = |ao_samples| {
            TraceOptions {
                ao_samples,
                ..TraceOptions::default()
            }
            .ao_grid()
        };
        assert_eq!(grid(256), 16);
        assert_eq!(grid(4096), 64);
        assert_eq!(grid(0), 1);
        assert_eq!(grid(250), 16);
    }
}
