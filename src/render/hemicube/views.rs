//! The five cameras of a shot: from just above the shooter's centre, one along its normal (the
//! top face) and four along its tangents (the side faces, of which only the half above the
//! patch's plane is drawn).

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3, Vec4};

use crate::radiosity::Patch;

/// How far above its centre a shooter looks from, and how near its cameras see, as fractions
/// of its side (√area). The eye is lifted so that patches in the shooter's own plane lie just
/// below every face; the near plane is far inside the shooter's own half-width, so a receiver
/// that touches the shooter's edge (a wall meeting the floor) is drawn whole. With reversed,
/// infinite depth in f32 a near plane this close costs no depth precision.
const EYE_LIFT: f32 = 1.0e-3;
const NEAR: f32 = 0.5e-3;

/// One face's camera; `HemicubeFace` in shaders/hemicube.wgsl. At a 256-byte dynamic offset.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct FaceUniforms {
    pub view_proj: Mat4,
    /// The shooter's patch index: its own fragments are discarded.
    pub shooter: u32,
    pub _pad: [u32; 3],
}

const _: () = assert!(std::mem::size_of::<FaceUniforms>() == 80);

/// Two unit tangents completing `normal` to a right-handed frame (t × b = n).
fn tangents(normal: Vec3) -> (Vec3, Vec3) {
    let helper = if normal.x.abs() < 0.9 {
        Vec3::X
    } else {
        Vec3::Y
    };
    let t = helper.cross(normal).normalize();
    (t, normal.cross(t))
}

/// The five faces' cameras of a hemicube standing at `at` on `patch`, in
/// [`super::delta_factors::FaceLayout`] order: top, then the sides towards +t, −t, +b, −b.
/// `side`: the size of the part of the patch it stands for (√area for the whole patch).
pub fn face_uniforms(patch: &Patch, at: Vec3, side: f32, shooter: u32) -> [FaceUniforms; 5] {
    let n = patch.normal.normalize();
    let (t, b) = tangents(n);
    let side = side.max(0.0);
    let eye = at + n * (EYE_LIFT * side);
    // Reversed-Z, infinite far plane: depth 1 at the near plane, 0 at infinity.
    let projection = Mat4::perspective_infinite_reverse_rh(
        std::f32::consts::FRAC_PI_2,
        1.0,
        (NEAR * side).max(f32::MIN_POSITIVE),
    );
    // A side face shows only NDC y in 0..1 (above the patch's plane): y' = 2y − w stretches
    // that half over the whole half-height viewport.
    let upper_half = Mat4::from_cols(Vec4::X, 2.0 * Vec4::Y, Vec4::Z, Vec4::W - Vec4::Y);
    let top = projection * Mat4::look_to_rh(eye, n, b);
    let side_face = |d: Vec3| upper_half * projection * Mat4::look_to_rh(eye, d, n);
    [
        top,
        side_face(t),
        side_face(-t),
        side_face(b),
        side_face(-b),
    ]
    .map(|view_proj| FaceUniforms {
        view_proj,
        shooter,
        _pad: [0; 3],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::layout_check::{assert_same_layout, rust_layout};

    fn patch(normal: Vec3) -> Patch {
        Patch {
            object: 0,
            centre: Vec3::new(1.0, 2.0, 3.0),
            normal,
            area: 0.25,
            reflectance: Vec3::splat(0.5),
            emission: Vec3::ZERO,
            corners: [0, 1, 2, 3],
        }
    }

    fn ndc(m: Mat4, p: Vec3) -> Vec3 {
        let c = m * p.extend(1.0);
        c.truncate() / c.w
    }

    #[test]
    fn the_top_face_looks_along_the_normal_and_the_sides_see_only_above_the_plane() {
        for normal in [Vec3::Y, Vec3::NEG_X, Vec3::new(0.3, -0.5, 0.8).normalize()] {
            let p = patch(normal);
            let faces = face_uniforms(&p, p.centre, 0.5, 7);
            assert!(faces.iter().all(|f| f.shooter == 7));
            let centre = ndc(faces[0].view_proj, p.centre + normal * 2.0);
            assert!(centre.truncate().length() < 1e-4, "{centre}");
            assert!(centre.z > 0.0 && centre.z < 1.0);
            let (t, b) = tangents(normal);
            for (face, d) in faces[1..].iter().zip([t, -t, b, -b]) {
                // Straight ahead in the patch's plane is the face's bottom edge; 45° up its top.
                let ahead = ndc(face.view_proj, p.centre + d * 2.0);
                assert!((ahead.y + 1.0).abs() < 1e-2, "{ahead}");
                let up = ndc(face.view_proj, p.centre + (d + normal) * 2.0);
                assert!((up.y - 1.0).abs() < 1e-2 && up.x.abs() < 1e-4, "{up}");
                // A point in the patch's plane off to the side is below the face.
                assert!(ndc(face.view_proj, p.centre + d * 2.0 + t * 0.3 + b * 0.3).y < -1.0);
            }
        }
    }

    #[test]
    fn the_face_uniforms_have_the_wgsl_layout() {
        assert_same_layout(
            &crate::render::shaders::embedded_source(crate::render::shaders::Module::Hemicube)
                .source,
            "HemicubeFace",
            rust_layout!(FaceUniforms; view_proj, shooter),
        );
    }
}
