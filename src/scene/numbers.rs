//! Numbers as error messages write them: `1e-30`, not thirty zeros.

use glam::Vec3;

/// `x` in plain notation, or in exponent notation where plain would be long.
pub(crate) fn number(x: f32) -> String {
    if x.is_finite() && x != 0.0 && !(1e-4..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// `(1e-30, 0, 0)`: a vector as a scene file writes it.
pub(crate) fn vector(v: Vec3) -> String {
    format!("({}, {}, {})", number(v.x), number(v.y), number(v.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_use_exponents() {
        assert_eq!(number(1e-30), "1e-30");
        assert_eq!(number(1e20), "1e20");
        assert_eq!(number(0.15), "0.15");
        assert_eq!(number(f32::NAN), "NaN");
        assert_eq!(vector(Vec3::new(1e-30, 0.0, -2.5)), "(1e-30, 0, -2.5)");
    }
}
