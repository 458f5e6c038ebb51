//! Where each light looks from when it casts shadows: the view-projections of its shadow map
//! (one for directional and spot lights, six cube faces for a point light). The renderer
//! draws its depth passes with these, and the window draws the same frusta in the scene.

use glam::{Mat4, Vec3};

use super::{Light, LightKind, MeshKind, Scene};

/// An axis-aligned box in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    pub min: Vec3,
    pub max: Vec3,
}

impl Bounds {
    /// The world-space box around every object of `scene` (from each mesh's local box and its
    /// transform; a little larger than the mesh where the mesh is round). `None`: no objects.
    pub fn of_scene(scene: &Scene) -> Option<Bounds> {
        scene
            .objects
            .iter()
            .map(|object| {
                let (lo, hi) = object.mesh.local_bounds();
                let model = object.transform.matrix();
                corners(lo, hi).into_iter().fold(
                    Bounds {
                        min: Vec3::INFINITY,
                        max: Vec3::NEG_INFINITY,
                    },
                    |b, c| b.including(model.transform_point3(c)),
                )
            })
            .reduce(|a, b| a.including(b.min).including(b.max))
    }

    pub fn including(self, p: Vec3) -> Bounds {
        Bounds {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }

    pub fn centre(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// Radius of the sphere around the box.
    pub fn radius(&self) -> f32 {
        (self.max - self.min).length() * 0.5
    }

    pub fn corners(&self) -> [Vec3; 8] {
        corners(self.min, self.max)
    }
}

fn corners(lo: Vec3, hi: Vec3) -> [Vec3; 8] {
    std::array::from_fn(|i| {
        Vec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    })
}

impl MeshKind {
    /// A box around the mesh in its own space. Every generator makes meshes of about unit size
    /// centred at the origin (see [`MeshKind`]); the plane is 2×2.
    pub fn local_bounds(&self) -> (Vec3, Vec3) {
        match self {
            MeshKind::Plane { .. } => (Vec3::new(-1.0, 0.0, -1.0), Vec3::new(1.0, 0.0, 1.0)),
            _ => (Vec3::splat(-0.5), Vec3::splat(0.5)),
        }
    }
}

/// How a shadow map projects: orthographic (directional lights) or from a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Projection {
    Orthographic,
    Perspective,
}

/// Shadow-map layers a scene can ever need: every light a point light (six faces each).
pub const MAX_SHADOW_LAYERS: usize = super::MAX_LIGHTS * 6;

impl Projection {
    pub const ALL: [Projection; 2] = [Projection::Orthographic, Projection::Perspective];

    /// The id the shaders know it by (`SHADOW_ORTHOGRAPHIC`, `SHADOW_PERSPECTIVE`).
    pub fn id(self) -> u32 {
        match self {
            Projection::Orthographic => 0,
            Projection::Perspective => 1,
        }
    }

    /// Its name in the shaders' constants.
    pub fn constant_name(self) -> &'static str {
        match self {
            Projection::Orthographic => "ORTHOGRAPHIC",
            Projection::Perspective => "PERSPECTIVE",
        }
    }
}

/// One shadow-map view of a light: what its depth pass draws with, and what the lit pass
/// compares against.
///
/// Stored depth is linear so that one bias means the same everywhere in the map: the
/// orthographic depth (0 at `near`, 1 at `far`) for directional lights, and the distance from
/// the light divided by `far` for spot and point lights.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightView {
    pub view_projection: Mat4,
    /// Where the view looks from: the light's position, or for a directional light a point
    /// behind the scene's bounds.
    pub eye: Vec3,
    pub near: f32,
    pub far: f32,
    pub projection: Projection,
}

/// Cube faces of a point light's map, in this order: +X, −X, +Y, −Y, +Z, −Z.
pub const CUBE_FACES: [Vec3; 6] = [
    Vec3::X,
    Vec3::NEG_X,
    Vec3::Y,
    Vec3::NEG_Y,
    Vec3::Z,
    Vec3::NEG_Z,
];

/// The cube face (index into [`CUBE_FACES`]) whose view sees direction `d` from the light:
/// the axis along which `d` is longest. Mirrored by `cube_face` in `shaders/shadow.wgsl`.
pub fn cube_face(d: Vec3) -> usize {
    let a = d.abs();
    if a.x >= a.y && a.x >= a.z {
        if d.x >= 0.0 { 0 } else { 1 }
    } else if a.y >= a.z {
        if d.y >= 0.0 { 2 } else { 3 }
    } else if d.z >= 0.0 {
        4
    } else {
        5
    }
}

/// Nearest distance a spot or point light's map sees.
pub const LIGHT_NEAR: f32 = 0.05;

/// The widest spot cone a single perspective map covers (degrees, full angle).
pub const MAX_SPOT_FOV: f32 = 170.0;

/// The views of `light`'s shadow map for a scene within `bounds`: one for directional and spot
/// lights, six for a point light (in [`CUBE_FACES`] order).
pub fn light_views(light: &Light, bounds: &Bounds) -> Vec<LightView> {
    let radius = bounds.radius().max(1e-3);
    let centre = bounds.centre();
    match light.kind {
        LightKind::Directional => {
            // Orthographic, fitted to the sphere around the bounds: every object is inside,
            // whichever way the light shines.
            let dir = light.unit_direction();
            let eye = centre - dir * (2.0 * radius);
            let view = Mat4::look_at_rh(eye, centre, up_for(dir));
            let (near, far) = (radius, 3.0 * radius);
            let projection = Mat4::orthographic_rh(-radius, radius, -radius, radius, near, far);
            vec![LightView {
                view_projection: projection * view,
                eye,
                near,
                far,
                projection: Projection::Orthographic,
            }]
        }
        LightKind::Spot => {
            let dir = light.unit_direction();
            let fov = (2.0 * light.outer_cone)
                .clamp(1.0, MAX_SPOT_FOV)
                .to_radians();
            let far = far_distance(light.position, bounds);
            let view = Mat4::look_at_rh(light.position, light.position + dir, up_for(dir));
            let projection = Mat4::perspective_rh(fov, 1.0, LIGHT_NEAR, far);
            vec![LightView {
                view_projection: projection * view,
                eye: light.position,
                near: LIGHT_NEAR,
                far,
                projection: Projection::Perspective,
            }]
        }
        LightKind::Point => {
            let far = far_distance(light.position, bounds);
            let projection =
                Mat4::perspective_rh(std::f32::consts::FRAC_PI_2, 1.0, LIGHT_NEAR, far);
            CUBE_FACES
                .iter()
                .map(|&axis| {
                    let view =
                        Mat4::look_at_rh(light.position, light.position + axis, up_for(axis));
                    LightView {
                        view_projection: projection * view,
                        eye: light.position,
                        near: LIGHT_NEAR,
                        far,
                        projection: Projection::Perspective,
                    }
                })
                .collect()
        }
    }
}

/// Shadow-map layers a light needs: 6 for a point light, else 1.
pub fn layer_count(kind: LightKind) -> usize {
    match kind {
        LightKind::Point => 6,
        LightKind::Directional | LightKind::Spot => 1,
    }
}

/// Distance from `eye` to the farthest corner of the bounds, with a margin, so that every
/// object is nearer than the far plane.
fn far_distance(eye: Vec3, bounds: &Bounds) -> f32 {
    let farthest = bounds
        .corners()
        .iter()
        .map(|c| c.distance(eye))
        .fold(0.0_f32, f32::max);
    (farthest * 1.05).max(LIGHT_NEAR * 2.0)
}

/// An up vector not parallel to `dir`.
fn up_for(dir: Vec3) -> Vec3 {
    if dir.normalize_or_zero().dot(Vec3::Y).abs() > 0.99 {
        Vec3::Z
    } else {
        Vec3::Y
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Object, Transform};

    fn scene_with_plane() -> Scene {
        Scene {
            objects: vec![Object {
                mesh: MeshKind::Plane { subdivisions: 1 },
                transform: Transform {
                    scale: Vec3::splat(4.0),
                    ..Transform::default()
                },
                ..Object::default()
            }],
            ..Scene::default()
        }
    }

    /// Every corner of the bounds projects inside every view's clip volume (for the point
    /// light: inside the face that looks towards it).
    #[test]
    fn every_view_sees_the_whole_scene() {
        let scene = scene_with_plane();
        let bounds = Bounds::of_scene(&scene).expect("one object");
        assert_eq!(bounds.min, Vec3::new(-4.0, 0.0, -4.0));
        for kind in LightKind::ALL {
            let light = Light {
                kind,
                position: Vec3::new(0.5, 3.0, 0.5),
                direction: Vec3::new(0.1, -1.0, 0.2),
                outer_cone: 80.0,
                inner_cone: 70.0,
                ..Light::default()
            };
            let views = light_views(&light, &bounds);
            assert_eq!(views.len(), layer_count(kind));
            for corner in bounds.corners() {
                let view = match kind {
                    LightKind::Point => views[cube_face(corner - light.position)],
                    _ => views[0],
                };
                let clip = view.view_projection * corner.extend(1.0);
                let ndc = clip.truncate() / clip.w;
                assert!(
                    clip.w > 0.0 && (0.0..=1.0).contains(&ndc.z),
                    "{kind:?}: corner {corner} depth {ndc}"
                );
                if kind != LightKind::Spot {
                    assert!(
                        ndc.x.abs() <= 1.0 + 1e-4 && ndc.y.abs() <= 1.0 + 1e-4,
                        "{kind:?}: corner {corner} at {ndc}"
                    );
                }
            }
        }
    }

    #[test]
    fn cube_face_picks_the_longest_axis() {
        assert_eq!(cube_face(Vec3::new(2.0, 1.0, -1.0)), 0);
        assert_eq!(cube_face(Vec3::new(-2.0, 1.0, -1.0)), 1);
        assert_eq!(cube_face(Vec3::new(0.1, 1.0, -0.5)), 2);
        assert_eq!(cube_face(Vec3::new(0.1, -1.0, -0.5)), 3);
        assert_eq!(cube_face(Vec3::new(0.1, 0.2, 0.5)), 4);
        assert_eq!(cube_face(Vec3::new(0.1, 0.2, -0.5)), 5);
    }

    /// A face's view looks along its axis: the axis's point projects to the centre.
    #[test]
    fn cube_faces_look_along_their_axes() {
        let light = Light {
            kind: LightKind::Point,
            position: Vec3::new(1.0, 2.0, 3.0),
            ..Light::default()
        };
        let bounds = Bounds::of_scene(&scene_with_plane()).expect("one object");
        for (view, axis) in light_views(&light, &bounds).iter().zip(CUBE_FACES) {
            let clip = view.view_projection * (light.position + axis).extend(1.0);
            let ndc = clip.truncate() / clip.w;
            assert!(ndc.x.abs() < 1e-5 && ndc.y.abs() < 1e-5, "{axis}: {ndc}");
        }
    }
}
