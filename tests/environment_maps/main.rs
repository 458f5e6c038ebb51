//! An environment prepared on the GPU (src/render/environment/), against CPU references that
//! share no code with it: the irradiance cube against the brute-force sum over every texel
//! (`shading::ibl::irradiance`), a furnace, the DFG table against the CPU table
//! (`shading::ibl::dfg`, itself checked against a quadrature), the prefiltered mips against the
//! source sample (α = 0) and a quadrature over the source's texels written here (α = 0.4), the
//! lobe cube against `shading::ibl::lobe_average_brute_force`, and no GPU object made by a second preparation. On llvmpipe where there is no GPU.

#[path = "../common/mod.rs"]
mod common;

mod cube;
mod dfg;
mod furnace_and_counts;
mod irradiance;
mod lobe;
mod prefiltered;
mod probe;
mod slicing;
mod source;
