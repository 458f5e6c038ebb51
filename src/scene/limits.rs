//! Limits on a scene as a whole, checked when a file is read (see README.md, "Limits").

/// Objects a scene may have: the renderer has a uniform slot for each (`render::MAX_OBJECTS`,
/// which a test keeps equal to this).
pub const MAX_OBJECTS: usize = 256;

/// The largest coordinate a position, translation or light direction may have. Beyond about
/// 1e19 a length or an area no longer fits in an `f32` (a lamp scaled by 1e20 has an infinite
/// area, so radiosity's unshot share becomes ∞/∞ = NaN); 1e6 keeps squares and sums of
/// many terms far from that, and is a thousand kilometres in metres.
pub const MAX_COORDINATE: f32 = 1e6;

/// The range of an object's scale on each axis, by magnitude (negative mirrors).
pub const SCALE_RANGE: std::ops::RangeInclusive<f32> = 1e-4..=1e6;

/// A camera's `far / near` at most: beyond it the depth buffer cannot tell surfaces apart and
/// the image speckles (`near: 1e-30, far: 1e30` drew garbage).
pub const MAX_DEPTH_RATIO: f32 = 1e7;

/// `settings.light_marker_size`, in scene units.
pub const LIGHT_MARKER_SIZES: std::ops::RangeInclusive<f32> = 1e-3..=10.0;
