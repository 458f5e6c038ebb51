//! Sampling an equirectangular environment by direction, and the solid angle of its texels.
//! The mapping itself is scene data (`scene::environment::equirect_direction`).

use std::f64::consts::PI;

use glam::Vec3;

use crate::scene::EnvironmentImage;
use crate::scene::environment::equirect_uv;

/// `d` turned about +Y by `degrees`, counter-clockwise seen from above (+X towards −Z).
pub fn rotate_y(d: Vec3, degrees: f32) -> Vec3 {
    let (s, c) = degrees.to_radians().sin_cos();
    Vec3::new(c * d.x + s * d.z, d.y, -s * d.x + c * d.z)
}

/// The radiance arriving from world direction `d` (unit), bilinear between the four nearest
/// texel centres (wrapping around in longitude, clamped at the poles), with the environment
/// turned by `rotation_deg` about +Y: what the image shows at direction e appears at
/// `rotate_y(e, rotation_deg)`.
pub fn sample(image: &EnvironmentImage, d: Vec3, rotation_deg: f32) -> Vec3 {
    let (u, v) = equirect_uv(rotate_y(d, -rotation_deg));
    let (w, h) = (image.width as i64, image.height as i64);
    let x = u * w as f32 - 0.5;
    let y = v * h as f32 - 0.5;
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let column = |i: i64| (i.rem_euclid(w)) as u32;
    let row = |j: i64| j.clamp(0, h - 1) as u32;
    let (x0, y0) = (x0 as i64, y0 as i64);
    let at = |i, j| image.texel(column(i), row(j));
    let top = at(x0, y0).lerp(at(x0 + 1, y0), fx);
    let bottom = at(x0, y0 + 1).lerp(at(x0 + 1, y0 + 1), fx);
    top.lerp(bottom, fy)
}

/// The solid angle of one texel in row `row` of a `width × height` equirectangular image:
/// `(2π / width) · (cos θ₀ − cos θ₁)`, exact (the rows' solid angles sum to 4π).
pub fn texel_solid_angle(width: u32, height: u32, row: u32) -> f64 {
    let theta = |j: u32| PI * f64::from(j) / f64::from(height);
    2.0 * PI / f64::from(width) * (theta(row).cos() - theta(row + 1).cos())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::environment::texel_direction;

    fn numbered(width: u32, height: u32) -> EnvironmentImage {
        let texels = (0..width * height)
            .map(|i| Vec3::new(i as f32, (i % width) as f32, (i / width) as f32))
            .collect();
        EnvironmentImage::new(width, height, texels).expect("valid")
    }

    #[test]
    fn a_texel_centre_samples_that_texel_and_midway_the_mean() {
        let image = numbered(16, 8);
        for (x, y) in [(0, 0), (3, 2), (15, 7), (8, 4)] {
            let d = texel_direction(x, y, 16, 8);
            let got = sample(&image, d, 0.0);
            assert!(
                (got - image.texel(x, y)).abs().max_element() < 1e-3,
                "{x} {y}: {got}"
            );
        }
        // Half way between columns 3 and 4 of row 2, and across the seam (15 and 0).
        let d = scene_dir(4.0 / 16.0, 2.5 / 8.0);
        let want = (image.texel(3, 2) + image.texel(4, 2)) / 2.0;
        assert!((sample(&image, d, 0.0) - want).abs().max_element() < 1e-3);
        let d = scene_dir(0.0, 2.5 / 8.0);
        let want = (image.texel(15, 2) + image.texel(0, 2)) / 2.0;
        assert!((sample(&image, d, 0.0) - want).abs().max_element() < 1e-3);
    }

    fn scene_dir(u: f32, v: f32) -> Vec3 {
        crate::scene::environment::equirect_direction(u, v)
    }

    #[test]
    fn rotation_moves_what_the_image_shows_about_y() {
        let image = numbered(16, 8);
        // Column 4's centre (u = 4.5/16) turned by a quarter turn lands at u = 0.5/16 + …:
        // counter-clockwise seen from above takes −Z (u = ½) to −X (u = ¼).
        assert!((rotate_y(Vec3::NEG_Z, 90.0) - Vec3::NEG_X).length() < 1e-6);
        assert!((rotate_y(Vec3::X, 90.0) - Vec3::NEG_Z).length() < 1e-6);
        let e = texel_direction(5, 3, 16, 8);
        let turned = rotate_y(e, 90.0);
        let got = sample(&image, turned, 90.0);
        assert!(
            (got - image.texel(5, 3)).abs().max_element() < 1e-3,
            "{got}"
        );
        // 90° is a quarter of the 16 columns: the texel shows 4 columns over.
        let (u, _) = equirect_uv(turned);
        assert!(
            ((u * 16.0 - 0.5).rem_euclid(16.0) - 1.0).abs() < 1e-3,
            "{u}"
        );
    }

    #[test]
    fn the_solid_angles_cover_the_sphere() {
        let (w, h) = (512, 256);
        let total: f64 = (0..h)
            .map(|j| f64::from(w) * texel_solid_angle(w, h, j))
            .sum();
        assert!((total - 4.0 * PI).abs() < 1e-9, "{total}");
    }
}
