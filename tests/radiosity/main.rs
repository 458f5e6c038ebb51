//! Radiosity against analytic results, as one test binary (each binary costs CI about 40 s to
//! link): the form factor of parallel squares and the furnace (closed forms) by both methods,
//! reciprocity and the energy bounds on the Cornell box, and the scenes that cannot be solved.

#[path = "../common/mod.rs"]
mod common;

mod analytic;
mod bad_scenes;
mod cornell;
mod hemicube;
