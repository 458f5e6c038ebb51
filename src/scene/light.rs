use glam::Vec3;
use serde::{Deserialize, Serialize};

/// How many lights the shaders have room for.
pub const MAX_LIGHTS: usize = 8;

/// A point light with separate ambient, diffuse and specular colours, as in OpenGL's fixed function.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Light {
    pub position: Vec3,
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl Default for Light {
    /// The thesis's lamp: white, up and to the right of the cube.
    fn default() -> Self {
        Self {
            position: Vec3::new(1.2, 1.0, 2.0),
            ambient: Vec3::splat(1.0),
            diffuse: Vec3::splat(1.0),
            specular: Vec3::splat(1.0),
        }
    }
}
