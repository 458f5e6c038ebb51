//! Which object is under a pixel: a ray against each object's triangles, nearest hit wins.

use glam::Vec2;

use super::{Ray, Scene};

/// The index of the object under normalised device coordinates `ndc` (x right, y up, −1..1)
/// in a view of aspect ratio `aspect`, if any.
pub fn pick_object(scene: &Scene, aspect: f32, ndc: Vec2) -> Option<usize> {
    let inverse = scene.camera.view_projection(aspect).inverse();
    let ray = Ray::through_ndc(inverse, ndc);
    let mut best: Option<(f32, usize)> = None;
    for (index, object) in scene.objects.iter().enumerate() {
        let model = object.transform.matrix();
        // Meshes are made to fit in a sphere of radius 1 (the unit cube reaches 0.87): skip
        // objects the ray cannot reach before testing their triangles.
        let reach = object.transform.scale.abs().max_element();
        if ray
            .hit_sphere(object.transform.translation, reach)
            .is_none()
            && ray.origin.distance(object.transform.translation) > reach
        {
            continue;
        }
        // A mirror turns the triangles clockwise: reversed, their front faces are the ones
        // the renderer draws, which `hit_triangle` keeps.
        let mirrors = object.transform.mirrors();
        for [a, b, c] in object.mesh.generate().triangles() {
            let (b, c) = if mirrors { (c, b) } else { (b, c) };
            let (a, b, c) = (
                model.transform_point3(a.position),
                model.transform_point3(b.position),
                model.transform_point3(c.position),
            );
            if let Some((t, _)) = ray.hit_triangle(a, b, c)
                && best.is_none_or(|(bt, _)| t < bt)
            {
                best = Some((t, index));
            }
        }
    }
    best.map(|(_, index)| index)
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::*;
    use crate::scene::{Camera, Object, Transform};

    fn cube(translation: Vec3, scale: Vec3) -> Object {
        Object {
            transform: Transform {
                translation,
                scale,
                ..Transform::default()
            },
            ..Object::default()
        }
    }

    /// A cube 2 wide (faces at z = ±1) in front of the default camera (at z = 3, looking down
    /// −Z), scaled by `signs`, and a small cube whose front face (z = −0.6) lies between the
    /// big one's front and back faces. Clicking the middle must pick the big cube, whose front
    /// face is nearest; were its (mirrored) triangles not reversed, its front would be culled
    /// and the ray would first meet the small cube.
    fn picked(signs: Vec3) -> Option<usize> {
        let scene = Scene {
            objects: vec![
                cube(Vec3::ZERO, 2.0 * signs),
                cube(Vec3::new(0.0, 0.0, -0.9), Vec3::splat(0.6)),
            ],
            camera: Camera::default(),
            ..Scene::default()
        };
        pick_object(&scene, 1.0, Vec2::ZERO)
    }

    #[test]
    fn clicking_a_mirrored_objects_front_face_picks_it() {
        for signs in [
            Vec3::ONE,
            Vec3::new(-1.0, 1.0, 1.0),
            Vec3::new(1.0, -1.0, 1.0),
            Vec3::new(1.0, 1.0, -1.0),
            Vec3::new(-1.0, -1.0, -1.0),
            Vec3::new(-1.0, -1.0, 1.0),
        ] {
            assert_eq!(picked(signs), Some(0), "scale signs {signs}");
        }
    }

    #[test]
    fn a_mirrored_object_seen_from_inside_is_not_picked() {
        // The camera inside a mirrored cube sees only its faces' backs, which the renderer
        // culls: nothing is under the pointer, as inside an unmirrored cube. Unreversed, the
        // mirrored cube's triangles would face the camera there.
        let mut scene = Scene {
            objects: vec![cube(Vec3::ZERO, Vec3::new(-4.0, 4.0, 4.0))],
            camera: Camera {
                position: Vec3::new(0.0, 0.0, 1.0),
                ..Camera::default()
            },
            ..Scene::default()
        };
        for ndc in [Vec2::ZERO, Vec2::new(0.5, -0.3), Vec2::new(-0.9, 0.9)] {
            assert_eq!(pick_object(&scene, 1.0, ndc), None, "at {ndc}");
        }
        scene.objects[0].transform.scale = Vec3::splat(4.0);
        assert_eq!(pick_object(&scene, 1.0, Vec2::ZERO), None, "unmirrored");
    }
}
