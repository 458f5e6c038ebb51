//! Why the Monte Carlo environment term cannot be computed for the inputs given: each message
//! says what was wrong and what to give instead.

use glam::Vec3;

/// The most samples one evaluation site may take: 2²⁴ (about 1.5 s on one core). A reference
/// image of 10⁵ pixels at 2¹⁶ samples each is already minutes; more per site is a mistake.
pub const MAX_SAMPLES: u32 = 1 << 24;

/// A bad input to the environment term.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MonteCarloError {
    #[error("the environment term needs at least 1 sample per site (got 0)")]
    NoSamples,
    #[error(
        "{samples} samples per site is over the budget of {MAX_SAMPLES} (2^24): the estimate's \
         noise falls as 1/√samples, so 2^16 already gives about 0.4 % of the value's spread"
    )]
    OverBudget { samples: u32 },
    #[error("the environment's {what} is {value}: it must be a finite number{expected}")]
    BadSetting {
        what: &'static str,
        value: f32,
        expected: &'static str,
    },
    #[error("the {what} {value} is not finite: the site must be a real point of the surface")]
    NotFinite { what: &'static str, value: Vec3 },
    #[error("the normal {normal} is {length} long, not 1: pass a unit normal (normalise it first)")]
    NotUnitNormal { normal: Vec3, length: f32 },
    #[error("the eye is at the shaded point {point}: there is no direction to view it from")]
    EyeAtPoint { point: Vec3 },
}
