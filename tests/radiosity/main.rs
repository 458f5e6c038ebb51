//! Radiosity against analytic results, as one test binary (each binary costs CI about 40 s to
//! link): the furnace and the form factor of parallel squares (closed forms), reciprocity and
//! the energy bounds on the Cornell box, and the scenes that cannot be solved.

mod analytic;
mod bad_scenes;
mod cornell;
