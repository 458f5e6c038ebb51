//! Image-based lighting's math on the CPU, in plain Rust: the reference that the GPU's
//! environment maps (to come) are tested against, shared by no GPU code.
//!
//! - [`equirect`]: an environment image sampled by direction (bilinear, turned about Y), and
//!   each texel's solid angle;
//! - [`sh9`]: irradiance as 9 spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001);
//! - [`irradiance`]: the exact irradiance at a normal, summed over every texel;
//! - [`dfg`]: the split-sum DFG table for GGX (Karis 2013).

pub mod dfg;
pub mod equirect;
pub mod irradiance;
pub mod sh9;

pub use dfg::{DFG_SIZE, DfgTable, dfg_importance_sampled};
pub use equirect::{rotate_y, sample, texel_solid_angle};
pub use irradiance::{TEST_NORMALS, irradiance_brute_force, test_normals};
pub use sh9::{Sh9, sh9_basis};
