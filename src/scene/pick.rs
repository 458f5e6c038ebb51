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
        for [a, b, c] in object.mesh.generate().triangles() {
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
