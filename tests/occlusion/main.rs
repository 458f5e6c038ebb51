//! Shadows and ambient occlusion, as one test binary (each file linked alone cost CI about 40 s
//! of its two cores): GPU shadow maps and SSAO against geometry and analytic values, the CPU
//! reference's traced shadows and AO against analytic results, maps and SSAO against the traced
//! reference on assets/scenes/shadows.ron (and no light in the teapot's shadow there), SSAO at
//! half resolution against full, the PCF kernels against their CPU reference and the PCF
//! early-out where it decides and where it does not (`pcf_early_out`), the shadow-map preview
//! pass, and the maps and SSAO drawn only when what they read changes (`shadow_cache`,
//! `ssao_cache`).

#[path = "../common/mod.rs"]
mod common;

mod fixtures;
mod gpu_shadows;
mod gpu_ssao;
mod pcf_early_out;
mod pcf_filter;
mod shadow_agreement;
mod shadow_cache;
mod shadow_preview;
mod ssao_agreement;
mod ssao_cache;
mod ssao_half_resolution;
mod teapot_shadow;
mod traced_reference;
mod warm_up;
