//! An environment as a light to sample (Pharr, Jakob & Humphreys, PBRT 3rd ed., §14.2.4): its
//! radiance taken piecewise constant over the texels, and a 2D piecewise-constant distribution
//! over them with weight `brightness × Ω` (Ω the texel's exact solid angle, ∝ sin θ), sampled
//! by a marginal CDF over rows and a conditional CDF over each row's columns, then uniformly
//! in solid angle inside the texel. So the density of a direction is `P(texel) / Ω(texel)`,
//! exactly, and a sample's `L / pdf` is nearly constant: the bright texels are found.
//!
//! The brightness is the mean of R, G and B rather than the luminance: the estimate is kept
//! per channel, and a texel bright in blue alone (DWA's ringing left some in the shipped
//! files) would be drawn 1/0.07 times too rarely for its blue by luminance; with the mean no
//! channel's `L / pdf` exceeds 3 times the sum.
//!
//! Piecewise constant rather than bilinear ([`super::equirect::sample`]): it is the function
//! the brute-force irradiance and SH9 sum (each texel its own patch of the sphere), and it is
//! proportional to the density, so the estimator has no fireflies where bilinear blur would
//! spread a light onto dim-weighted neighbours.

use std::sync::Arc;

use glam::Vec3;

use super::equirect::{rotate_y, texel_solid_angle};
use super::monte_carlo_error::MonteCarloError;
use crate::scene::EnvironmentImage;
use crate::scene::environment::equirect_uv;

/// What the distribution weighs a texel's colour by: the mean of its channels.
pub const BRIGHTNESS: Vec3 = Vec3::splat(1.0 / 3.0);

/// An environment image turned by `rotation_deg` about +Y and scaled by `intensity`, with the
/// distribution to sample it by. Built once per environment (one pass over the texels).
#[derive(Clone, Debug)]
pub struct EnvironmentDistribution<'a> {
    image: Image<'a>,
    rotation_deg: f32,
    intensity: f32,
    /// The marginal CDF over rows, `height + 1` entries from 0 to 1.
    rows: Vec<f64>,
    /// Each row's conditional CDF over its columns, `width + 1` entries per row.
    columns: Vec<f64>,
    /// Σ brightness × Ω over every texel; 0 for a black image (nothing to sample).
    total: f64,
}

/// The image a distribution reads: borrowed, or shared (so that one can be kept without the
/// image's owner, as the CPU reference keeps its environment between frames).
#[derive(Clone, Debug)]
enum Image<'a> {
    Borrowed(&'a EnvironmentImage),
    Shared(Arc<EnvironmentImage>),
}

impl std::ops::Deref for Image<'_> {
    type Target = EnvironmentImage;

    fn deref(&self) -> &EnvironmentImage {
        match self {
            Image::Borrowed(image) => image,
            Image::Shared(image) => image,
        }
    }
}

impl EnvironmentDistribution<'static> {
    /// [`EnvironmentDistribution::new`] of a shared image, which it keeps.
    pub fn shared(
        image: Arc<EnvironmentImage>,
        rotation_deg: f32,
        intensity: f32,
    ) -> Result<Self, MonteCarloError> {
        Self::build(Image::Shared(image), rotation_deg, intensity)
    }
}

impl<'a> EnvironmentDistribution<'a> {
    /// The distribution of `image`'s texels, the image turned by `rotation_deg` about +Y (as
    /// [`super::equirect::sample`] turns it) and scaled by `intensity` (finite, ≥ 0).
    pub fn new(
        image: &'a EnvironmentImage,
        rotation_deg: f32,
        intensity: f32,
    ) -> Result<Self, MonteCarloError> {
        Self::build(Image::Borrowed(image), rotation_deg, intensity)
    }

    /// The image, its rotation and its intensity: what the background shows.
    pub fn image(&self) -> (&EnvironmentImage, f32, f32) {
        (&self.image, self.rotation_deg, self.intensity)
    }

    fn build(image: Image<'a>, rotation_deg: f32, intensity: f32) -> Result<Self, MonteCarloError> {
        if !rotation_deg.is_finite() {
            return Err(MonteCarloError::BadSetting {
                what: "rotation",
                value: rotation_deg,
                expected: " of degrees",
            });
        }
        if !(intensity.is_finite() && intensity >= 0.0) {
            return Err(MonteCarloError::BadSetting {
                what: "intensity",
                value: intensity,
                expected: " ≥ 0",
            });
        }
        let (w, h) = (image.width as usize, image.height as usize);
        let mut columns = Vec::with_capacity((w + 1) * h);
        let mut row_weights = Vec::with_capacity(h);
        for y in 0..image.height {
            let omega = texel_solid_angle(image.width, image.height, y);
            let start = columns.len();
            let mut sum = 0.0;
            columns.push(0.0);
            for x in 0..image.width {
                sum += f64::from(image.texel(x, y).dot(BRIGHTNESS)) * omega;
                columns.push(sum);
            }
            if sum > 0.0 {
                columns[start..].iter_mut().for_each(|c| *c /= sum);
            }
            row_weights.push(sum);
        }
        let total: f64 = row_weights.iter().sum();
        let mut rows = Vec::with_capacity(h + 1);
        let mut sum = 0.0;
        rows.push(0.0);
        for weight in row_weights {
            sum += weight;
            rows.push(if total > 0.0 { sum / total } else { 0.0 });
        }
        Ok(Self {
            image,
            rotation_deg,
            intensity,
            rows,
            columns,
            total,
        })
    }

    /// Whether there is anything to sample (some texel is above 0).
    pub fn can_sample(&self) -> bool {
        self.total > 0.0
    }

    /// The texel that world direction `d` (unit) falls in.
    fn texel_of(&self, d: Vec3) -> (u32, u32) {
        let (u, v) = equirect_uv(rotate_y(d, -self.rotation_deg));
        let (w, h) = (self.image.width, self.image.height);
        let x = ((u * w as f32).floor() as i64).rem_euclid(i64::from(w)) as u32;
        let y = ((v * h as f32) as u32).min(h - 1);
        (x, y)
    }

    /// The radiance arriving from world direction `d` (unit): its texel's value (piecewise
    /// constant) times the intensity.
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        self.radiance_and_pdf(d).0
    }

    /// The density (per steradian) with which [`Self::sample`] draws world direction `d`.
    pub fn pdf(&self, d: Vec3) -> f64 {
        self.radiance_and_pdf(d).1
    }

    /// Both at once, from one look-up of the texel.
    pub fn radiance_and_pdf(&self, d: Vec3) -> (Vec3, f64) {
        let (x, y) = self.texel_of(d);
        let radiance = self.image.texel(x, y) * self.intensity;
        if !self.can_sample() {
            return (radiance, 0.0);
        }
        let w = self.image.width as usize;
        let (row, column) = (y as usize, x as usize);
        let p_row = self.rows[row + 1] - self.rows[row];
        let cdf = &self.columns[row * (w + 1)..];
        let p_column = cdf[column + 1] - cdf[column];
        let omega = texel_solid_angle(self.image.width, self.image.height, y);
        (radiance, p_row * p_column / omega)
    }

    /// A world direction drawn from the distribution by four uniform numbers in [0, 1): two
    /// choose the texel, two the point inside it (uniform in φ and in cos θ: uniform in solid
    /// angle). `None` when there is nothing to sample.
    pub fn sample(&self, u: [f64; 4]) -> Option<Vec3> {
        if !self.can_sample() {
            return None;
        }
        let (w, h) = (self.image.width, self.image.height);
        let row = find(&self.rows, u[0]);
        let cdf = &self.columns[row * (w as usize + 1)..(row + 1) * (w as usize + 1)];
        let column = find(cdf, u[1]);
        let theta = |j: f64| std::f64::consts::PI * j / f64::from(h);
        let (c0, c1) = (theta(row as f64).cos(), theta(row as f64 + 1.0).cos());
        let cos_t = c0 + (c1 - c0) * u[2];
        let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
        // φ as in `equirect_direction`: 2π·(u − ½), the direction (sin θ sin φ, cos θ, −sin θ cos φ).
        let phi = std::f64::consts::TAU * ((column as f64 + u[3]) / f64::from(w) - 0.5);
        let e = Vec3::new(
            (sin_t * phi.sin()) as f32,
            cos_t as f32,
            (-sin_t * phi.cos()) as f32,
        );
        Some(rotate_y(e, self.rotation_deg).normalize())
    }
}

/// The interval `i` of the CDF `cdf` (ascending from 0 to 1) that holds `u`, skipping empty
/// intervals: `cdf[i] ≤ u < cdf[i + 1]`.
fn find(cdf: &[f64], u: f64) -> usize {
    let last = cdf.len() - 2;
    // The first entry above u, less one; never an interval of zero width.
    let i = cdf.partition_point(|&c| c <= u).saturating_sub(1).min(last);
    // u at or above the last non-empty interval's end (rounding): step back to one with width.
    (0..=i).rev().find(|&k| cdf[k + 1] > cdf[k]).unwrap_or(i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::environment::texel_direction;
    use crate::shading::trace::SplitMix;

    fn image(width: u32, f: impl Fn(u32, u32) -> Vec3) -> EnvironmentImage {
        let height = width / 2;
        let texels = (0..height)
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .map(|(x, y)| f(x, y))
            .collect();
        EnvironmentImage::new(width, height, texels).expect("valid")
    }

    #[test]
    fn the_density_integrates_to_one_and_follows_brightness() {
        // Texel sums of pdf·Ω are 1; a texel twice as bright is twice as likely.
        let img = image(32, |x, y| {
            Vec3::splat(if (x, y) == (5, 3) { 40.0 } else { 1.0 })
        });
        let dist = EnvironmentDistribution::new(&img, 30.0, 1.0).expect("valid");
        let mut total = 0.0;
        for y in 0..16 {
            for x in 0..32 {
                let d = rotate_y(texel_direction(x, y, 32, 16), 30.0);
                total += dist.pdf(d) * texel_solid_angle(32, 16, y);
            }
        }
        assert!((total - 1.0).abs() < 1e-9, "{total}");
        let d = |x, y| rotate_y(texel_direction(x, y, 32, 16), 30.0);
        let ratio = dist.pdf(d(5, 3)) / dist.pdf(d(6, 3));
        assert!((ratio - 40.0).abs() < 1e-3, "{ratio}");
    }

    #[test]
    fn samples_land_in_texels_as_often_as_the_density_says() {
        let img = image(16, |x, y| Vec3::new(x as f32 + 1.0, 0.0, (y * y) as f32));
        let dist = EnvironmentDistribution::new(&img, -75.0, 2.0).expect("valid");
        let mut rng = SplitMix(3);
        let mut uniform = || f64::from(rng.next());
        let n = 400_000;
        let mut counts = vec![0u32; 16 * 8];
        for _ in 0..n {
            let d = dist
                .sample([uniform(), uniform(), uniform(), uniform()])
                .expect("sampleable");
            let (x, y) = dist.texel_of(d);
            counts[(y * 16 + x) as usize] += 1;
        }
        for y in 0..8 {
            for x in 0..16 {
                let want = dist.pdf(rotate_y(texel_direction(x, y, 16, 8), -75.0))
                    * texel_solid_angle(16, 8, y);
                let got = f64::from(counts[(y * 16 + x) as usize]) / f64::from(n);
                // 5σ of a binomial share.
                let sigma = (want * (1.0 - want) / f64::from(n)).sqrt();
                assert!(
                    (got - want).abs() <= 5.0 * sigma + 1e-9,
                    "({x}, {y}): {got} {want}"
                );
            }
        }
        assert_eq!(
            dist.radiance(rotate_y(texel_direction(4, 2, 16, 8), -75.0)),
            img.texel(4, 2) * 2.0
        );
    }

    #[test]
    fn bad_settings_are_refused_with_what_to_give() {
        let img = image(8, |_, _| Vec3::ONE);
        let err = EnvironmentDistribution::new(&img, 0.0, -1.0).expect_err("negative");
        assert_eq!(
            err.to_string(),
            "the environment's intensity is -1: it must be a finite number ≥ 0"
        );
        assert!(EnvironmentDistribution::new(&img, f32::NAN, 1.0).is_err());
    }

    #[test]
    fn a_black_image_has_nothing_to_sample() {
        let img = image(8, |_, _| Vec3::ZERO);
        let dist = EnvironmentDistribution::new(&img, 0.0, 1.0).expect("valid");
        assert!(!dist.can_sample());
        assert_eq!(dist.sample([0.5; 4]), None);
        assert_eq!(dist.pdf(Vec3::Y), 0.0);
    }
}
