//! Where a shot's form factors come from.

use super::RadiosityError;
use crate::scene::FormFactorMethod;

/// Computes the form factors of one shot: `out[j]` = F(shooter → j), the fraction of the power
/// leaving patch `shooter` that arrives at patch `j` (0 at `shooter` itself and at every patch
/// it cannot see). Each source is built for one [`super::PatchMesh`] and keeps what it needs
/// (a BVH, GPU buffers) between shots.
pub trait FormFactors {
    fn row(&mut self, shooter: usize, out: &mut [f32]) -> Result<(), RadiosityError>;

    fn method(&self) -> FormFactorMethod;
}
