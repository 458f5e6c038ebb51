//! Where on the shooter its hemicubes stand. The classic hemicube stands at the patch's centre
//! alone, which treats the shooter as a point: close to another patch (a floor patch beside a
//! wall) that breaks reciprocity by tens of percent. Averaging hemicubes from the centres of
//! an n × n split of the shooter integrates over its area instead, at n² times the cost.

use glam::Vec3;

use crate::radiosity::{NO_CORNER, Patch};

/// Hemicubes per shooter side that [`super::HemicubeFormFactors::set_shooter_samples`] takes.
pub const SHOOTER_SAMPLES: std::ops::RangeInclusive<u32> = 1..=4;

/// The centres of an n × n split of `patch` (bilinear for a quad, the n² sub-triangles of a
/// triangle), each standing for an equal share of its area, written into `out`. n = 1 is the
/// patch's centre.
pub fn sample_points(patch: &Patch, vertices: &[Vec3], n: u32, out: &mut Vec<Vec3>) {
    out.clear();
    if n <= 1 {
        out.push(patch.centre);
        return;
    }
    let corner = |k: usize| vertices[patch.corners[k] as usize];
    let nf = n as f32;
    if patch.corners[3] != NO_CORNER {
        let [a, b, c, d] = [corner(0), corner(1), corner(2), corner(3)];
        for i in 0..n {
            let u = (i as f32 + 0.5) / nf;
            for j in 0..n {
                let v = (j as f32 + 0.5) / nf;
                out.push(a.lerp(b, u).lerp(d.lerp(c, u), v));
            }
        }
    } else {
        let [a, b, c] = [corner(0), corner(1), corner(2)];
        let at = |i: f32, j: f32| a + (b - a) * (i / nf) + (c - a) * (j / nf);
        for i in 0..n {
            for j in 0..n - i {
                let (fi, fj) = (i as f32, j as f32);
                out.push((at(fi, fj) + at(fi + 1.0, fj) + at(fi, fj + 1.0)) / 3.0);
                if j + 1 < n - i {
                    let flipped = at(fi + 1.0, fj) + at(fi, fj + 1.0) + at(fi + 1.0, fj + 1.0);
                    out.push(flipped / 3.0);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn patch(corners: [u32; 4], centre: Vec3) -> Patch {
        Patch {
            object: 0,
            centre,
            normal: Vec3::Z,
            area: 1.0,
            reflectance: Vec3::ZERO,
            emission: Vec3::ZERO,
            corners,
        }
    }

    #[test]
    fn samples_split_the_patch_evenly_and_average_to_its_centre() {
        let vertices = [Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y];
        let mut out = Vec::new();
        for (corners, centre) in [
            ([0, 1, 2, 3], Vec3::new(0.5, 0.5, 0.0)),
            ([0, 1, 3, NO_CORNER], Vec3::new(1.0, 1.0, 0.0) / 3.0),
        ] {
            for n in SHOOTER_SAMPLES {
                sample_points(&patch(corners, centre), &vertices, n, &mut out);
                assert_eq!(out.len(), (n * n) as usize);
                let mean = out.iter().sum::<Vec3>() / out.len() as f32;
                assert!((mean - centre).length() < 1e-5, "n {n}: {mean} vs {centre}");
            }
        }
        sample_points(&patch([0, 1, 2, 3], Vec3::ZERO), &vertices, 2, &mut out);
        assert!(out.contains(&Vec3::new(0.25, 0.75, 0.0)));
    }
}
