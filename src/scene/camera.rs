use glam::{Mat4, Vec3};
use serde::{Deserialize, Serialize};

use super::limits::{MAX_COORDINATE, MAX_DEPTH_RATIO};
use super::numbers::{number, vector};

/// A fly camera (LearnOpenGL-style yaw and pitch). Right-handed, Y up; yaw −90° looks down −Z.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Camera {
    pub position: Vec3,
    /// Degrees around +Y, measured from +X.
    pub yaw: f32,
    /// Degrees above the horizon.
    pub pitch: f32,
    /// Vertical field of view in degrees.
    pub fov_y: f32,
    pub near: f32,
    pub far: f32,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            position: Vec3::new(0.0, 0.0, 3.0),
            yaw: -90.0,
            pitch: 0.0,
            fov_y: 45.0,
            near: 0.1,
            far: 100.0,
        }
    }
}

impl Camera {
    /// Unit vector the camera looks along.
    pub fn forward(&self) -> Vec3 {
        let (yaw, pitch) = (self.yaw.to_radians(), self.pitch.to_radians());
        Vec3::new(
            yaw.cos() * pitch.cos(),
            pitch.sin(),
            yaw.sin() * pitch.cos(),
        )
        .normalize()
    }

    /// Unit vector to the camera's right, parallel to the ground.
    pub fn right(&self) -> Vec3 {
        self.forward().cross(Vec3::Y).normalize_or(Vec3::X)
    }

    pub fn view(&self) -> Mat4 {
        Mat4::look_to_rh(self.position, self.forward(), Vec3::Y)
    }

    /// Perspective projection with wgpu's depth range 0..1.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        Mat4::perspective_rh(
            self.fov_y.to_radians(),
            aspect.max(1e-6),
            self.near,
            self.far,
        )
    }

    pub fn view_projection(&self, aspect: f32) -> Mat4 {
        self.projection(aspect) * self.view()
    }

    /// Why the camera cannot draw, as (field under `camera`, why): every value finite, the
    /// position within [`MAX_COORDINATE`], `0 < near < far` and `far / near` at most
    /// [`MAX_DEPTH_RATIO`].
    pub fn check(&self) -> Result<(), (String, String)> {
        let p = self.position;
        if !p.is_finite() || p.abs().max_element() > MAX_COORDINATE {
            return Err((
                "position".into(),
                format!(
                    "is {}, expected finite coordinates within ±{MAX_COORDINATE:e}",
                    vector(p)
                ),
            ));
        }
        for (field, degrees) in [("yaw", self.yaw), ("pitch", self.pitch)] {
            if !degrees.is_finite() {
                return Err((
                    field.into(),
                    format!("is {degrees}, expected a finite number of degrees"),
                ));
            }
        }
        if !(self.fov_y > 0.0 && self.fov_y < 180.0) {
            return Err((
                "fov_y".into(),
                format!("is {}, expected degrees in 0..180", self.fov_y),
            ));
        }
        let (near, far) = (self.near, self.far);
        if !(near.is_finite() && far.is_finite() && near > 0.0 && far > near) {
            return Err((
                "near/far".into(),
                format!(
                    "are {} and {}, expected finite numbers with 0 < near < far",
                    number(near),
                    number(far)
                ),
            ));
        }
        // In f64: the ratio of two finite f32s may overflow an f32.
        let ratio = f64::from(far) / f64::from(near);
        if ratio > f64::from(MAX_DEPTH_RATIO) {
            return Err((
                "near/far".into(),
                format!(
                    "are {} and {}: far / near is {ratio:.1e}, at most {MAX_DEPTH_RATIO:.0e} \
                     can be told apart in the depth buffer (raise near or lower far)",
                    number(near),
                    number(far)
                ),
            ));
        }
        Ok(())
    }

    /// Points the camera at `target` from where it stands.
    pub fn look_at(&mut self, target: Vec3) {
        let d = (target - self.position).normalize_or(Vec3::NEG_Z);
        self.pitch = d.y.clamp(-1.0, 1.0).asin().to_degrees();
        self.yaw = d.z.atan2(d.x).to_degrees();
    }
}
