use glam::Vec3;
use serde::{Deserialize, Serialize};

/// How many lights the shaders have room for.
pub const MAX_LIGHTS: usize = 8;

/// What sort of lamp a [`Light`] is; decides which of its fields count.
///
/// In files: `kind: point`, `kind: directional` or `kind: spot`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LightKind {
    /// At `position`, shining every way; dimmed with distance by `attenuation`.
    #[default]
    Point,
    /// Infinitely far away, shining along `direction`: L = −direction everywhere, no attenuation.
    Directional,
    /// At `position`, shining along `direction` in a cone (`inner_cone`, `outer_cone`,
    /// `falloff`), dimmed with distance like a point light.
    Spot,
}

impl LightKind {
    /// In this order; a kind's index is its id on the GPU (`LIGHT_*` in the WGSL prelude).
    pub const ALL: [LightKind; 3] = [LightKind::Point, LightKind::Directional, LightKind::Spot];

    /// The id the shaders know the kind by: its place in [`LightKind::ALL`].
    pub fn id(self) -> u32 {
        Self::ALL.iter().position(|&k| k == self).unwrap_or(0) as u32
    }

    /// Upper-case name, for the WGSL prelude's constants.
    pub fn constant_name(self) -> &'static str {
        match self {
            LightKind::Point => "POINT",
            LightKind::Directional => "DIRECTIONAL",
            LightKind::Spot => "SPOT",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            LightKind::Point => "point",
            LightKind::Directional => "directional",
            LightKind::Spot => "spot",
        }
    }

    /// Whether `position` and `attenuation` count (point and spot).
    pub fn has_position(self) -> bool {
        self != LightKind::Directional
    }

    /// Whether `direction` counts (directional and spot).
    pub fn has_direction(self) -> bool {
        self != LightKind::Point
    }
}

/// Distance attenuation of point and spot lights, as OpenGL's `GL_*_ATTENUATION`:
/// `factor(d) = 1 / (constant + linear·d + quadratic·d²)`, d the distance to the light in scene
/// units. All three are ≥ 0 and not all 0; the default (1, 0, 0) does not attenuate.
///
/// In files: `attenuation: (constant: 1.0, linear: 0.09, quadratic: 0.032)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Attenuation {
    pub constant: f32,
    pub linear: f32,
    pub quadratic: f32,
}

impl Default for Attenuation {
    fn default() -> Self {
        Self {
            constant: 1.0,
            linear: 0.0,
            quadratic: 0.0,
        }
    }
}

impl Attenuation {
    /// `1 / (constant + linear·d + quadratic·d²)`.
    pub fn factor(&self, distance: f32) -> f32 {
        1.0 / (self.constant + self.linear * distance + self.quadratic * distance * distance)
    }

    pub fn to_array(self) -> [f32; 3] {
        [self.constant, self.linear, self.quadratic]
    }
}

/// A light with separate ambient, diffuse and specular colours, as in OpenGL's fixed function.
///
/// One flat record for all kinds (so switching the kind in the panel keeps the other values);
/// `kind` says which fields count. For the light at a surface point p, with `L` the unit vector
/// from p towards the light and d the distance to it:
///
/// - point: `L = normalize(position − p)`, `factor = attenuation.factor(d)`;
/// - directional: `L = −normalize(direction)`, `factor = 1`;
/// - spot: as point, times the cone term `spot = clamp((cos θ − cos outer) / (cos inner −
///   cos outer), 0, 1)^falloff`, θ the angle between `direction` and the ray from the light to
///   p (`cos θ = dot(−L, normalize(direction))`). So 1 inside the inner cone, 0 outside the
///   outer one; with inner = outer the edge is hard (1 where cos θ ≥ cos outer, else 0).
///
/// The light adds `factor × (Ka·La + max(N·L, 0)·Kd·Ld + lobe·Ks·Ls)`: like OpenGL's fixed
/// function, attenuation and the cone scale the ambient term too. A disabled light adds nothing.
///
/// Every field has a default (`#[serde(default)]`), so files with only `position` and the colours
/// load as enabled point lights without attenuation. A spot light in a file:
///
/// ```text
/// (
///     kind: spot,
///     position: (0.0, 3.0, 0.0),
///     direction: (0.0, -1.0, 0.0),
///     ambient: (0.0, 0.0, 0.0),
///     diffuse: (1.0, 0.9, 0.7),
///     specular: (1.0, 1.0, 1.0),
///     attenuation: (constant: 1.0, linear: 0.09, quadratic: 0.032),
///     inner_cone: 15.0,
///     outer_cone: 25.0,
///     falloff: 1.0,
/// )
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Light {
    pub kind: LightKind,
    /// Off: the light adds nothing (its marker may still be drawn).
    pub enabled: bool,
    /// Where a point or spot light is, scene units.
    pub position: Vec3,
    /// The way a directional or spot light shines (from the light into the scene); any non-zero
    /// length, it is normalised before use.
    pub direction: Vec3,
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
    /// Scales all three colours (≥ 0; above 1 is a light brighter than white, kept in the
    /// scene's linear radiance for exposure and the tone curve). 1 when a file leaves it out,
    /// and a file is written without it while it is 1.
    #[serde(skip_serializing_if = "is_one")]
    pub intensity: f32,
    /// Point and spot lights.
    pub attenuation: Attenuation,
    /// Spot: half-angle in degrees (0..=90) of the cone at full intensity.
    pub inner_cone: f32,
    /// Spot: half-angle in degrees (inner_cone..=90) beyond which the light is 0.
    pub outer_cone: f32,
    /// Spot: exponent of the fall-off between the cones (1 = linear in cos θ; ≥ 0).
    pub falloff: f32,
    /// Whether objects block this light when the scene has shadows on (`casts_shadows: false`
    /// lights everything it faces).
    pub casts_shadows: bool,
}

impl Default for Light {
    /// The thesis's lamp: white, up and to the right of the cube; a point light without
    /// attenuation. As a directional or spot light it would shine at the origin.
    fn default() -> Self {
        Self {
            kind: LightKind::Point,
            enabled: true,
            position: Vec3::new(1.2, 1.0, 2.0),
            direction: Vec3::new(-1.2, -1.0, -2.0),
            ambient: Vec3::splat(1.0),
            diffuse: Vec3::splat(1.0),
            specular: Vec3::splat(1.0),
            intensity: 1.0,
            attenuation: Attenuation::default(),
            inner_cone: 20.0,
            outer_cone: 30.0,
            falloff: 1.0,
            casts_shadows: true,
        }
    }
}

/// Light intensities a file or the panel may hold.
pub const INTENSITY_RANGE: std::ops::RangeInclusive<f32> = 0.0..=10_000.0;

fn is_one(x: &f32) -> bool {
    *x == 1.0
}

impl Light {
    /// The lights that shine: the enabled ones, at most [`MAX_LIGHTS`], in order. The GPU
    /// uniforms hold exactly these, and the CPU reference loops over them.
    pub fn active(lights: &[Light]) -> impl Iterator<Item = &Light> {
        Self::active_indexed(lights).map(|(_, light)| light)
    }

    /// [`Light::active`] with each light's index in `lights`.
    pub fn active_indexed(lights: &[Light]) -> impl Iterator<Item = (usize, &Light)> {
        lights
            .iter()
            .enumerate()
            .filter(|(_, light)| light.enabled)
            .take(MAX_LIGHTS)
    }

    /// `direction` at unit length (zero if it is zero). The CPU reference and the GPU uniforms
    /// both use this.
    pub fn unit_direction(&self) -> Vec3 {
        self.direction.normalize_or_zero()
    }

    /// `(cos inner_cone, cos outer_cone)`, as the reference and the GPU uniforms use them.
    pub fn cone_cosines(&self) -> (f32, f32) {
        (
            self.inner_cone.to_radians().cos(),
            self.outer_cone.to_radians().cos(),
        )
    }

    /// The spot cone term for `cos θ` (θ between `direction` and the ray from the light):
    /// `clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1)^falloff`, a hard edge at the
    /// outer cone where the two cones are equal. 1 for other kinds.
    pub fn spot_factor(&self, cos_theta: f32) -> f32 {
        if self.kind != LightKind::Spot {
            return 1.0;
        }
        let (cos_inner, cos_outer) = self.cone_cosines();
        spot_cone(cos_theta, cos_inner, cos_outer, self.falloff)
    }
}

/// The spot cone term, given the cosines; see [`Light::spot_factor`]. Mirrored by `spot_cone`
/// in `shaders/common.wgsl`.
pub(crate) fn spot_cone(cos_theta: f32, cos_inner: f32, cos_outer: f32, falloff: f32) -> f32 {
    let width = cos_inner - cos_outer;
    if width <= 0.0 {
        return if cos_theta >= cos_outer { 1.0 } else { 0.0 };
    }
    let s = ((cos_theta - cos_outer) / width).clamp(0.0, 1.0);
    // pow(0, 0) is undefined on GPUs; 0 stays 0 so the outside of the cone stays dark.
    if s <= 0.0 { 0.0 } else { s.powf(falloff) }
}
