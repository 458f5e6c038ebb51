//! The hemicube's delta form factors (Cohen & Greenberg 1985): the share of a patch's power
//! that leaves through each texel of the five faces, for a unit hemicube (faces at distance 1).
//!
//! The faces lie in one `resolution` × `3·resolution` texture, top face first, then the four
//! half side faces of `resolution / 2` rows each, every row top-down as a render target
//! stores it; [`FaceLayout`] says where, and the table is indexed the same way.

use std::f64::consts::PI;

/// Where each face lies in the texture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FaceLayout {
    pub resolution: u32,
}

impl FaceLayout {
    /// The top face and four half side faces.
    pub const FACES: u32 = 5;

    pub fn width(&self) -> u32 {
        self.resolution
    }

    /// The top face's rows, then four side faces of half as many.
    pub fn height(&self) -> u32 {
        3 * self.resolution
    }

    pub fn texels(&self) -> usize {
        self.width() as usize * self.height() as usize
    }

    /// Face `face`'s viewport: (x, y, width, height) in texels.
    pub fn viewport(&self, face: u32) -> [u32; 4] {
        let r = self.resolution;
        match face {
            0 => [0, 0, r, r],
            k => [0, r + (k - 1) * (r / 2), r, r / 2],
        }
    }
}

/// ΔF of every texel, in the texture's order, summing to 1 over the whole hemicube.
pub fn delta_form_factors(layout: FaceLayout) -> Vec<f32> {
    let (table, total) = unnormalised(layout);
    table.iter().map(|&f| (f / total) as f32).collect()
}

/// The table before normalising and its sum: a midpoint quadrature of the cosine-weighted
/// hemisphere, so the sum tends to 1 as the resolution grows.
pub(super) fn unnormalised(layout: FaceLayout) -> (Vec<f64>, f64) {
    let r = f64::from(layout.resolution);
    // Each texel is 2/r face units on a side, on the top and the sides alike.
    let texel = 2.0 / r;
    let area = texel * texel;
    let centre = |i: u32| -1.0 + (f64::from(i) + 0.5) * texel;
    let mut table = Vec::with_capacity(layout.texels());
    for row in 0..layout.resolution {
        let y = centre(row);
        for column in 0..layout.resolution {
            let x = centre(column);
            let d = x * x + y * y + 1.0;
            table.push(area / (PI * d * d));
        }
    }
    for _side in 1..FaceLayout::FACES {
        for row in 0..layout.resolution / 2 {
            // Row 0 is the face's top edge, at height 1 above the patch's plane.
            let z = 1.0 - (f64::from(row) + 0.5) * texel;
            for column in 0..layout.resolution {
                let x = centre(column);
                let d = x * x + z * z + 1.0;
                table.push(z * area / (PI * d * d));
            }
        }
    }
    let total = table.iter().sum();
    (table, total)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_faces_tile_the_texture() {
        let layout = FaceLayout { resolution: 16 };
        let rows: u32 = (0..FaceLayout::FACES).map(|f| layout.viewport(f)[3]).sum();
        assert_eq!(rows, layout.height());
        assert_eq!(layout.viewport(4), [0, 40, 16, 8]);
        assert_eq!(delta_form_factors(layout).len(), layout.texels());
    }

    /// The cosine-weighted hemisphere integrates to 1 (∫ cos θ / π dω = 1), so the quadrature
    /// must approach 1 before any normalising; the top face alone is the point form factor of
    /// a parallel square over the point.
    #[test]
    fn the_unnormalised_table_sums_to_one_and_the_top_face_to_its_closed_form() {
        let layout = FaceLayout { resolution: 256 };
        let (table, total) = unnormalised(layout);
        assert!((total - 1.0).abs() < 1e-4, "sum {total}");
        // Point to a parallel rectangle with a corner over it (Howell's catalogue B-3:
        // F = (1/2π)·Σ A/√(1+A²)·atan(B/√(1+A²)) over the two sides), A = B = 1 for each
        // quarter of the top face, times four: (4/π)·atan(1/√2)/√2 ≈ 0.5541.
        let sqrt2 = 2f64.sqrt();
        let exact = 4.0 / PI * (1.0 / sqrt2) * (1.0 / sqrt2).atan();
        let top: f64 = table[..256 * 256].iter().sum();
        assert!(
            (top - exact).abs() < 1e-4,
            "top face {top}, closed form {exact}"
        );
    }

    #[test]
    fn the_normalised_table_sums_to_one() {
        let table = delta_form_factors(FaceLayout { resolution: 16 });
        let sum: f64 = table.iter().map(|&f| f64::from(f)).sum();
        assert!((sum - 1.0).abs() < 1e-6, "sum {sum}");
        assert!(table.iter().all(|&f| f > 0.0));
    }
}
