//! Which casting objects a shadow-map layer draws: those whose world box meets the layer's
//! frustum. A box wholly outside one clip plane produces no fragment in that layer (the GPU
//! clips it), so leaving it out changes no texel; the test is conservative (a box near a
//! frustum's edge may be kept), never the other way round.

use glam::{Mat4, Vec3, Vec4};

use crate::render::frame::geometry::MAX_OBJECTS;
use crate::scene::{Bounds, Object};

const WORDS: usize = MAX_OBJECTS.div_ceil(64);

/// A set of scene objects, by index in `scene.objects`: the casters one depth pass draws.
/// Fixed-size (one bit per object a frame can hold), so a frame's passes allocate nothing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CasterSet {
    bits: [u64; WORDS],
}

impl CasterSet {
    /// Adds object `index` (ignored beyond [`MAX_OBJECTS`], which a frame never draws).
    pub fn insert(&mut self, index: usize) {
        if index < MAX_OBJECTS {
            self.bits[index / 64] |= 1 << (index % 64);
        }
    }

    pub fn contains(&self, index: usize) -> bool {
        index < MAX_OBJECTS && self.bits[index / 64] & (1 << (index % 64)) != 0
    }

    pub fn len(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.bits.iter().all(|&w| w == 0)
    }

    /// The objects in the set, in index order.
    pub fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        (0..MAX_OBJECTS).filter(|&i| self.contains(i))
    }
}

/// `object`'s box in world space: its mesh's local box through its transform, grown by a
/// hair so that rounding at a frustum's edge never drops a caster that touches it.
pub(crate) fn world_bounds(object: &Object) -> Bounds {
    let (lo, hi) = object.mesh.local_bounds();
    let model = object.transform.matrix();
    let local = Bounds { min: lo, max: hi };
    let mut world = Bounds {
        min: Vec3::INFINITY,
        max: Vec3::NEG_INFINITY,
    };
    for corner in local.corners() {
        world = world.including(model.transform_point3(corner));
    }
    let margin = Vec3::splat(1e-4 + 1e-3 * world.radius());
    Bounds {
        min: world.min - margin,
        max: world.max + margin,
    }
}

/// Whether `bounds` may meet the clip volume of `view_projection` (x, y in −w..w, z in 0..w,
/// wgpu's): false only when all eight corners lie outside one of its six planes. The planes
/// are linear in clip space, so this holds for corners behind a perspective eye too.
pub(crate) fn meets_frustum(view_projection: &Mat4, bounds: &Bounds) -> bool {
    let clip: [Vec4; 8] = bounds.corners().map(|c| *view_projection * c.extend(1.0));
    let outside = |plane: fn(&Vec4) -> bool| clip.iter().all(plane);
    !(outside(|p| p.x < -p.w)
        || outside(|p| p.x > p.w)
        || outside(|p| p.y < -p.w)
        || outside(|p| p.y > p.w)
        || outside(|p| p.z < 0.0)
        || outside(|p| p.z > p.w))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{MeshKind, Transform};

    #[test]
    fn a_caster_set_holds_what_was_inserted() {
        let mut set = CasterSet::default();
        assert!(set.is_empty());
        for i in [0, 63, 64, 200, MAX_OBJECTS - 1, MAX_OBJECTS + 5] {
            set.insert(i);
        }
        assert_eq!(
            set.iter().collect::<Vec<_>>(),
            [0, 63, 64, 200, MAX_OBJECTS - 1]
        );
        assert_eq!(set.len(), 5);
        assert!(!set.contains(1) && !set.contains(MAX_OBJECTS + 5));
    }

    /// Culling trusts each mesh's local box: every built-in mesh's vertices lie inside it.
    #[test]
    fn every_built_in_mesh_lies_inside_its_local_box() {
        let kinds = [
            MeshKind::Cube { subdivisions: 2 },
            MeshKind::Sphere {
                segments: 16,
                rings: 8,
            },
            MeshKind::Plane { subdivisions: 2 },
            MeshKind::Icosphere { detail: 2 },
            MeshKind::Cylinder { segments: 16 },
            MeshKind::Torus {
                segments: 16,
                rings: 8,
            },
            MeshKind::Teapot { level: 4 },
        ];
        for kind in kinds {
            let (lo, hi) = kind.local_bounds();
            for v in kind.generate().vertices {
                let p = v.position;
                assert!(
                    p.cmpge(lo - 1e-5).all() && p.cmple(hi + 1e-5).all(),
                    "{kind:?}: {p} outside {lo}..{hi}"
                );
            }
        }
    }

    /// A box in front of a 90° view, one behind its eye, one beside it and one past its far
    /// plane.
    #[test]
    fn boxes_outside_a_frustum_are_culled_and_ones_inside_kept() {
        let view = Mat4::look_at_rh(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y);
        let projection = Mat4::perspective_rh(std::f32::consts::FRAC_PI_2, 1.0, 0.05, 10.0);
        let vp = projection * view;
        let at = |c: Vec3, half: f32| Bounds {
            min: c - half,
            max: c + half,
        };
        assert!(meets_frustum(&vp, &at(Vec3::new(0.0, 0.0, -3.0), 0.2)));
        assert!(
            !meets_frustum(&vp, &at(Vec3::new(0.0, 0.0, 3.0), 0.2)),
            "behind"
        );
        assert!(
            !meets_frustum(&vp, &at(Vec3::new(5.0, 0.0, -3.0), 0.2)),
            "beside"
        );
        assert!(
            !meets_frustum(&vp, &at(Vec3::new(0.0, 0.0, -12.0), 0.2)),
            "far"
        );
        // Straddling the side plane (x = −z at z = −3): kept.
        assert!(meets_frustum(&vp, &at(Vec3::new(3.1, 0.0, -3.0), 0.2)));
        // A large box around the eye meets every face.
        assert!(meets_frustum(&vp, &at(Vec3::ZERO, 1.0)));
    }

    #[test]
    fn world_bounds_follow_the_transform() {
        let object = Object {
            mesh: MeshKind::Cube { subdivisions: 1 },
            transform: Transform {
                translation: Vec3::new(2.0, 0.0, 0.0),
                scale: Vec3::splat(0.5),
                ..Transform::default()
            },
            ..Object::default()
        };
        let b = world_bounds(&object);
        assert!((b.min - Vec3::new(1.75, -0.25, -0.25)).abs().max_element() < 1e-3);
        assert!((b.max - Vec3::new(2.25, 0.25, 0.25)).abs().max_element() < 1e-3);
        assert!(b.min.x < 1.75 && b.max.x > 2.25, "grown by a margin");
    }
}
