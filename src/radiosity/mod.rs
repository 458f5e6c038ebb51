//! Radiosity: global illumination between diffuse surfaces by progressive refinement (Cohen,
//! Chen, Wallace & Greenberg 1988), on patches cut from the scene's meshes.
//!
//! [`PatchMesh`] divides the scene into patches; [`Solver`] shoots the patch with the most
//! unshot power, one step at a time, with form factors from a [`FormFactors`] source: the
//! CPU ray caster here ([`RaycastFormFactors`], the reference) or the GPU hemicube in
//! `render::hemicube`. Plain CPU code: the window runs it on a worker thread, the command line
//! in a loop, and the renderer only draws the [`Solution`] it is given.

mod error;
mod form_factors;
mod patches;
mod raycast;
mod solution_file;
mod solver;

pub use error::RadiosityError;
pub use form_factors::{FormFactors, RowPart};
pub use patches::{NO_CORNER, Patch, PatchBuild, PatchMesh};
pub use raycast::RaycastFormFactors;
pub use solution_file::{SolutionStatus, solution_csv};
pub use solver::{Convergence, Shot, Solution, Solver, StepPart};

/// The most patches one solution may have. Each shot is O(n) and a full solution O(n²); at
/// this size a ray-cast shot takes about a second on two cores.
pub const MAX_PATCHES: usize = 65_536;

/// A solution with the patches it is on: what the window hands the renderer to draw. Both are
/// shared, so handing a frame on copies two pointers.
#[derive(Clone, Debug)]
pub struct RadiosityFrame {
    pub mesh: std::sync::Arc<PatchMesh>,
    pub solution: std::sync::Arc<Solution>,
}
