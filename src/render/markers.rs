//! Where the lamp markers go: a small cube at every enabled light, and for directional and
//! spot lights an arrow (a thin box and a tip) along the light's direction.

use glam::{EulerRot, Quat, Vec3};

use crate::scene::{Light, LightKind, Transform};

/// Boxes one marker is made of, at most.
pub const BOXES_PER_MARKER: usize = 3;

/// The unit-cube transforms that draw `light`'s marker; `size` is the cube's edge.
pub fn marker_boxes(light: &Light, size: f32) -> impl Iterator<Item = Transform> {
    let cube = Transform {
        translation: light.position,
        scale: Vec3::splat(size),
        ..Transform::default()
    };
    let direction = light.direction.normalize_or_zero();
    let arrow = (light.kind != LightKind::Point && direction != Vec3::ZERO).then(|| {
        // Turn the box's +Z onto the light's direction.
        let (x, y, z) = Quat::from_rotation_arc(Vec3::Z, direction).to_euler(EulerRot::XYZ);
        let rotation = Vec3::new(x, y, z) * (180.0 / std::f32::consts::PI);
        let length = size * 5.0;
        let shaft = Transform {
            translation: light.position + direction * (length * 0.5),
            rotation,
            scale: Vec3::new(size * 0.2, size * 0.2, length),
        };
        let tip = Transform {
            translation: light.position + direction * length,
            rotation,
            scale: Vec3::new(size * 0.6, size * 0.6, size * 0.6),
        };
        [shaft, tip]
    });
    std::iter::once(cube).chain(arrow.into_iter().flatten())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_lights_get_a_cube_and_spots_an_arrow_along_their_direction() {
        let point = Light::default();
        assert_eq!(marker_boxes(&point, 0.1).count(), 1);
        let spot = Light {
            kind: LightKind::Spot,
            position: Vec3::ZERO,
            direction: Vec3::new(0.0, -2.0, 0.0),
            ..Light::default()
        };
        let boxes: Vec<Transform> = marker_boxes(&spot, 0.1).collect();
        assert_eq!(boxes.len(), 3);
        // The shaft's long axis (+Z of the box) points down, along the light.
        let axis = boxes[1].matrix().transform_vector3(Vec3::Z).normalize();
        assert!((axis - Vec3::NEG_Y).length() < 1e-4, "{axis:?}");
        assert!(boxes[2].translation.y < -0.4);
    }
}
