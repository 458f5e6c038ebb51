//! Turning input into camera motion. Pure functions of the camera and the input, so they are
//! tested without a window.

use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};

use crate::scene::Camera;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum CameraMode {
    /// WASD + mouse look, as in the thesis program.
    #[default]
    Fly,
    /// Left-drag orbits around the selected object, scroll dollies.
    Orbit,
}

pub const PITCH_LIMIT: f32 = 89.0;
pub const FOV_RANGE: (f32, f32) = (10.0, 100.0);
/// Degrees of yaw/pitch per pixel of mouse motion.
pub const LOOK_SENSITIVITY: f32 = 0.2;

/// What the keys and mouse asked for this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlyInput {
    /// +1 forward (W), −1 back (S).
    pub forward: f32,
    /// +1 right (D), −1 left (A).
    pub right: f32,
    /// +1 up (Space/E), −1 down (Shift/Q).
    pub up: f32,
    /// Mouse motion in pixels while the look button is held.
    pub look: Vec2,
    /// Scroll in "lines": positive zooms in (narrower field of view).
    pub zoom: f32,
}

/// Moves a fly camera: `speed` units per second times `dt` seconds, so the distance covered
/// does not depend on the frame rate.
pub fn fly(camera: &mut Camera, input: &FlyInput, dt: f32, speed: f32) {
    let forward = camera.forward();
    let right = camera.right();
    let step = speed * dt;
    camera.position +=
        forward * input.forward * step + right * input.right * step + Vec3::Y * input.up * step;
    camera.yaw += input.look.x * LOOK_SENSITIVITY;
    camera.pitch =
        (camera.pitch - input.look.y * LOOK_SENSITIVITY).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    camera.fov_y = (camera.fov_y - input.zoom * 2.0).clamp(FOV_RANGE.0, FOV_RANGE.1);
}

/// Orbits the camera around `target`: `drag` in pixels turns it, `dolly` (scroll lines,
/// positive = closer) changes the distance. The camera keeps looking at the target.
pub fn orbit(camera: &mut Camera, target: Vec3, drag: Vec2, dolly: f32) {
    let offset = camera.position - target;
    let distance = (offset.length() * (1.0 - dolly * 0.1).clamp(0.5, 1.5)).clamp(0.2, 50.0);
    // Spherical angles of the camera seen from the target.
    let mut azimuth = offset.z.atan2(offset.x).to_degrees();
    let mut elevation = (offset.y / offset.length().max(1e-6))
        .clamp(-1.0, 1.0)
        .asin()
        .to_degrees();
    azimuth += drag.x * LOOK_SENSITIVITY * 2.0;
    elevation = (elevation + drag.y * LOOK_SENSITIVITY * 2.0).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    let (az, el) = (azimuth.to_radians(), elevation.to_radians());
    camera.position =
        target + distance * Vec3::new(el.cos() * az.cos(), el.sin(), el.cos() * az.sin());
    camera.look_at(target);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_forward_covers_speed_times_time() {
        let mut camera = Camera::default(); // at (0,0,3) looking down −Z
        let input = FlyInput {
            forward: 1.0,
            ..FlyInput::default()
        };
        fly(&mut camera, &input, 0.5, 2.0);
        assert!(
            (camera.position - Vec3::new(0.0, 0.0, 2.0)).length() < 1e-5,
            "{:?}",
            camera.position
        );
    }

    #[test]
    fn strafing_right_moves_along_plus_x() {
        let mut camera = Camera::default();
        let input = FlyInput {
            right: 1.0,
            ..FlyInput::default()
        };
        fly(&mut camera, &input, 1.0, 1.0);
        assert!((camera.position - Vec3::new(1.0, 0.0, 3.0)).length() < 1e-5);
    }

    #[test]
    fn pitch_and_fov_are_clamped() {
        let mut camera = Camera::default();
        let input = FlyInput {
            look: Vec2::new(0.0, -10_000.0),
            zoom: 1000.0,
            ..FlyInput::default()
        };
        fly(&mut camera, &input, 0.016, 1.0);
        assert_eq!(camera.pitch, PITCH_LIMIT);
        assert_eq!(camera.fov_y, FOV_RANGE.0);
    }

    #[test]
    fn orbit_keeps_distance_and_looks_at_target() {
        let mut camera = Camera::default();
        orbit(&mut camera, Vec3::ZERO, Vec2::new(100.0, 30.0), 0.0);
        assert!((camera.position.length() - 3.0).abs() < 1e-4);
        assert!(camera.forward().dot(-camera.position.normalize()) > 0.9999);
    }
}
