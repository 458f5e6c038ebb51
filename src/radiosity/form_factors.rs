//! Where a shot's form factors come from.

use super::RadiosityError;
use crate::platform::runner::Budget;
use crate::scene::FormFactorMethod;

/// Computes the form factors of one shot: `out[j]` = F(shooter → j), the fraction of the power
/// leaving patch `shooter` that arrives at patch `j` (0 at `shooter` itself and at every patch
/// it cannot see). Each source is built for one [`super::PatchMesh`] and keeps what it needs
/// (a BVH, GPU buffers) between shots.
pub trait FormFactors {
    fn row(&mut self, shooter: usize, out: &mut [f32]) -> Result<(), RadiosityError>;

    /// [`FormFactors::row`] in parts, for work in slices of a frame (a browser has no thread
    /// to wait on): works on the row while `budget` has units left and returns whether it is
    /// complete. Called again with the same `shooter` and `out` it goes on where it stopped;
    /// another shooter starts over. `out` must be zero when a row starts. The values are the
    /// ones `row` gives. By default the whole row is one unit.
    fn row_part(
        &mut self,
        shooter: usize,
        out: &mut [f32],
        budget: &mut Budget,
    ) -> Result<RowPart, RadiosityError> {
        self.row(shooter, out)?;
        budget.spend(1);
        Ok(RowPart::Complete)
    }

    fn method(&self) -> FormFactorMethod;
}

/// How far [`FormFactors::row_part`] got.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowPart {
    Complete,
    /// The budget ran out: call again.
    Partial,
    /// Waiting for the GPU: call again in a later frame.
    Waiting,
}
