//! Image-based lighting's math on the CPU, in plain Rust: the reference that the GPU's
//! environment maps (to come) are tested against, shared by no GPU code.
//!
//! - [`equirect`]: an environment image sampled by direction (bilinear, turned about Y), and
//!   each texel's solid angle;
//! - [`sh9`]: irradiance as 9 spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001);
//! - [`irradiance`]: the exact irradiance at a normal, summed over every texel;
//! - [`lobe_average`]: the normalised cosine-power average around a direction, summed over
//!   every texel (Phong and Blinn-Phong's environment);
//! - [`dfg`]: the split-sum DFG table for GGX (Karis 2013);
//! - [`monte_carlo`]: the reference itself, the light an environment reflects through any
//!   model's own BRDF, by Monte Carlo with MIS ([`distribution`]: the environment's texels as
//!   a density; [`lobe_sampling`]: the BRDF's densities; [`environment_sites`]: where each
//!   model evaluates it);
//! - [`prefiltered_mips`]: the α each mip of the prefiltered GGX chain holds;
//! - [`dominant_direction`]: where Cook–Torrance reads that chain (between R and N);
//! - [`sampled_lobe`]: the specular's other method, the model's own lobe sampled (filtered
//!   importance sampling over the source cube's mips);
//! - [`split_sum`]: what the lit models compute from the GPU's maps (read back into
//!   [`cube_image`]'s cubes and table), the same approximation evaluated on the CPU.

pub mod cube_image;
pub mod dfg;
pub mod distribution;
pub mod dominant_direction;
pub mod environment_sites;
pub mod equirect;
pub mod inspect_environment;
pub mod inspect_sampled;
pub mod irradiance;
pub mod lobe_average;
pub mod lobe_sampling;
pub mod monte_carlo;
pub mod monte_carlo_error;
pub mod prefiltered_mips;
pub mod sampled_lobe;
pub mod sh9;
pub mod split_sum;

pub use cube_image::{CubeImage, CubeImageError, Dfg, cube_face_direction, cube_face_uv};
pub use dfg::{DFG_SIZE, DfgTable, dfg_importance_sampled};
pub use distribution::EnvironmentDistribution;
pub use dominant_direction::specular_dominant_direction;
pub use environment_sites::{EnvironmentAtPixel, EnvironmentSite};
pub use equirect::{rotate_y, sample, texel_solid_angle};
pub use irradiance::{TEST_NORMALS, irradiance_brute_force, test_normals};
pub use lobe_average::lobe_average_brute_force;
pub use monte_carlo::{
    AlwaysVisible, EnvironmentEstimate, EnvironmentReference, Heuristic, MonteCarloOptions,
    Sampling, Visibility,
};
pub use monte_carlo_error::{MAX_SAMPLES, MonteCarloError};
pub use prefiltered_mips::{prefiltered_alpha_mip, prefiltered_mip_alpha};
pub use sh9::{Sh9, sh9_basis};
pub use split_sum::{EnvironmentLobe, Lookup, SplitSumMaps, SplitSumTerms};
