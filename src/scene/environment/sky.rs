//! The built-in procedural sky: a sun disc over a gradient from the horizon to the zenith and a
//! darker ground, so that an environment needs no file. Deterministic: the same settings give
//! the same image, bit for bit.

use std::f32::consts::PI;

use glam::Vec3;

use super::EnvironmentImage;
use super::equirect::{equirect_direction, equirect_uv};

/// The sky's parameters. The sun's radiance is set by the irradiance it gives a surface
/// facing it, `sun_irradiance = L_sun · π · sin²(radius)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProceduralSky {
    /// The sun's height above the horizon, degrees.
    pub sun_elevation_deg: f32,
    /// The sun's longitude, degrees from −Z towards +X (the image's φ).
    pub sun_azimuth_deg: f32,
    /// The sun disc's angular radius, degrees (the real sun's is 0.27; this is larger so that
    /// a 512-texel-wide image resolves it).
    pub sun_radius_deg: f32,
    /// The irradiance the sun alone gives a surface facing it.
    pub sun_irradiance: Vec3,
    pub zenith: Vec3,
    pub horizon: Vec3,
    pub ground: Vec3,
}

impl Default for ProceduralSky {
    fn default() -> Self {
        Self {
            sun_elevation_deg: 35.0,
            sun_azimuth_deg: 40.0,
            sun_radius_deg: 2.0,
            sun_irradiance: Vec3::new(3.0, 2.8, 2.5),
            zenith: Vec3::new(0.15, 0.3, 0.7),
            horizon: Vec3::new(0.7, 0.8, 0.95),
            ground: Vec3::new(0.12, 0.11, 0.1),
        }
    }
}

/// Subsamples per texel along each axis: the sun's edge is averaged, not aliased.
const SUPERSAMPLE: u32 = 4;

impl ProceduralSky {
    /// The unit direction towards the sun's centre.
    pub fn sun_direction(&self) -> Vec3 {
        let v = 0.5 - self.sun_elevation_deg / 180.0;
        equirect_direction(self.sun_azimuth_deg / 360.0 + 0.5, v)
    }

    /// The sun disc's radiance.
    pub fn sun_radiance(&self) -> Vec3 {
        let s = self.sun_radius_deg.to_radians().sin();
        self.sun_irradiance / (PI * s * s)
    }

    /// The radiance arriving from direction `d` (unit).
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        let sky = if d.y >= 0.0 {
            // The horizon's haze falls off quickly above it.
            let t = (1.0 - d.y).powi(4);
            self.zenith.lerp(self.horizon, t)
        } else {
            self.ground
        };
        let in_sun = d.dot(self.sun_direction()) >= self.sun_radius_deg.to_radians().cos();
        if in_sun {
            sky + self.sun_radiance()
        } else {
            sky
        }
    }

    /// The sky as an equirectangular image `2·height × height`, each texel the mean of
    /// 4×4 subsamples.
    pub fn image(&self, height: u32) -> EnvironmentImage {
        let height = height.max(1);
        let width = 2 * height;
        let n = SUPERSAMPLE;
        let mut texels = Vec::with_capacity((width * height) as usize);
        for y in 0..height {
            for x in 0..width {
                let mut sum = Vec3::ZERO;
                for j in 0..n {
                    for i in 0..n {
                        let u = (x as f32 + (i as f32 + 0.5) / n as f32) / width as f32;
                        let v = (y as f32 + (j as f32 + 0.5) / n as f32) / height as f32;
                        sum += self.radiance(equirect_direction(u, v));
                    }
                }
                texels.push(sum / (n * n) as f32);
            }
        }
        EnvironmentImage {
            width,
            height,
            texels,
        }
    }

    /// Where the sun's centre falls in an image `height` texels high, as (column, row).
    pub fn sun_texel(&self, height: u32) -> (u32, u32) {
        let (u, v) = equirect_uv(self.sun_direction());
        let width = 2 * height;
        (
            ((u * width as f32) as u32).min(width - 1),
            ((v * height as f32) as u32).min(height - 1),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sky_is_deterministic_valid_and_brightest_at_the_sun() {
        let sky = ProceduralSky::default();
        let a = sky.image(64);
        assert_eq!((a.width, a.height), (128, 64));
        assert_eq!(a, sky.image(64), "the same image twice");
        let checked = EnvironmentImage::new(a.width, a.height, a.texels.clone());
        assert!(checked.is_ok(), "{checked:?}");
        let brightest = (0..a.texels.len())
            .max_by(|&i, &j| a.texels[i].x.total_cmp(&a.texels[j].x))
            .expect("texels");
        let (sx, sy) = sky.sun_texel(64);
        let (bx, by) = (brightest as u32 % a.width, brightest as u32 / a.width);
        assert!(
            bx.abs_diff(sx) <= 1 && by.abs_diff(sy) <= 1,
            "brightest ({bx}, {by}), sun ({sx}, {sy})"
        );
        // Elevation 35°: the sun's row is 35/180 of the height above the middle.
        assert!((sy as f32 - (0.5 - 35.0 / 180.0) * 64.0).abs() <= 1.0);
        assert!(
            a.texel(0, 63).x < a.texel(0, 0).x,
            "ground darker than the zenith"
        );
    }
}
